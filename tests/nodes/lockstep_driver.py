"""Drives simulator_node (and ekf_node) in lockstep from a rostest client.

The driver plays the learner's part of the lockstep protocol: sim/reset with a seed, then
for every tick k it waits until tick k is complete -- the simulator's mission/status
manifest, every listed sensor topic, and (with the EKF) ekf/odom and ekf/prediction
stamped t_k -- and answers with nav/cmd_vel stamped exactly t_k. Ticks are assembled by
the learner's own ROS-free TickAssembler, so nothing depends on message timing.

`scripted_route` is the waypoint controller of ekf_dqn_sim/scripted_policy.h (only the
paper's three wheel-speed actions), steering on the ground-truth pose at the next target:
it finishes track.yaml in 400 ticks without a collision.
"""
import collections
import math
import os
import time

import rospy
import yaml
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, NavSatFix, PointCloud2

from ekf_dqn_learning.actions import ActionSet
from ekf_dqn_learning.tick_sync import STATUS_TOPIC, SharedTickAssembler
from ekf_dqn_learning_ros.conversions import stamp_ns, yaw_of
from ekf_dqn_msgs.msg import MissionStatus, StatePrediction
from ekf_dqn_msgs.srv import ResetEpisode

# (w_l, w_r) rad/s: forward, turn right, turn left (paper Section 4.1), on the P3-DX drive
# of config/robot.yaml (the simulator's).
with open(os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', 'config',
                       'robot.yaml')) as _robot_file:
    _ROBOT = yaml.safe_load(_robot_file)['robot']
PAPER_ACTIONS = ActionSet(((3.0, 3.0), (1.5, 1.0), (1.0, 1.5)), _ROBOT['wheel_radius'],
                          _ROBOT['wheel_separation'])

SIM_TOPICS = collections.OrderedDict([
    ('gps/fix', NavSatFix), ('imu/data', Imu), ('wheel_odom', Odometry),
    ('sonar', PointCloud2), ('ground_truth/odom', Odometry),
    ('initialpose', PoseWithCovarianceStamped)])
EKF_TOPICS = collections.OrderedDict([('ekf/odom', Odometry),
                                      ('ekf/prediction', StatePrediction)])


# sim/reset calls before a missing tick 0 fails the test.
RESET_ATTEMPTS = 3


class LockstepError(AssertionError):
    """The stack did not answer the lockstep protocol in time."""


