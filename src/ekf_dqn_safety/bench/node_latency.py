#!/usr/bin/env python3
"""Safety node latency and the lockstep stack's tick rate with and without it.

Starts the simulator (lockstep, track_people.yaml) without safety_node and with it, once per
perception backend (--locators), on private master ports, and plays the learner: for every
tick it answers the manifest with a command. Prints a table: ticks/s of each graph, and per
tick the wall time from the moment the safety node could act (its frame pair and our command
both delivered) to the gated command's arrival.
"""
import argparse
import os
import subprocess
import threading
import time

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..',
                                    '..'))


MODELS = os.path.join(ROOT, 'src', 'ekf_dqn_safety', 'models')
# The node's ~locator and the model of each network backend; the box detectors (hog, ssd)
# run their own locator and take their graphs from safety.launch.
with open(os.path.join(MODELS, 'network_backends.yaml')) as _backends:
    NETWORK_BACKENDS = yaml.safe_load(_backends)


def run_graph(port, locator, ticks):
    """ticks/s and the latencies (ms) of one graph; locator None: no safety node."""
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    safety = locator is not None
    args = ['safety:=%s' % str(safety).lower()]
    if safety:
        backend = NETWORK_BACKENDS.get(locator, {'locator': locator,
                                                 'model': NETWORK_BACKENDS['near']['model']})
        args += ['safety_locator:=' + backend['locator'],
                 'safety_model:=' + os.path.join(MODELS, backend['model'])]
    launch = subprocess.Popen(
        ['roslaunch', '-p', str(port), '--skip-log-check',
         os.path.join(ROOT, 'launch', 'navigation.launch'), 'learner:=false', 'ekf:=false',
         'world:=' + os.path.join(ROOT, 'config', 'worlds', 'track_people.yaml')] + args,
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        out = subprocess.run(['/usr/bin/python3', os.path.realpath(__file__), '--client',
                              '--ticks', str(ticks), '--safety', str(int(safety))],
                             env=env, stdout=subprocess.PIPE, universal_newlines=True,
                             timeout=600)
        values = [float(v) for v in out.stdout.strip().splitlines()[-1].split()]
        return values[0], values[1:]
    finally:
        launch.terminate()
        launch.wait()


def client(ticks, safety):
    import rospy
    from geometry_msgs.msg import TwistStamped
    from sensor_msgs.msg import Image

    from ekf_dqn_msgs.msg import MissionStatus
    from ekf_dqn_msgs.srv import ResetEpisode

    import rosgraph
    deadline = time.monotonic() + 30
    while not rosgraph.is_master_online() and time.monotonic() < deadline:
        time.sleep(0.1)
    rospy.init_node('latency_bench', disable_signals=True)
    cond = threading.Condition()
    status, arrived, gated = {}, {}, {}

    def on_status(m):
        with cond:
            status[m.header.stamp.to_nsec()] = m
            cond.notify_all()

    def on_image(m):
        with cond:
            s = m.header.stamp.to_nsec()
            arrived[s] = max(arrived.get(s, 0.0), time.perf_counter())

    def on_cmd(m):
        with cond:
            gated[m.header.stamp.to_nsec()] = time.perf_counter()
            cond.notify_all()

    subs = [rospy.Subscriber('mission/status', MissionStatus, on_status, tcp_nodelay=True)]
    if safety:
        subs += [rospy.Subscriber(t, Image, on_image, tcp_nodelay=True)
                 for t in ('camera/rgb/image_raw', 'camera/depth/image_raw')]
        subs.append(rospy.Subscriber('cmd_vel', TwistStamped, on_cmd, tcp_nodelay=True))
    pub = rospy.Publisher('nav/cmd_vel', TwistStamped, queue_size=10, tcp_nodelay=True)
    rospy.wait_for_service('sim/reset')
    reset = rospy.ServiceProxy('sim/reset', ResetEpisode)
    while pub.get_num_connections() < 1:
        time.sleep(0.05)
    time.sleep(1.0)
    latencies, done_ticks = [], 0
    after = reset(seed=1, randomize_start=False).stamp.to_nsec() - 1
    start = time.perf_counter()
    while done_ticks < ticks:
        with cond:
            while not any(s > after for s in status):
                cond.wait(1.0)
            stamp = min(s for s in status if s > after)
            msg = status[stamp]
        if msg.done:
            after = reset(seed=1, randomize_start=False).stamp.to_nsec() - 1
            continue
        cmd = TwistStamped()
        cmd.header.stamp = msg.header.stamp
        sent = time.perf_counter()
        pub.publish(cmd)
        if safety:
            with cond:
                while stamp not in gated:
                    cond.wait(1.0)
                latencies.append(gated[stamp] - max(sent, arrived.get(stamp, sent)))
        after = stamp
        done_ticks += 1
    elapsed = time.perf_counter() - start
    print(ticks / elapsed, *[1e3 * v for v in latencies])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--ticks', type=int, default=600)
    ap.add_argument('--port', type=int, default=11541)
    ap.add_argument('--locators', default='near,near_small,columns,hog,ssd',
                    help='comma-separated safety backends, one graph each (default: all five)')
    ap.add_argument('--box-ticks', type=int, default=100,
                    help='ticks of the graphs with a box detector (ssd, hog: slower per frame)')
    ap.add_argument('--client', action='store_true', help=argparse.SUPPRESS)
    ap.add_argument('--safety', type=int, default=1, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.client:
        client(args.ticks, bool(args.safety))
        return
    locators = [v for v in args.locators.split(',') if v]
    rate, _ = run_graph(args.port, None, args.ticks)
    print('| graph (lockstep, track_people, no EKF, stand-in learner) | ticks | ticks/s | '
          'safety latency median ms | p95 ms |')
    print('|---|---|---|---|---|')
    print('| simulator, no camera subscriber | %d | %.0f | - | - |' % (args.ticks, rate))
    for i, locator in enumerate(locators):
        ticks = args.box_ticks if locator in ('ssd', 'hog') else args.ticks
        rate, lat = run_graph(args.port + 1 + i, locator, ticks)
        lat.sort()
        print('| simulator + safety_node, locator %s (camera rendered every tick) | %d | %.0f | '
              '%.2f | %.2f |' % (locator, ticks, rate, lat[len(lat) // 2],
                                 lat[int(len(lat) * 0.95)]), flush=True)


if __name__ == '__main__':
    main()
