"""What the script tests (run.sh, demo.sh, make report) share: a ROS environment of their own
(a free master port, logs and runs under the test's tmp folder, Debian's python first) and a
script started in its own process group, so a hang is killed whole."""

import os
import signal
import socket
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def free_port():
    with socket.socket() as probe:
        probe.bind(('', 0))
        return probe.getsockname()[1]


def script_env(tmp_path, **extra):
    return dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % free_port(),
                ROS_LOG_DIR=str(tmp_path / 'ros_log'), RUNS_ROOT=str(tmp_path / 'runs'),
                PATH='/usr/bin:' + os.environ.get('PATH', ''), **extra)


def start_script(script, env, **variables):
    return subprocess.Popen([script], cwd=ROOT, env=dict(env, **variables),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def finish(proc, timeout):
    """(exit code, output); a script still running after `timeout` s is killed whole."""
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
    return proc.returncode, out