def ros_time(ns):
    return rospy.Time(ns // 10**9, ns % 10**9)


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def load_targets(world_file):
    with open(world_file) as stream:
        world = yaml.safe_load(stream)
    return [tuple(t['center']) for t in world['targets']]


def scripted_route(targets, deadband=0.1):
    """Controller(tick) -> (v, omega): bang-bang heading control toward the next target."""
    def control(tick):
        pose = tick.messages['ground_truth/odom'].pose.pose
        goal = targets[min(tick.status.next_target, len(targets) - 1)]
        bearing = wrap(math.atan2(goal[1] - pose.position.y, goal[0] - pose.position.x)
                       - yaw_of(pose.orientation))
        action = 2 if bearing > deadband else 1 if bearing < -deadband else 0
        return PAPER_ACTIONS.twist(action)
    return control


class LockstepDriver:
    """`with_ekf`: also wait for ekf/odom + ekf/prediction of every tick before answering."""

    def __init__(self, with_ekf=True, tick_timeout=10.0):
        self.with_ekf = with_ekf
        self.tick_timeout = tick_timeout
        required = list(EKF_TOPICS) if with_ekf else []
        self._assembler = SharedTickAssembler(SIM_TOPICS, required)
        self.ekf_odom_stamps = collections.Counter()  # every ekf/odom received, by stamp
        self.commands = []                            # every TwistStamped we published
        self._stamp = None
        self._subs = [rospy.Subscriber(STATUS_TOPIC, MissionStatus, self._on_status,
                                       queue_size=1000, tcp_nodelay=True)]
        topics = dict(SIM_TOPICS)
        if with_ekf:
            topics.update(EKF_TOPICS)
        for topic, msg_type in topics.items():
            self._subs.append(rospy.Subscriber(topic, msg_type, self._store, callback_args=topic,
                                               queue_size=1000, tcp_nodelay=True))
        self._cmd = rospy.Publisher('nav/cmd_vel', TwistStamped, queue_size=100,
                                    tcp_nodelay=True)
        self._reset = None

    def _store(self, msg, topic):
        stamp = stamp_ns(msg.header.stamp)
        if topic == 'ekf/odom':
            # Only this subscriber's thread writes the counter.
            self.ekf_odom_stamps[stamp] += 1
        self._assembler.add(topic, stamp, msg)

    def _on_status(self, msg):
        self._assembler.add_status(stamp_ns(msg.header.stamp), msg, msg.sensors, msg.tick)

    def connect(self, timeout=30.0):
        """Waits for sim/reset and for every topic we need to be connected."""
        deadline = time.monotonic() + timeout
        rospy.wait_for_service('sim/reset', timeout=timeout)
        self._reset = rospy.ServiceProxy('sim/reset', ResetEpisode)
        # nav/cmd_vel: the simulator and the EKF (a command the EKF misses stalls it).
        endpoints = [(self._cmd, 2 if self.with_ekf else 1)]
        endpoints += [(s, 1) for s in self._subs
                      if s.name.lstrip('/') in (STATUS_TOPIC, 'ground_truth/odom',
                                                'ekf/odom', 'ekf/prediction')]
        for endpoint, wanted in endpoints:
            while endpoint.get_num_connections() < wanted:
                if time.monotonic() > deadline or rospy.is_shutdown():
                    raise LockstepError('%s: nobody connected within %.0f s'
                                        % (endpoint.name, timeout))
                time.sleep(0.05)

    def reset(self, seed):
        """Starts an episode; returns its tick 0."""
        if self._reset is None:
            self.connect()
        for attempt in range(1, RESET_ATTEMPTS + 1):
            resp = self._reset(seed=seed, randomize_start=False, use_start_pose=False)
            if not resp.success:
                raise LockstepError('sim/reset refused: %s' % resp.message)
            t0 = stamp_ns(resp.stamp)
            try:
                tick = self._wait_tick(t0 - 1, 'tick 0')
                break
            except LockstepError:
                # As the learner does (lockstep_env.py): a node whose links to the
                # simulator came up after tick 0 was sent (a loaded machine) missed it, and
                # a fresh reset with the same seed replays it exactly.
                if attempt == RESET_ATTEMPTS:
                    raise
                rospy.logwarn('tick 0 incomplete after reset (attempt %d); resetting again',
                              attempt)
        if tick.stamp_ns != t0 or tick.status.tick != 0:
            raise LockstepError('expected tick 0 at %d ns, got tick %d at %d ns'
                                % (t0, tick.status.tick, tick.stamp_ns))
        return tick

    def step(self, v, omega):
        """Answers the current tick with (v, omega); returns the next tick."""
        cmd = TwistStamped()
        cmd.header.stamp = ros_time(self._stamp)
        cmd.header.frame_id = 'base_link'
        cmd.twist.linear.x = v
        cmd.twist.angular.z = omega
        self._cmd.publish(cmd)
        self.commands.append(cmd)
        return self._wait_tick(self._stamp, 'the tick after %d ns' % self._stamp)

    def drive(self, seed, controller, max_ticks):
        """Episode `seed` for up to `max_ticks` commands or until done: every tick, in order."""
        ticks = [self.reset(seed)]
        while not ticks[-1].status.done and len(ticks) <= max_ticks:
            ticks.append(self.step(*controller(ticks[-1])))
        return ticks

    def _wait_tick(self, after_ns, what):
        tick = self._assembler.wait_take(after_ns, self.tick_timeout, rospy.is_shutdown)
        if tick is None:
            raise LockstepError('no complete %s within %.1f s (missing %s)'
                                % (what, self.tick_timeout,
                                   ', '.join(sorted(self._assembler.missing_after(after_ns)))))
        self._stamp = tick.stamp_ns
        return tick

    def close(self):
        for sub in self._subs:
            sub.unregister()
        self._cmd.unregister()
