"""The recorded run of tests/fixtures/report_run/ (tests/fixtures/make_report_run.py) copied
into a test's folder, and scripts/run_report_bag.py run on it."""

import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
FIXTURE = os.path.join(ROOT, 'tests', 'fixtures', 'report_run')
SCRIPT = os.path.join(ROOT, 'scripts', 'run_report_bag.py')


def copy_run(target):
    shutil.copytree(FIXTURE, str(target))
    return str(target)


def report(bag, *args):
    """(exit code, stdout, stderr) of the report script on `bag`."""
    proc = subprocess.run([sys.executable, SCRIPT, str(bag)] + list(args),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def rewrite_without(source, target, topic):
    """A copy of the bag `source` without `topic`."""
    import rosbag
    with rosbag.Bag(source) as bag_in, rosbag.Bag(target, 'w') as bag_out:
        for name, message, stamp in bag_in.read_messages():
            if name.lstrip('/') != topic:
                bag_out.write(name, message, stamp)
