# Output of the camera safety module for one RGB-D frame or command.
std_msgs/Header header        # stamp = stamp of the frame (or command) the decision belongs to
bool braking                  # true while the safety module changes the learner's command (slows, stops or turns it; or brakes fail-safe)
float32 p_person_near         # the perception backend's highest person score of the last frame, in [0, 1] (near: p(person near))
float32 threshold             # probability above which the module brakes
string reason                 # why it brakes or releases ("person near", "no frame", "released", ...)
float32 inference_ms          # wall milliseconds of the last network inference
uint32 frames_classified      # frames classified since the node started
uint32 commands_gated         # commands replaced by a zero command since the node started
# Speed and separation monitoring (frame_id base_link for the geometry below):
float32 speed_scale           # share of the learner's command let through (1: untouched; 0: stopped, or turning in place)
float32 linear_out            # m/s forward of the command sent on cmd_vel
float32 angular_out           # rad/s of the command sent on cmd_vel
string limiting               # what limited it: "person 3", "sonar return 7", "" when nothing did
uint32 tracks                 # people and unlabelled sonar returns tracked now
float32 nearest_range         # m from the robot's body to the nearest track; -1 when none
float32 nearest_bearing       # rad in base_link (left positive) of that track
float32 nearest_closing_speed # m/s at which it approaches the robot's centre (negative: moving away)
string nearest_kind           # "person", "unknown" (a sonar return the camera cannot label) or ""
string locator                # the perception backend and its model
