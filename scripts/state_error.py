#!/usr/bin/env python3
"""How far each state source the learners can use is from the truth, from a recorded run.

    scripts/state_error.py runs/<run>/run.bag [--world config/worlds/track.yaml]

Reads a bag of `make run ... RECORD=1` and prints, per source, the RMSE against
ground_truth/odom at the time the state describes: position (m), heading (deg) and the
bearing of the active target (deg, the decision-relevant feature). Sources: the measured
state DQN sees at t_k (GPS fix held between fixes, heading by odometry dead reckoning from
the start pose, as lockstep_env builds it), the EKF estimate at t_k, and the EKF's p-step
predictions made at t_k for t_k + p * period (what EKF-DQN(p) sees).
"""

import argparse
import math
import os
import sys

import numpy as np
import rosbag
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))

from ekf_dqn_learning.geodesy import EnuFrame  # noqa: E402
from ekf_dqn_learning.observation import yaw_from_quaternion  # noqa: E402
from ekf_dqn_learning.world_targets import load_target_centres  # noqa: E402


def ns(stamp):
    return stamp.secs * 1_000_000_000 + stamp.nsecs


def yaw(q):
    return yaw_from_quaternion(q.x, q.y, q.z, q.w)


def wrap(angle):
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def read(bag_path):
    """Per topic: {stamp_ns: message}, in the bag's order."""
    topics = {}
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages():
            header = getattr(msg, 'header', None)
            if header is not None:
                topics.setdefault(topic.lstrip('/'), {})[ns(header.stamp)] = msg
    return topics


def measured_states(topics, enu):
    """(x, y, yaw) the DQN sees at each tick, rebuilt as lockstep_env does."""
    states = {}
    gps_xy, start_yaw, odom_yaw0, odom = None, 0.0, None, None
    fixes, starts, odoms = (topics.get(t, {}) for t in ('gps/fix', 'initialpose', 'wheel_odom'))
    for stamp in sorted(topics['ground_truth/odom']):
        if stamp in starts:
            pose = starts[stamp].pose.pose
            start_yaw, odom_yaw0, odom = yaw(pose.orientation), None, None
            gps_xy = (pose.position.x, pose.position.y)
        fix = fixes.get(stamp)
        if fix is not None and fix.status.status >= 0:
            gps_xy = enu.from_geodetic(fix.latitude, fix.longitude, fix.altitude)[:2]
        heading = start_yaw
        # A tick without odometry holds the last message of the episode, as lockstep_env does.
        odom = odoms.get(stamp, odom)
        if odom is not None:
            if odom_yaw0 is None:
                odom_yaw0 = yaw(odom.pose.pose.orientation)
            heading = start_yaw + yaw(odom.pose.pose.orientation) - odom_yaw0
        if gps_xy is not None:
            states[stamp] = (gps_xy[0], gps_xy[1], heading)
    return states


def errors(states, truth, next_target, targets):
    """RMSE of position, heading and target bearing of {stamp: (x, y, yaw)} vs truth."""
    dp, dyaw, dbearing = [], [], []
    for stamp, (x, y, heading) in states.items():
        if stamp not in truth:
            continue
        tx, ty, tyaw = truth[stamp]
        dp.append(math.hypot(x - tx, y - ty))
        dyaw.append(wrap(heading - tyaw))
        target = next_target.get(stamp)
        if target is not None and target < len(targets):
            gx, gy = targets[target]
            seen = wrap(math.atan2(gy - y, gx - x) - heading)
            true = wrap(math.atan2(gy - ty, gx - tx) - tyaw)
            dbearing.append(wrap(seen - true))

    def rmse(values):
        return float(np.sqrt(np.mean(np.square(values)))) if values else float('nan')
    return len(dp), rmse(dp), math.degrees(rmse(dyaw)), math.degrees(rmse(dbearing))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('bag')
    parser.add_argument('--world', default=os.path.join(ROOT, 'config', 'worlds', 'track.yaml'))
    parser.add_argument('--datum', default=os.path.join(ROOT, 'config', 'datum.yaml'))
    args = parser.parse_args(argv)
    with open(args.datum) as stream:
        datum = yaml.safe_load(stream)['datum']
    enu = EnuFrame(datum['latitude'], datum['longitude'], datum['altitude'])
    targets = load_target_centres(args.world)
    topics = read(args.bag)
    if 'ground_truth/odom' not in topics:
        print('state_error: %s has no ground_truth/odom (record with RECORD=1)' % args.bag,
              file=sys.stderr)
        return 2
    truth = {s: (m.pose.pose.position.x, m.pose.pose.position.y, yaw(m.pose.pose.orientation))
             for s, m in topics['ground_truth/odom'].items()}
    next_target = {s: m.next_target for s, m in topics.get('mission/status', {}).items()}
    rows = [('measured (GPS, odometry heading), t_k', measured_states(topics, enu),
             next_target)]
    estimate = {s: (m.pose.pose.position.x, m.pose.pose.position.y, yaw(m.pose.pose.orientation))
                for s, m in topics.get('ekf/odom', {}).items()}
    if estimate:
        rows.append(('EKF estimate, t_k', estimate, next_target))
    episode_at = {s: m.episode for s, m in topics.get('mission/status', {}).items()}
    by_horizon = {}
    for stamp, msg in topics.get('ekf/prediction', {}).items():
        for state in msg.states:
            # A prediction past the episode's last tick points at the next episode's start.
            if episode_at.get(ns(state.stamp)) != episode_at.get(stamp):
                continue
            pose = state.pose.pose
            # The feature at tick k is built with tick k's next target.
            by_horizon.setdefault(state.horizon, ({}, {}))
            states, targets_at = by_horizon[state.horizon]
            states[ns(state.stamp)] = (pose.position.x, pose.position.y, yaw(pose.orientation))
            if stamp in next_target:
                targets_at[ns(state.stamp)] = next_target[stamp]
    for horizon in sorted(by_horizon):
        states, targets_at = by_horizon[horizon]
        rows.append(('EKF prediction p=%d, t_k + %d ticks' % (horizon, horizon), states,
                     targets_at))
    print('| state source | ticks | position RMSE (m) | heading RMSE (deg) | '
          'target bearing RMSE (deg) |')
    print('|---|---|---|---|---|')
    for name, states, targets_at in rows:
        count, position, heading, bearing = errors(states, truth, targets_at, targets)
        print('| %s | %d | %.3f | %.2f | %.2f |' % (name, count, position, heading, bearing))
    return 0


if __name__ == '__main__':
    sys.exit(main())
