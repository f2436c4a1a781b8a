"""Small numpy worlds implementing MissionEnv, standing in for the lockstep simulator.

PointRobotWorld: a differential-drive robot in a walled rectangle, targets visited in order,
an optional standing person, noisy GPS/odometry/IMU and constant-command p-step predictions
in place of the EKF. LineWorld: a 1-D corridor, small enough that a DQN must solve it within
a few dozen episodes.
"""

import math
import os

import numpy as np
import yaml

from ekf_dqn_learning.actions import ActionSet
from ekf_dqn_learning.env import MissionEnv
from ekf_dqn_learning.observation import (TERM_COLLISION, TERM_NONE, TERM_PERSON, TERM_SUCCESS,
                                          TERM_TIMEOUT, MissionState, Observation,
                                          PredictedState)

# The drive of config/robot.yaml, as learner_node gets it (~robot).
with open(os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', '..', 'config',
                       'robot.yaml')) as _robot_file:
    ROBOT = yaml.safe_load(_robot_file)['robot']


class _Mission:
    """Target sequence bookkeeping shared by both worlds (what the sim puts in MissionStatus)."""

    def __init__(self, targets, radius, max_steps):
        self.targets = [tuple(map(float, t)) for t in targets]
        self.radius = float(radius)
        self.max_steps = int(max_steps)

    def start(self, position):
        self.tick = 0
        self.next_target = 0
        self.episode_done = False
        self.distance = self._distance(position)
        return self._state(False, 0.0, False, False, TERM_NONE, '')

    def _distance(self, position):
        if self.next_target >= len(self.targets):
            return 0.0
        tx, ty = self.targets[self.next_target]
        return math.hypot(position[0] - tx, position[1] - ty)

    def update(self, position, collided, hit_person):
        self.tick += 1
        progress = self.distance - self._distance(position)
        reached = False
        if not collided and not hit_person and self._distance(position) < self.radius:
            reached = True
            self.next_target += 1
        self.distance = self._distance(position)
        if collided:
            termination, reason = TERM_COLLISION, 'collision with wall'
        elif hit_person:
            termination, reason = TERM_PERSON, 'collision with person'
        elif self.next_target >= len(self.targets):
            termination, reason = TERM_SUCCESS, 'all targets reached'
        elif self.tick >= self.max_steps:
            termination, reason = TERM_TIMEOUT, 'max_steps'
        else:
            termination, reason = TERM_NONE, ''
        return self._state(reached, progress, collided, hit_person, termination, reason)

    def _state(self, reached, progress, collided, hit_person, termination, reason):
        return MissionState(
            episode=0, tick=self.tick, max_steps=self.max_steps, next_target=self.next_target,
            num_targets=len(self.targets), targets_reached=self.next_target,
            target_reached=reached, distance_to_target=self.distance, progress=progress,
            collided=collided, hit_person=hit_person, done=termination != TERM_NONE,
            termination=termination, termination_reason=reason)


class PointRobotWorld(MissionEnv):

    def __init__(self, actions=None, half_width=2.5, half_height=2.0, start=(-2.0, -1.5, 0.0),
                 targets=((0.0, -1.5), (1.5, 0.0), (0.0, 1.5)), target_radius=0.35,
                 person=(-1.0, 1.5), person_radius=0.25, robot_radius=0.2, period=0.5,
                 max_steps=60, horizons=2, gps_sigma=0.05, odom_sigma=0.01, imu_sigma=0.01,
                 reward_fn=None):
        super().__init__(reward_fn)
        self.actions = actions or ActionSet([[3.0, 3.0], [1.5, 1.0], [1.0, 1.5]],
                                            ROBOT['wheel_radius'], ROBOT['wheel_separation'])
        self.bounds = (half_width - robot_radius, half_height - robot_radius)
        self.start_pose = tuple(map(float, start))
        self.mission = _Mission(targets, target_radius, max_steps)
        self.person = person
        self.person_clearance = person_radius + robot_radius
        self.period = float(period)
        self.horizons = int(horizons)
        self.sigmas = (gps_sigma, odom_sigma, imu_sigma)
        self.global_tick = 0  # sim time never goes back, as in the real simulator

    def reset_mission(self, seed):
        self.rng = np.random.default_rng(seed)
        x, y, yaw = self.start_pose
        self.pose = np.array([x + self.rng.normal(0, 0.05), y + self.rng.normal(0, 0.05),
                              yaw + self.rng.normal(0, 0.05)])
        self.command = (0.0, 0.0)
        return self._observe(self.mission.start(self.pose))

    def advance(self, action):
        self.command = self.actions.twist(action)
        self.pose = self._propagate(self.pose, self.command, 1)
        self.global_tick += 1
        x, y = self.pose[0], self.pose[1]
        collided = abs(x) > self.bounds[0] or abs(y) > self.bounds[1]
        hit_person = (self.person is not None and
                      math.hypot(x - self.person[0], y - self.person[1]) < self.person_clearance)
        return self._observe(self.mission.update(self.pose, collided, hit_person))

    def _propagate(self, pose, command, ticks):
        v, omega = command
        x, y, yaw = pose
        for _ in range(ticks):
            # Exact unicycle arc for a constant (v, omega) held over one period.
            if abs(omega) < 1e-9:
                x += v * self.period * math.cos(yaw)
                y += v * self.period * math.sin(yaw)
            else:
                new_yaw = yaw + omega * self.period
                x += v / omega * (math.sin(new_yaw) - math.sin(yaw))
                y -= v / omega * (math.cos(new_yaw) - math.cos(yaw))
                yaw = new_yaw
        return np.array([x, y, yaw])

    def _observe(self, mission):
        gps_sigma, odom_sigma, imu_sigma = self.sigmas
        v, omega = self.command
        noisy_pose = self.pose + self.rng.normal(0, gps_sigma, size=3) * (1, 1, 0.1)
        predictions = []
        for p in range(1, self.horizons + 1):
            px, py, pyaw = self._propagate(noisy_pose, self.command, p)
            predictions.append(PredictedState(horizon=p, x=px, y=py, yaw=pyaw, v=v, omega=omega))
        return Observation(
            stamp=self.global_tick * self.period, gps_x=float(noisy_pose[0]),
            gps_y=float(noisy_pose[1]), odom_v=v * (1 + self.rng.normal(0, odom_sigma)),
            imu_omega=omega + self.rng.normal(0, imu_sigma), mission=mission,
            yaw=float(noisy_pose[2]), sonar_ranges=tuple([5.0] * 16), predictions=predictions)


class LineWorld(MissionEnv):
    """1-D corridor: action 0 moves forward, 1 back, 2 stays; wall behind, target ahead."""

    STEP = 0.1

    def __init__(self, target=1.0, wall=-0.25, max_steps=30, reward_fn=None):
        super().__init__(reward_fn)
        self.mission = _Mission([(target, 0.0)], self.STEP / 2, max_steps)
        self.wall = float(wall)
        self.global_tick = 0

    def reset_mission(self, seed):
        self.rng = np.random.default_rng(seed)
        self.position = 0.0
        self.velocity = 0.0
        return self._observe(self.mission.start((self.position, 0.0)))

    def advance(self, action):
        self.velocity = (self.STEP, -self.STEP, 0.0)[action]
        self.position = round(self.position + self.velocity, 9)
        self.global_tick += 1
        state = self.mission.update((self.position, 0.0), self.position < self.wall, False)
        return self._observe(state)

    def _observe(self, mission):
        return Observation(stamp=self.global_tick * 0.1, gps_x=self.position, gps_y=0.0,
                           odom_v=self.velocity, imu_omega=0.0, mission=mission)
