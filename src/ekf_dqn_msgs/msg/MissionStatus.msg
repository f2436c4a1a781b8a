# Mission state of the simulator at one control tick. Published last in every
# tick, after every sensor message of that tick, and doubles as the tick
# manifest: `sensors` names exactly the topics that carry a message stamped
# header.stamp for this tick, so a consumer knows when it has all of tick k.

uint8 TERM_NONE=0        # episode still running
uint8 TERM_SUCCESS=1     # all targets reached in order
uint8 TERM_COLLISION=2   # base touched a wall or obstacle
uint8 TERM_PERSON=3      # base touched a person
uint8 TERM_TIMEOUT=4     # max_steps ticks elapsed

std_msgs/Header header      # stamp = t_k (sim time of this tick); frame_id = map
uint32 episode              # episode counter, incremented by every sim/reset
uint32 tick                 # k: ticks since the episode's reset (0 right after reset)
uint32 max_steps            # ticks after which the episode ends as timeout
uint8 next_target           # index of the target to reach next; == num_targets when all are reached
uint8 num_targets           # number of targets in the world (3 on the paper's track)
string next_target_name     # colour name of the next target ("green", "white", "black", "" when done)
uint8 targets_reached       # targets reached so far in this episode
bool target_reached         # a target was reached during the tick that ended at t_k
float64 distance_to_target  # metres from base_link to the next target's centre (0 when all reached)
float64 progress            # metres the distance to the target that was active at t_{k-1} shrank over the last tick (Eq. 10's dist_{k-1} - dist_k)
bool collided               # base in contact with a wall or obstacle at t_k
bool hit_person             # base in contact with a person at t_k
bool done                   # the episode is over; the sim ignores commands until the next sim/reset
uint8 termination           # one of TERM_*
string termination_reason   # human-readable reason, e.g. "collision with wall_3"
# Ground truth for the safety metrics (logging and evaluation only; no node steers by them):
float64 min_person_separation  # m, smallest surface distance between the base and any person since the reset; -1 when the world has no people
float64 contact_speed       # m/s, the robot's speed toward the person at the contact that ended the episode (hit_person), else 0
bool robot_caused_contact   # hit_person while the robot moved toward the person faster than 0.1 m/s (slower: the person walked into it)
string[] sensors            # relative topic names published with this stamp before this message (tick manifest)
