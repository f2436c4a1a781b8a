"""The simulator and EKF over ROS topics, as the trainer's Env (lockstep protocol).

reset: call sim/reset, then wait for the new episode's tick 0. step: publish nav/cmd_vel
stamped t_k, then wait for tick k+1. A tick is taken only when it is complete (see
ekf_dqn_learning.tick_sync), so what the learner sees never depends on message timing.
If no complete tick arrives within `step_timeout` wall seconds, the environment raises
SimulatorLost naming what it still waits for and what it knows of the nodes it waits on
(ekf_dqn_learning.stall: still registered with the master, answering, when they last sent
something, how long the last tick took), instead of hanging.
With a safety node (`safety=True`) each step also waits for the node's safety/status of
the command it sent, to record whether the command was replaced by a zero command.
"""

import threading
import time
import warnings
import xmlrpc.client

import rosgraph
import rospy
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, NavSatFix, PointCloud2

from ekf_dqn_learning.env import MissionEnv
from ekf_dqn_learning.errors import ObservationError
from ekf_dqn_learning.geodesy import EnuFrame
from ekf_dqn_learning.stall import PeerState, describe_stall
from ekf_dqn_learning.tick_sync import STATUS_TOPIC, SharedTickAssembler
from ekf_dqn_msgs.msg import MissionStatus, SafetyStatus, StatePrediction
from ekf_dqn_msgs.srv import ResetEpisode

from . import conversions

GPS, IMU, ODOM, START, SONAR = 'gps/fix', 'imu/data', 'wheel_odom', 'initialpose', 'sonar'
PREDICTION = 'ekf/prediction'
FILTERED = 'ekf/odom'  # the EKF's filtered state at t_k, for EKF-DQN(0)
SAFETY_STATUS = 'safety/status'
PING_TIMEOUT = 1.0  # wall s a node's XML-RPC API has to answer when a tick is overdue


class _TimeoutTransport(xmlrpc.client.Transport):
    def make_connection(self, host):
        connection = super().make_connection(host)
        connection.timeout = PING_TIMEOUT
        return connection


def node_responds(master, name):
    """Whether node `name` answers its XML-RPC API (a process that is gone or stopped
    does not, although the master may still list it)."""
    try:
        uri = master.lookupNode(name)
        code, _, _ = xmlrpc.client.ServerProxy(uri, transport=_TimeoutTransport()).getPid(
            rospy.get_name())
        return code == 1
    except (OSError, xmlrpc.client.Error, rosgraph.MasterException):
        return False


def _command_publisher(synchronous):
    """nav/cmd_vel. Synchronous (queue_size None): the command goes out on the caller's
    thread, with no hand-off to a sender thread per subscriber (a GIL switch each). In
    lockstep one command is in flight at a time, so there is nothing to queue. The price: a
    subscriber that stops reading (e.g. `rostopic echo | less`) blocks the publisher once
    its socket buffer is full, after thousands of commands. So the demo, which people watch
    that way, keeps rospy's queue. rospy warns about None as about a forgotten queue_size."""
    if not synchronous:
        return rospy.Publisher('nav/cmd_vel', TwistStamped, queue_size=10, tcp_nodelay=True)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', SyntaxWarning)
        return rospy.Publisher('nav/cmd_vel', TwistStamped, queue_size=None, tcp_nodelay=True)


class SimulatorLost(RuntimeError):
    """The simulator (or the EKF) stopped answering the lockstep protocol."""


