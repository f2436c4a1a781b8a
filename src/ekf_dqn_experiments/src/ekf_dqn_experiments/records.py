"""The recorded topics the report uses, turned from messages into plain arrays.

Every converter reads message attributes only (no ROS import), so the tests can feed it
stand-ins. Times are header stamps in integer nanoseconds: in lockstep every message of
tick k carries exactly t_k, so topics are joined by equal stamps.
"""

import math

import numpy as np

# Relative topic name -> what the report draws from it (said when the topic is missing).
TOPICS = {
    'mission/status': 'the episodes (ticks, contacts, terminations)',
    'ground_truth/odom': 'the true path and every error against ground truth',
    'gps/fix': 'the GPS fixes',
    'ekf/odom': 'the EKF estimate, its 2-sigma ellipses, errors and NEES',
    'ekf/prediction': 'the p-step predictions',
    'nav/cmd_vel': "the learner's commands (where the safety node slowed the robot)",
    'cmd_vel': 'the commands the base obeyed behind a safety node',
    'safety/status': 'where the safety node stopped the robot',
    'learner/episode': "the link between the bag's episodes and episodes.csv",
}
# Without a safety node these are not published at all; their absence is not a fault.
SAFETY_TOPICS = ('safety/status', 'cmd_vel')


def stamp_ns(stamp):
    return int(stamp.secs) * 1_000_000_000 + int(stamp.nsecs)


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def poses(messages):
    """Odometry -> {'t', 'x', 'y', 'yaw', 'cov'}: cov is the (n, 3, 3) covariance of
    (x, y, yaw), taken from the 6x6 pose covariance (x, y, z, roll, pitch, yaw)."""
    rows, covs = [], []
    for _, m in messages:
        p = m.pose.pose
        rows.append((stamp_ns(m.header.stamp), p.position.x, p.position.y, yaw_of(p.orientation)))
        c = np.asarray(m.pose.covariance, dtype=float).reshape(6, 6)
        covs.append(c[np.ix_((0, 1, 5), (0, 1, 5))])
    table = np.asarray(rows, dtype=float).reshape(-1, 4)
    return {'t': table[:, 0].astype(np.int64), 'x': table[:, 1], 'y': table[:, 2],
            'yaw': table[:, 3], 'cov': np.asarray(covs, dtype=float).reshape(-1, 3, 3)}


def gps_fixes(messages, enu):
    """NavSatFix -> {'t', 'x', 'y'} in map metres through `enu` (the run's datum); fixes
    the receiver flagged as no fix (status < 0) are left out."""
    rows = []
    for _, m in messages:
        if m.status.status < 0:
            continue
        east, north, _ = enu.from_geodetic(m.latitude, m.longitude, m.altitude)
        rows.append((stamp_ns(m.header.stamp), east, north))
    table = np.asarray(rows, dtype=float).reshape(-1, 3)
    return {'t': table[:, 0].astype(np.int64), 'x': table[:, 1], 'y': table[:, 2]}


def predictions(messages):
    """StatePrediction -> {'t': (n,), 'xy': (n, P, 2)}: the positions predicted at tick t
    for horizons 1..P (P the largest horizon of the run; shorter ones padded with NaN)."""
    stamps, states = [], []
    for _, m in messages:
        stamps.append(stamp_ns(m.header.stamp))
        states.append([(s.pose.pose.position.x, s.pose.pose.position.y) for s in m.states])
    horizon = max((len(s) for s in states), default=0)
    xy = np.full((len(states), horizon, 2), np.nan)
    for i, s in enumerate(states):
        if s:
            xy[i, :len(s)] = s
    return {'t': np.asarray(stamps, dtype=np.int64), 'xy': xy}


def commands(messages):
    """TwistStamped -> {stamp: (v, omega)}; of two commands with one stamp the first counts,
    as in the simulator."""
    out = {}
    for _, m in messages:
        out.setdefault(stamp_ns(m.header.stamp), (m.twist.linear.x, m.twist.angular.z))
    return out


def safety(messages):
    """SafetyStatus -> {stamp: (braking, reason)}."""
    return {stamp_ns(m.header.stamp): (bool(m.braking), str(m.reason)) for _, m in messages}


MISSION_FIELDS = ('episode', 'tick', 'collided', 'hit_person', 'done', 'termination',
                  'targets_reached')


def mission(messages):
    """MissionStatus -> list of dicts (stamp 't' plus MISSION_FIELDS and 'reason'),
    one per tick, in stamp order."""
    rows = [dict({f: getattr(m, f) for f in MISSION_FIELDS}, t=stamp_ns(m.header.stamp),
                 reason=str(m.termination_reason)) for _, m in messages]
    for row in rows:
        for f in ('collided', 'hit_person', 'done'):
            row[f] = bool(row[f])
    return sorted(rows, key=lambda r: r['t'])


def summaries(messages):
    """EpisodeSummary -> list of {'t', 'episode', 'steps', 'return'} in stamp order."""
    rows = [{'t': stamp_ns(m.header.stamp), 'episode': int(m.episode), 'steps': int(m.steps),
             'return': float(m.episode_return)} for _, m in messages]
    return sorted(rows, key=lambda r: r['t'])
