"""ROS messages -> the learner's plain Observation data."""

from ekf_dqn_learning.observation import (MissionState, Observation, PredictedState,
                                          yaw_from_quaternion)
from sensor_msgs import point_cloud2


def stamp_ns(stamp):
    return stamp.secs * 1_000_000_000 + stamp.nsecs


def yaw_of(quaternion):
    q = quaternion
    return yaw_from_quaternion(q.x, q.y, q.z, q.w)


def sonar_ranges(cloud):
    """The 16 ranges, in ring order, of the simulator's sonar PointCloud2 (field `range`)."""
    return tuple(float(p[0]) for p in point_cloud2.read_points(cloud, field_names=('range',)))


def mission_state(status):
    return MissionState(
        episode=status.episode, tick=status.tick, max_steps=status.max_steps,
        next_target=status.next_target, num_targets=status.num_targets,
        targets_reached=status.targets_reached, target_reached=status.target_reached,
        distance_to_target=status.distance_to_target, progress=status.progress,
        collided=status.collided, hit_person=status.hit_person, done=status.done,
        termination=status.termination, termination_reason=status.termination_reason,
        min_person_separation=status.min_person_separation, contact_speed=status.contact_speed,
        robot_caused_contact=status.robot_caused_contact)


def predicted_states(prediction):
    return [PredictedState(horizon=s.horizon, x=s.pose.pose.position.x,
                           y=s.pose.pose.position.y, yaw=yaw_of(s.pose.pose.orientation),
                           v=s.twist.twist.linear.x, omega=s.twist.twist.angular.z)
            for s in prediction.states]


def filtered_state(odom):
    """The EKF's filtered state at t_k (nav_msgs/Odometry on ekf/odom) as horizon 0."""
    return PredictedState(horizon=0, x=odom.pose.pose.position.x, y=odom.pose.pose.position.y,
                          yaw=yaw_of(odom.pose.pose.orientation), v=odom.twist.twist.linear.x,
                          omega=odom.twist.twist.angular.z)


def observation(tick, gps_xy, v, omega, yaw, sonar=None, prediction=None, filtered=None):
    """Builds tick k's Observation; `gps_xy` is the latest fix in map ENU (held between fixes)."""
    return Observation(
        stamp=tick.stamp_ns * 1e-9, gps_x=gps_xy[0], gps_y=gps_xy[1], odom_v=v, imu_omega=omega,
        mission=mission_state(tick.status), yaw=yaw, sonar_ranges=sonar,
        predictions=predicted_states(prediction) if prediction is not None else [],
        filtered=filtered_state(filtered) if filtered is not None else None)