class LockstepEnv(MissionEnv):

    def __init__(self, actions, datum, reward_fn, ekf_topic=None, need_sonar=False,
                 randomize_start=False, step_timeout=5.0, connect_timeout=30.0,
                 reset_attempts=3, safety=False, synchronous_commands=True):
        super().__init__(reward_fn)
        self.actions = actions
        self.enu = EnuFrame(datum['latitude'], datum['longitude'], datum['altitude'])
        self.randomize_start = randomize_start
        self.step_timeout = step_timeout
        self.connect_timeout = connect_timeout
        self.reset_attempts = reset_attempts
        # The EKF's output the state is made of (PREDICTION or FILTERED), None for DQN.
        if ekf_topic not in (None, PREDICTION, FILTERED):
            raise ValueError('ekf_topic must be None, %r or %r' % (PREDICTION, FILTERED))
        self.ekf_topic = ekf_topic
        required = [ekf_topic] if ekf_topic else []
        used = [GPS, IMU, ODOM, START] + ([SONAR] if need_sonar else [])
        self._assembler = SharedTickAssembler(used, required)
        # Set before the subscribers below: a realtime simulator's messages arrive at once.
        # For the step-timeout diagnosis: when each topic last brought a message (wall,
        # monotonic), who published the awaited topics at connect, the last tick's duration.
        self._last_seen = {}
        self._publishers = {}
        self._last_tick_s = None
        self._sent_at = None
        # Realtime simulator (make demo): commands sent after the simulator had already
        # published the next tick, i.e. applied one tick late (in lockstep never).
        self._newest_status_ns = -1
        self.commands_sent = 0
        self.commands_late = 0
        self._stamp_ns = None
        self._episode = None
        self._tick = None
        self._gps_xy = None
        self._held = {}
        self._start_yaw = 0.0
        self._odom_yaw0 = 0.0
        self._cmd = _command_publisher(synchronous_commands)
        self._subs = [self._subscribe(GPS, NavSatFix), self._subscribe(IMU, Imu),
                      self._subscribe(ODOM, Odometry),
                      self._subscribe(START, PoseWithCovarianceStamped),
                      rospy.Subscriber(STATUS_TOPIC, MissionStatus, self._on_status,
                                       queue_size=100, tcp_nodelay=True)]
        if ekf_topic == PREDICTION:
            self._subs.append(self._subscribe(PREDICTION, StatePrediction))
        elif ekf_topic == FILTERED:
            self._subs.append(self._subscribe(FILTERED, Odometry))
        if need_sonar:
            self._subs.append(self._subscribe(SONAR, PointCloud2))
        self.safety = safety
        self._braked = {}  # command stamp (ns) -> the safety node braked it
        self._braked_ready = threading.Condition()
        if safety:
            self._subs.append(rospy.Subscriber(SAFETY_STATUS, SafetyStatus, self._on_safety,
                                               queue_size=100, tcp_nodelay=True))
        self._reset = None

    # ------------------------------------------------------------------ callbacks

    def _subscribe(self, topic, msg_type):
        def store(msg):
            self._last_seen[topic] = time.monotonic()
            self._assembler.add(topic, conversions.stamp_ns(msg.header.stamp), msg)
        return rospy.Subscriber(topic, msg_type, store, queue_size=100, tcp_nodelay=True)

    def _on_safety(self, msg):
        with self._braked_ready:
            self._braked[conversions.stamp_ns(msg.header.stamp)] = bool(msg.braking)
            self._braked_ready.notify_all()

    def _safety_braked(self, stamp_ns):
        """Whether the safety node zeroed our command stamped `stamp_ns` (its status for a
        command is published before the gated command, so it is here or on its way)."""
        if not self.safety:
            return False
        deadline = time.monotonic() + self.step_timeout
        with self._braked_ready:
            while stamp_ns not in self._braked:
                left = deadline - time.monotonic()
                if left <= 0 or rospy.is_shutdown():
                    raise SimulatorLost('no safety/status for the command stamped %d ns within '
                                        '%.1f s: did safety_node die?'
                                        % (stamp_ns, self.step_timeout))
                self._braked_ready.wait(min(left, 0.1))
            braked = self._braked.pop(stamp_ns)
            for old in [s for s in self._braked if s < stamp_ns]:
                del self._braked[old]
        return braked

    def _on_status(self, msg):
        self._last_seen[STATUS_TOPIC] = time.monotonic()
        self._newest_status_ns = max(self._newest_status_ns,
                                     conversions.stamp_ns(msg.header.stamp))
        self._assembler.add_status(conversions.stamp_ns(msg.header.stamp), msg, msg.sensors,
                                   msg.tick)

    # ------------------------------------------------------------------ protocol

    def connect(self):
        """Waits until the simulator (and the EKF) are up and every link to us is open.

        Every link, not just one: a command that reaches the simulator but not yet the EKF
        (its connection to our new publisher still being set up) would leave the EKF
        waiting for it forever.
        """
        deadline = time.monotonic() + self.connect_timeout
        try:
            rospy.wait_for_service('sim/reset', timeout=self.connect_timeout)
        except rospy.ROSException:
            raise SimulatorLost('sim/reset did not appear within %.0f s: is simulator_node '
                                'running?' % self.connect_timeout) from None
        self._reset = rospy.ServiceProxy('sim/reset', ResetEpisode, persistent=True)
        master = rosgraph.Master(rospy.get_name())
        while True:
            lacking = self._unconnected(master)
            if not lacking:
                self._publishers = dict(master.getSystemState()[0])
                return
            if time.monotonic() > deadline:
                raise SimulatorLost('not connected after %.0f s: %s'
                                    % (self.connect_timeout, '; '.join(lacking)))
            if rospy.is_shutdown():
                raise SimulatorLost('ROS shut down while connecting')
            time.sleep(0.05)

    def _unconnected(self, master):
        """What still lacks a link: topics whose peers the master knows but we don't reach."""
        me = rospy.get_name()
        publishers, subscribers, _ = master.getSystemState()
        publishers, subscribers = dict(publishers), dict(subscribers)
        lacking = []
        peers = [n for n in subscribers.get(self._cmd.resolved_name, []) if n != me]
        if not peers:
            lacking.append('%s has no subscriber (simulator or safety node)'
                           % self._cmd.resolved_name)
        elif self._cmd.get_num_connections() < len(peers):
            lacking.append('%s reaches %d of %s' % (self._cmd.resolved_name,
                                                    self._cmd.get_num_connections(), peers))
        for sub in self._subs:
            peers = [n for n in publishers.get(sub.resolved_name, []) if n != me]
            needed = sub.resolved_name.endswith(STATUS_TOPIC) or \
                sub.resolved_name.endswith(PREDICTION)
            if needed and not peers:
                lacking.append('%s has no publisher' % sub.resolved_name)
            elif sub.get_num_connections() < len(peers):
                lacking.append('%s reached by %d of %s' % (sub.resolved_name,
                                                           sub.get_num_connections(), peers))
        return lacking

    def reset_mission(self, seed, world_file=''):
        """`world_file`: the simulator loads that world for the episode ('' keeps its own)."""
        if self._reset is None:
            self.connect()
        for attempt in range(1, self.reset_attempts + 1):
            resp = self._call_reset(seed, world_file)
            t0 = conversions.stamp_ns(resp.stamp)
            try:
                tick = self._wait_tick(after_ns=t0 - 1, what='tick 0 of episode %d'
                                       % resp.episode)
            except SimulatorLost:
                # A consumer that connected late misses tick 0; a fresh reset with the same
                # seed replays it exactly, so retrying keeps the run deterministic.
                if attempt == self.reset_attempts:
                    raise
                rospy.logwarn('tick 0 incomplete after reset (attempt %d); resetting again',
                              attempt)
                continue
            if tick.stamp_ns != t0 or tick.status.episode != resp.episode:
                raise SimulatorLost('expected tick 0 of episode %d at %d ns, got episode %d '
                                    'tick %d at %d ns' % (resp.episode, t0,
                                                          tick.status.episode,
                                                          tick.status.tick, tick.stamp_ns))
            self._gps_xy = None
            self._held = {}
            self._episode = resp.episode
            return self._observe(tick)
        raise AssertionError('unreachable')

    def advance(self, action):
        self.start_advance(action)
        return self.finish_advance()

    def start_advance(self, action):
        """Publishes the command for the current tick; finish_advance() waits for the next."""
        v, omega = self.actions.twist(action)
        cmd = TwistStamped()
        cmd.header.stamp = rospy.Time(self._stamp_ns // 10**9, self._stamp_ns % 10**9)
        cmd.header.frame_id = 'base_link'
        cmd.twist.linear.x = v
        cmd.twist.angular.z = omega
        self._sent_at = time.monotonic()
        self._cmd.publish(cmd)
        self.commands_sent += 1
        if self._newest_status_ns > self._stamp_ns:
            self.commands_late += 1

    def finish_advance(self):
        sent_ns = self._stamp_ns
        tick = self._wait_tick(sent_ns, 'tick after %d ns' % sent_ns, started=self._sent_at)
        braked = self._safety_braked(sent_ns)
        status = tick.status
        if status.episode != self._episode or status.tick != self._tick + 1:
            # Someone else reset or drove the simulator: the transition would be a lie.
            raise SimulatorLost('expected tick %d of episode %d after our command, got tick %d '
                                'of episode %d: is another node driving the simulator?'
                                % (self._tick + 1, self._episode, status.tick, status.episode))
        obs = self._observe(tick)
        obs.safety_braked = braked
        return obs

    def stats(self):
        """For the demo's summary.json: how many commands missed their tick."""
        return {'commands_sent': self.commands_sent, 'commands_late': self.commands_late}

    # ------------------------------------------------------------------ internals

    def _call_reset(self, seed, world_file=''):
        try:
            resp = self._reset(seed=seed, randomize_start=self.randomize_start,
                               world_file=world_file)
        except (rospy.ServiceException, rospy.ROSException) as exc:
            raise SimulatorLost('sim/reset failed: %s' % exc) from None
        if not resp.success:
            raise SimulatorLost('sim/reset refused: %s' % resp.message)
        return resp

    def _wait_tick(self, after_ns, what, started=None):
        """`started`: when the tick was asked for (the command's send), for the stall report."""
        started = time.monotonic() if started is None else started
        tick = self._assembler.wait_take(after_ns, self.step_timeout, rospy.is_shutdown)
        if tick is None:
            missing = self._assembler.missing_after(after_ns)
            raise SimulatorLost(describe_stall(what, self.step_timeout, missing,
                                               self._peer_states(), self._last_tick_s))
        self._last_tick_s = time.monotonic() - started
        return tick

    def _peer_states(self):
        """What the master and the nodes themselves say about the simulator (and the EKF,
        for EKF-DQN), now that a tick is overdue."""
        roles = [('simulator_node', STATUS_TOPIC)]
        if self.ekf_topic:
            roles.append(('ekf_node', self.ekf_topic))
        me = rospy.get_name()
        master = rosgraph.Master(me)
        try:
            current = dict(master.getSystemState()[0])
        except (OSError, rosgraph.MasterException):
            current = {}  # the master itself is gone: so is every registration
        states = []
        now = time.monotonic()
        for role, topic in roles:
            resolved = rospy.resolve_name(topic)
            names = [n for n in self._publishers.get(resolved) or current.get(resolved, [])
                     if n != me]
            seen = self._last_seen.get(topic)
            since = now - seen if seen is not None else None
            if not names:
                states.append(PeerState(role, '', False, False, since))
            for name in names:
                registered = name in current.get(resolved, [])
                states.append(PeerState(role, name, registered,
                                        registered and node_responds(master, name), since))
        return states

    def _observe(self, tick):
        """Tick k's Observation; a sensor absent from tick k (slower rate, dropout) holds
        its last value, as a real driver's consumer would."""
        self._stamp_ns = tick.stamp_ns
        self._tick = tick.status.tick
        msgs = tick.messages
        if START in msgs:
            pose = msgs[START].pose.pose
            self._start_yaw = conversions.yaw_of(pose.orientation)
            self._odom_yaw0 = None
            if self._gps_xy is None:
                # Before the first fix of an episode the robot knows where it was placed.
                self._gps_xy = (pose.position.x, pose.position.y)
        if GPS in msgs and msgs[GPS].status.status >= 0:
            fix = msgs[GPS]
            self._gps_xy = self.enu.from_geodetic(fix.latitude, fix.longitude, fix.altitude)[:2]
        self._held.update({t: m for t, m in msgs.items() if t in (ODOM, IMU, SONAR)})
        if self._gps_xy is None:
            raise ObservationError('tick %d of episode %d has neither a GPS fix nor an '
                                   'initial pose' % (tick.status.tick, tick.status.episode))
        # After a reset the robot stands still: until the first odometry / IMU message of
        # an episode (dropout configured in sensors.yaml), its speeds are zero.
        odom, imu = self._held.get(ODOM), self._held.get(IMU)
        v = odom.twist.twist.linear.x if odom is not None else 0.0
        omega = imu.angular_velocity.z if imu is not None else 0.0
        yaw = self._start_yaw
        if odom is not None:
            odom_yaw = conversions.yaw_of(odom.pose.pose.orientation)
            if self._odom_yaw0 is None:
                self._odom_yaw0 = odom_yaw
            # Heading by dead reckoning from the start pose: the only heading a DQN state
            # may use without the EKF.
            yaw += odom_yaw - self._odom_yaw0
        sonar = self._held.get(SONAR)
        return conversions.observation(
            tick, self._gps_xy, v, omega, yaw,
            sonar=conversions.sonar_ranges(sonar) if sonar is not None else None,
            prediction=msgs.get(PREDICTION), filtered=msgs.get(FILTERED))
