# Output of the camera safety module for one RGB-D frame or command.
std_msgs/Header header        # stamp = stamp of the frame (or command) the decision belongs to
bool braking                  # true while the safety module overrides the learner with a zero command
float32 p_person_near         # classifier probability that a person is near, in [0, 1]
float32 threshold             # probability above which the module brakes
string reason                 # why it brakes or releases ("person near", "no frame", "released", ...)
float32 inference_ms          # wall milliseconds of the last network inference
uint32 frames_classified      # frames classified since the node started
uint32 commands_gated         # commands replaced by a zero command since the node started
