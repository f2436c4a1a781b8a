#!/usr/bin/python3
"""Throughput benchmark of ekf_node in event mode: one command, own ROS master.

Starts ekf.launch (mode:=event) on a private master port, publishes GPS, IMU and wheel
odometry at a target rate, and reads ekf_node's diagnostics until every message is
counted as received. Exits non-zero if any message was dropped or the sustained rate
is below --min-rate.
"""
import argparse
import os
import subprocess
import sys
import time

PORT = 11399
os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % PORT

import rospy  # noqa: E402  (the master URI must be set first)
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from sensor_msgs.msg import Imu, NavSatFix, NavSatStatus  # noqa: E402

SENSORS = ('gps', 'imu', 'wheel_odom')


def messages(datum, ticks):
    """(sensor, message) per tick: imu and odometry every tick, gps every other one."""
    gps = NavSatFix()
    gps.status.status = NavSatStatus.STATUS_FIX
    gps.latitude, gps.longitude, gps.altitude = datum
    gps.position_covariance = [0.0625, 0, 0, 0, 0.0625, 0, 0, 0, 0.25]
    gps.position_covariance_type = NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN
    imu = Imu()
    imu.orientation.w = 1.0
    imu.orientation_covariance[0] = -1.0
    imu.angular_velocity_covariance[8] = 1e-4
    odom = Odometry()
    odom.pose.pose.orientation.w = 1.0
    odom.twist.covariance[0] = odom.twist.covariance[35] = 4e-4
    for k in range(ticks):
        stamp = rospy.Time(100, 0) + rospy.Duration(0, k * 1000000)
        for name, msg in (('imu', imu), ('wheel_odom', odom)) + ((('gps', gps),) if k % 2 else ()):
            msg.header.stamp = stamp
            yield name, msg


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--rate', type=float, default=6000.0, help='target messages/s')
    parser.add_argument('--count', type=int, default=30000, help='messages to publish')
    parser.add_argument('--min-rate', type=float, default=5000.0, help='pass threshold')
    args = parser.parse_args()

    core = subprocess.Popen(['roscore', '-p', str(PORT)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    node = None
    try:
        time.sleep(2.0)
        node = subprocess.Popen(['roslaunch', '-p', str(PORT), 'ekf_dqn_estimation',
                                 'ekf.launch', 'mode:=event', 'output:=log'],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return run(args)
    finally:
        for proc in (node, core):
            if proc is not None:
                proc.terminate()
                proc.wait()


def run(args):
    rospy.init_node('ekf_throughput_bench', disable_signals=True)
    counters = {}

    def on_diag(msg):
        for s in msg.status:
            for kv in s.values:
                counters[(s.name.replace('ekf_node: ', ''), kv.key)] = int(kv.value)
    rospy.Subscriber('diagnostics', DiagnosticArray, on_diag, queue_size=10)
    pubs = {'gps': rospy.Publisher('gps/fix', NavSatFix, queue_size=100000),
            'imu': rospy.Publisher('imu/data', Imu, queue_size=100000),
            'wheel_odom': rospy.Publisher('wheel_odom', Odometry, queue_size=100000)}
    deadline = time.time() + 30.0
    while time.time() < deadline and not (
            all(p.get_num_connections() > 0 for p in pubs.values()) and counters):
        time.sleep(0.05)
    if not counters:
        print('ekf_node did not come up', file=sys.stderr)
        return 1
    datum = tuple(rospy.get_param('/ekf_node/datum/' + k)
                  for k in ('latitude', 'longitude', 'altitude'))

    ticks = int(args.count / 2.5) + 1
    plan = list(messages(datum, ticks))[:args.count]
    sent = dict.fromkeys(SENSORS, 0)
    start = time.perf_counter()
    for i, (name, msg) in enumerate(plan):
        while time.perf_counter() < start + i / args.rate:
            pass  # pace: sleep() is far too coarse at these rates
        pubs[name].publish(msg)
        sent[name] += 1
    publish_s = time.perf_counter() - start

    def received(name):
        return counters.get((name, 'received'), 0)
    deadline = time.time() + 30.0
    while time.time() < deadline and any(received(n) < sent[n] for n in SENSORS):
        time.sleep(0.05)
    drained_s = time.perf_counter() - start
    total_sent = sum(sent.values())
    total_received = sum(received(n) for n in SENSORS)

    header = ('topic', 'sent', 'received', 'accepted', 'stale', 'dropped')
    print('%-12s %8s %9s %9s %8s %8s' % header)
    for n in SENSORS:
        print('%-12s %8d %9d %9d %8d %8d' % (n, sent[n], received(n),
                                             counters.get((n, 'accepted'), 0),
                                             counters.get((n, 'rejected_stale'), 0),
                                             sent[n] - received(n)))
    sustained = total_sent / publish_s
    print('published %d msgs in %.2f s: %.0f msgs/s sustained; all processed after %.2f s '
          '(%.0f msgs/s)' % (total_sent, publish_s, sustained, drained_s,
                             total_received / drained_s))
    ok = total_received == total_sent and sustained >= args.min_rate
    print('PASS' if ok else 'FAIL')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
