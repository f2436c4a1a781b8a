"""Starts learner_node as a child process of a rostest client, against the test's master."""
import csv
import os
import signal
import subprocess
import time

from stack_process import node_executable


def start_learner(name, config, runs_root, run_name, resume=False, step_timeout=10.0,
                  mode='train', safety=False, extra=(), env=None):
    """`extra`: more private parameters, as '_name:=value' arguments; `env`: more
    environment variables."""
    cmd = [node_executable('ekf_dqn_learning', 'learner_node'), '__name:=' + name,
           '_config:=' + config, '_runs_root:=' + runs_root, '_run_name:=' + run_name,
           '_resume:=' + ('true' if resume else 'false'), '_step_timeout:=%s' % step_timeout,
           '_mode:=' + mode, '_safety:=' + ('true' if safety else 'false')] + list(extra)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True, env=dict(os.environ, **(env or {})))


def finish(proc, timeout):
    """Waits for the learner; returns (exit code, everything it printed)."""
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
        return None, out
    return proc.returncode, out


def interrupt_after_rows(proc, csv_path, rows, timeout, extra_wait=1.0):
    """Ctrl-C once episodes.csv holds `rows` rows, `extra_wait` s into the next episode."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if len(read_rows(csv_path)) >= rows:
            time.sleep(extra_wait)
            proc.send_signal(signal.SIGINT)
            return True
        time.sleep(0.05)
    return False


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as stream:
        return list(csv.DictReader(stream))
