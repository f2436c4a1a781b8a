# One line of a learner run, published when an episode ends (mirrors episodes.csv).
std_msgs/Header header        # stamp = sim time at the end of the episode
string run_name               # runs/<run_name>/ folder of the run
string algorithm              # "dqn", "ekf_dqn", "qlearning"
uint32 seed                   # seed of the run
uint32 episode                # episode index, from 0
uint32 steps                  # control ticks in the episode
float64 episode_return        # sum of Eq. 10 rewards over the episode
float64 return_ma20           # moving average of episode_return over the last 20 episodes
bool success                  # all targets reached in order
uint8 targets_reached         # targets reached in the episode
bool collision                # ended by a collision with a wall or obstacle
bool hit_person               # ended by a contact with a person
bool timeout                  # ended by max_steps
float64 epsilon               # exploration rate used during the episode
float64 mean_loss             # mean TD loss of the network updates made in the episode (NaN if none)
float64 mean_q                # mean max-Q of the greedy action over the episode's steps
float64 sim_seconds           # simulated seconds of the episode
float64 wall_seconds          # wall seconds of the episode
