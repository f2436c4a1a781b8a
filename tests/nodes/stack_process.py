"""Starts simulator_node and ekf_node as child processes of a rostest client.

For tests that must kill or stop a node on purpose: a node that rostest launched and that
dies is itself a test failure, a child process of the client is not. Each node gets its
private parameters from the project's config files (as navigation.launch loads them),
uploaded with the rosparam API before the process starts. Each node is started from the
executable `rosrun` would exec (found once per process), so the Popen pid is the node's own
pid (kill -9 hits the node, not a wrapper shell).
"""
import functools
import os
import signal
import subprocess

import roslib.packages
import rosparam

SIM_FILES = ('sim.yaml', 'robot.yaml', 'sensors.yaml', 'datum.yaml')
EKF_FILES = ('ekf.yaml', 'datum.yaml', 'robot.yaml')


def load_private_params(node_name, config_dir, files, extra=None):
    """Uploads each YAML file of `files` (in `config_dir`) into /node_name/, then `extra`."""
    ns = '/' + node_name.strip('/') + '/'
    for name in files:
        for params, _ in rosparam.load_file(os.path.join(config_dir, name), default_namespace=ns):
            rosparam.upload_params(ns, params)
    for key, value in (extra or {}).items():
        rosparam.upload_params(ns, {key: value})


@functools.lru_cache(maxsize=None)
def node_executable(package, name):
    """The path `rosrun package name` runs. rosrun looks it up again on every start, in four
    catkin_find processes (about 0.5 s of CPU); a test starts nodes dozens of times."""
    found = roslib.packages.find_node(package, name)
    if not found:
        raise RuntimeError('no executable %s in package %s: is the workspace built and '
                           'sourced?' % (name, package))
    return found[0]


def _start(cmd, log_path):
    log = open(log_path, 'w')
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
    proc.log_path = log_path
    log.close()
    return proc


def start_simulator(name, config_dir, world_file, log_path, extra=None, remaps=()):
    """simulator_node in lockstep, its cmd_vel remapped to nav/cmd_vel (no safety node)."""
    params = {'world_file': world_file, 'mode': 'lockstep'}
    params.update(extra or {})
    load_private_params(name, config_dir, SIM_FILES, params)
    cmd = [node_executable('ekf_dqn_sim', 'simulator_node'), '__name:=' + name,
           'cmd_vel:=nav/cmd_vel'] + list(remaps)
    return _start(cmd, log_path)


def start_ekf(name, config_dir, log_path, mode='lockstep', extra=None, remaps=(),
              command_topic='nav/cmd_vel'):
    params = {'mode': mode}
    params.update(extra or {})
    load_private_params(name, config_dir, EKF_FILES, params)
    cmd = [node_executable('ekf_dqn_estimation', 'ekf_node'), '__name:=' + name,
           'cmd_vel:=' + command_topic] + list(remaps)
    return _start(cmd, log_path)


def stop(proc, timeout=5.0):
    """SIGINT, then SIGKILL if the process has not ended within `timeout` s; returns its code."""
    if proc is None:
        return None
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.returncode


def read_log(proc):
    try:
        with open(proc.log_path) as stream:
            return stream.read()
    except (AttributeError, OSError):
        return ''
