# Ground truth of every person in the simulated world at one tick, for logging, figures
# and metrics only: no node may steer by it (a real robot has no such topic).
std_msgs/Header header  # stamp = t_k; frame_id = map
PersonState[] people    # in world-file order
