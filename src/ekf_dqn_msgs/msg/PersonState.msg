# One person of the simulated world at one tick (ground truth; see People).
string name
geometry_msgs/Point position   # m, map frame; z = 0 (the person stands on the floor)
geometry_msgs/Vector3 velocity # m/s, map frame
float64 radius                 # m, of the capsule
float64 height                 # m
