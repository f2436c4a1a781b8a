#!/usr/bin/env python3
"""roslaunch with an exit code that says how the run ended.

    scripts/roslaunch_checked.py [--log FILE] [--explanation FILE] -- ROSLAUNCH ARGS...

Plain roslaunch exits 0 when a required node exits 1; this runs it, shows its output as it
comes (also appended to --log), and exits 0 only when the learner ended cleanly and no node
failed, 130 when stopped by Ctrl-C / SIGTERM, 1 when a node failed or could not be started
(roslaunch then runs on without it: this stops it), roslaunch's own code when roslaunch
failed. A failure ends with the failed node's error lines (written to --explanation instead,
for a caller that prints them after its own output). The learner's
normal end is shown as one plain line instead of roslaunch's red "REQUIRED process has
died" banner; a failure keeps the banner.
"""

import argparse
import os
import signal
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.launch_outcome import LaunchWatcher  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--log', help='append the console output to this file')
    parser.add_argument('--explanation', help='write why the launch failed here ("" if not)')
    parser.add_argument('--main-node', default='learner',
                        help='the node whose clean exit is the normal end (default: learner)')
    parser.add_argument('roslaunch_args', nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    launch_args = args.roslaunch_args
    if launch_args[:1] == ['--']:
        launch_args = launch_args[1:]
    watcher = LaunchWatcher(args.main_node)
    interrupted = []

    def on_signal(signum, frame):
        # roslaunch gets Ctrl-C from the terminal itself; a SIGTERM is passed on. Either way
        # its shutdown output is still read to the end.
        interrupted.append(signum)
        if signum == signal.SIGTERM and proc.poll() is None:
            proc.send_signal(signal.SIGTERM)

    # Unbuffered Python nodes: their lines must appear when printed, not when a pipe fills.
    env = dict(os.environ, PYTHONUNBUFFERED='1')
    proc = subprocess.Popen(['roslaunch'] + launch_args, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, env=env, universal_newlines=True,
                            errors='replace', bufsize=1)
    previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    log = open(args.log, 'a') if args.log else None
    stopping = False
    try:
        for line in proc.stdout:
            show(watcher.feed(line), log)
            if watcher.should_stop and not stopping and proc.poll() is None:
                # A node that cannot start leaves roslaunch waiting forever: end it, as
                # Ctrl-C would, and read its shutdown output to the end.
                stopping = True
                proc.send_signal(signal.SIGINT)
        show(watcher.finish(), log)
        roslaunch_code = proc.wait()
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    # roslaunch stopped by a signal exits with its own code for it, not a node's failure.
    if interrupted:
        roslaunch_code = 0
    code = watcher.exit_code(roslaunch_code, bool(interrupted))
    lines = watcher.explanation(roslaunch_code, bool(interrupted))
    text = ''.join('roslaunch_checked: %s\n' % line for line in lines)
    if args.explanation:
        # The caller shows it, after what it prints itself.
        with open(args.explanation, 'w') as stream:
            stream.write(text)
    else:
        show([text] if text else [], None, stream=sys.stderr)
    if log:
        log.write(text)
        log.close()
    return code


def show(lines, log, stream=sys.stdout):
    for line in lines:
        stream.write(line)
        if log:
            log.write(line)
    stream.flush()


if __name__ == '__main__':
    sys.exit(main())
