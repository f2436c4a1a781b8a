"""Plain data the ROS glue (or a test environment) fills once per control tick.

Units are SI, frames as in REP-103/105: positions in the `map` ENU frame (metres, origin at
the GPS datum), yaw in radians counter-clockwise from east, body speeds in m/s and rad/s.
"""

import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

# Mirrors ekf_dqn_msgs/MissionStatus TERM_* so this module stays ROS-free.
TERM_NONE = 0
TERM_SUCCESS = 1
TERM_COLLISION = 2
TERM_PERSON = 3
TERM_TIMEOUT = 4


@dataclass
class MissionState:
    """The fields of ekf_dqn_msgs/MissionStatus the learner uses, for tick k."""

    episode: int = 0
    tick: int = 0
    max_steps: int = 0
    next_target: int = 0
    num_targets: int = 3
    targets_reached: int = 0
    target_reached: bool = False     # a target was reached during the tick that ended at t_k
    distance_to_target: float = 0.0  # m, to the next target's centre
    progress: float = 0.0            # m, dist_{k-1} - dist_k to the target active at t_{k-1}
    collided: bool = False           # touching a wall or obstacle
    hit_person: bool = False         # touching a person
    done: bool = False
    termination: int = TERM_NONE     # one of TERM_*
    termination_reason: str = ''
    # Ground truth for the safety metrics, recorded per episode and never a feature:
    min_person_separation: float = -1.0  # m, nearest base-to-person gap so far; -1: no people
    contact_speed: float = 0.0           # m/s, the robot's speed toward the person it touched
    robot_caused_contact: bool = False   # hit_person while driving toward them (> 0.1 m/s)


@dataclass
class PredictedState:
    """One EKF p-step-ahead state (ekf_dqn_msgs/PredictedState reduced to what the DQN uses)."""

    horizon: int     # p, control ticks ahead
    x: float         # m, map
    y: float         # m, map
    yaw: float       # rad, map
    v: float         # m/s, body forward speed (twist.linear.x)
    omega: float     # rad/s, body yaw rate (twist.angular.z)


@dataclass
class Observation:
    """Everything the learner sees at tick k.

    gps_x/gps_y: the latest GPS fix converted to map ENU (see geodesy.EnuFrame); GPS runs
    slower than the control tick, so between fixes the glue repeats the last fix.
    odom_v: wheel odometry twist.linear.x. imu_omega: IMU angular_velocity.z.
    yaw: heading used only by the optional heading feature (e.g. from ekf/odom).
    predictions: the EKF's states for horizons 1..P made at tick k (ekf/prediction),
    predictions[i].horizon == i + 1; empty when the algorithm does not need them.
    filtered: the EKF's filtered state at t_k (ekf/odom) as a horizon-0 PredictedState, for
    EKF-DQN(0); None when the algorithm does not need it.
    """

    stamp: float                      # s, sim time t_k
    gps_x: float
    gps_y: float
    odom_v: float
    imu_omega: float
    mission: MissionState
    yaw: float = 0.0
    sonar_ranges: Optional[Tuple[float, ...]] = None  # m, the 16 P3-DX sonars in ring order
    predictions: List[PredictedState] = field(default_factory=list)
    filtered: Optional[PredictedState] = None
    # The safety node replaced the command applied over the tick that ended at t_k by a
    # zero command (always False without a safety node).
    safety_braked: bool = False


def yaw_from_quaternion(x, y, z, w):
    """Yaw in rad about +z of a geometry_msgs/Quaternion (for PredictedState and Observation)."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
