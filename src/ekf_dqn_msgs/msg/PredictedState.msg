# One p-step-ahead state predicted by the EKF.
uint32 horizon                                # p: number of control ticks ahead
time stamp                                    # the time the state is predicted for: t_k + p * period
geometry_msgs/PoseWithCovariance pose         # predicted pose in the prediction's frame (map), 6x6 covariance (x, y, z, roll, pitch, yaw)
geometry_msgs/TwistWithCovariance twist       # predicted body twist (linear.x = v, angular.z = omega) with covariance
