#!/usr/bin/python3
"""Lockstep-through-ROS benchmark of simulator_node.

Starts a private ROS master, runs simulator_node in lockstep against
sim_bench_echo (status only, then all sensors + camera), then a bare
TwistStamped ping-pong, and prints ticks/s, the ratio to the ping-pong and the
simulator's peak RSS (VmHWM). Usage (workspace sourced):
    rosrun ekf_dqn_sim lockstep_bench.py [--ticks N] [--world FILE]
"""
import argparse
import os
import re
import signal
import subprocess
import sys
import time

import rosgraph
import rospkg
import yaml

REPO = os.path.realpath(os.path.join(rospkg.RosPack().get_path('ekf_dqn_sim'), '..', '..'))


def wait_master(env, timeout=20.0):
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    end = time.time() + timeout
    while time.time() < end:
        if rosgraph.is_master_online():
            return
        time.sleep(0.2)
    sys.exit('ROS master did not come up')


def stop(proc):
    """SIGINT lets a roscpp node unregister from the master before it exits."""
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def vm_hwm_kb(pid):
    try:
        with open('/proc/%d/status' % pid) as f:
            m = re.search(r'VmHWM:\s+(\d+) kB', f.read())
            return int(m.group(1)) if m else -1
    except OSError:
        return -1


def upload_params(env, world):
    import rosparam
    for name in ('sim.yaml', 'robot.yaml', 'sensors.yaml', 'datum.yaml'):
        with open(os.path.join(REPO, 'config', name)) as f:
            rosparam.upload_params('/simulator', yaml.safe_load(f))
    rosparam.upload_params('/simulator', {'world_file': world, 'mode': 'lockstep'})


def run_lockstep(env, ticks, sensors):
    sim = subprocess.Popen(['rosrun', 'ekf_dqn_sim', 'simulator_node', '__name:=simulator'],
                           env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        out = subprocess.run(
            ['rosrun', 'ekf_dqn_sim', 'sim_bench_echo', '__name:=bench_echo',
             '_ticks:=%d' % ticks, '_subscribe_sensors:=%s' % ('true' if sensors else 'false')],
            env=env, stdout=subprocess.PIPE, universal_newlines=True, timeout=600).stdout
        rss = vm_hwm_kb(sim.pid)
    finally:
        stop(sim)
    m = re.search(r'ticks_per_s (\d+)', out)
    return (float(m.group(1)) if m else float('nan')), rss


def run_ping_pong(env, n):
    pong = subprocess.Popen(['rosrun', 'ekf_dqn_sim', 'sim_bench_ping_pong', 'pong'], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        out = subprocess.run(['rosrun', 'ekf_dqn_sim', 'sim_bench_ping_pong', 'ping', str(n)],
                             env=env, stdout=subprocess.PIPE, universal_newlines=True,
                             timeout=600).stdout
    finally:
        stop(pong)
    m = re.search(r'per_s (\d+)', out)
    return float(m.group(1)) if m else float('nan')


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--ticks', type=int, default=5000)
    ap.add_argument('--world', default=os.path.join(REPO, 'config', 'worlds', 'track.yaml'))
    ap.add_argument('--port', type=int, default=11311 + 100 + os.getpid() % 500)
    args = ap.parse_args()

    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % args.port)
    env.pop('ROS_NAMESPACE', None)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(args.port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_master(env)
        upload_params(env, args.world)
        bare, bare_rss = run_lockstep(env, args.ticks, sensors=False)
        full, full_rss = run_lockstep(env, args.ticks, sensors=True)
        ping = run_ping_pong(env, args.ticks)
    finally:
        stop(master)

    print('| lockstep through ROS (%d ticks) | ticks/s | vs ping-pong | sim VmHWM MB |'
          % args.ticks)
    print('|---|---:|---:|---:|')
    print('| sim + echo (mission/status only) | %.0f | %.2f | %.1f |'
          % (bare, bare / ping, bare_rss / 1024.0))
    print('| sim + echo subscribing all sensors + camera | %.0f | %.2f | %.1f |'
          % (full, full / ping, full_rss / 1024.0))
    print('| bare TwistStamped ping-pong (round trips/s) | %.0f | 1.00 | - |' % ping)


if __name__ == '__main__':
    main()
