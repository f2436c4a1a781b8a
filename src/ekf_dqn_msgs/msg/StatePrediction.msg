# The EKF's 1..P-step-ahead predictions made at tick k.
std_msgs/Header header            # stamp = t_k, the tick the prediction was made at; frame_id = map
string child_frame_id             # body frame the twists are expressed in (base_link)
float64 period                    # seconds between consecutive horizons (the control period)
geometry_msgs/Twist command       # body command held constant over the horizon (linear.x = v, angular.z = omega)
PredictedState[] states           # states[i] has horizon i + 1, for i in 0 .. P-1
