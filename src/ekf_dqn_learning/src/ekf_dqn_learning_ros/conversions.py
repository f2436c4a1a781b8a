"""ROS messages -> the learner's plain Observation data."""

import math

from ekf_dqn_learning.observation import MissionState, Observation, PredictedState


def stamp_ns(stamp):
    return stamp.secs * 1_000_000_000 + stamp.nsecs


def yaw_of(quaternion):
    q = quaternion
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def mission_state(status):
    return MissionState(
        episode=status.episode, tick=status.tick, max_steps=status.max_steps,
        next_target=status.next_target, num_targets=status.num_targets,
        targets_reached=status.targets_reached, target_reached=status.target_reached,
        distance_to_target=status.distance_to_target, progress=status.progress,
        collided=status.collided, hit_person=status.hit_person, done=status.done,
        termination=status.termination, termination_reason=status.termination_reason)


def predicted_states(prediction):
    return [PredictedState(horizon=s.horizon, x=s.pose.pose.position.x,
                           y=s.pose.pose.position.y, yaw=yaw_of(s.pose.pose.orientation),
                           v=s.twist.twist.linear.x, omega=s.twist.twist.angular.z)
            for s in prediction.states]


def observation(tick, gps_xy, odom, imu, yaw, sonar_ranges=None, prediction=None):
    """Builds tick k's Observation; `gps_xy` is the latest fix in map ENU (held between fixes)."""
    return Observation(
        stamp=tick.stamp_ns * 1e-9, gps_x=gps_xy[0], gps_y=gps_xy[1],
        odom_v=odom.twist.twist.linear.x, imu_omega=imu.angular_velocity.z,
        mission=mission_state(tick.status), yaw=yaw, sonar_ranges=sonar_ranges,
        predictions=predicted_states(prediction) if prediction is not None else [])
