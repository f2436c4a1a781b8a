# safety_node (src/ekf_dqn_safety/README.md documents every key and why each default).
locator: near         # perception backend: near | columns (simulated people) | ssd | hog (real cameras)
threshold: 0.5        # near: a person is seen when p(person near) >= threshold
ssd:                  # the COCO person detector (graph paths: launch/safety.launch)
  input_size: 300     # px, square: the size it was trained at; smaller misses far people
  score_threshold: 0.3  # chosen on the annotated photos (models/MODEL_CARD.md)
hog:                  # OpenCV's HOG people detector, the baseline
  scan_width: 0       # px the image is scaled to before the scan; 0: as it comes
  hit_threshold: 0.0  # SVM margin a window needs
  score_threshold: 0.0  # on margin / (margin + 1)
clear_frames: 2       # fail-safe: good frames in a row before a bad or missing one is forgotten
camera_timeout: 1.0   # s (ROS time) from the last good frame to a command: brake after it
blank_depth: brake    # a frame with no valid depth pixel: brake (a bad frame) | sonar (no driving on; the sonar judges turns)
frame_wait: 2.0       # lockstep: wall s a command waits for its tick's frame and scan, then brakes
threads: 2            # OpenCV threads for inference
use_sonar: true       # track sonar returns the camera cannot label as possibly people
sonar_range: 2.5      # m: farther returns cannot matter within a protective time
camera:               # the camera as mounted (config/sensors.yaml's camera)
  hfov_deg: 57.0
  mount_x: 0.10
  mount_y: 0.0
  min_depth: 0.5      # m: nearer, the depth camera reads nothing (the sonar's job)
  max_depth: 4.5
ssm:                  # speed and separation monitoring
  reaction_time: 0.0  # s; 0: the period of the learner's commands (a command holds one tick)
  decel: 0.5          # m/s^2 of braking counted on (the P3-DX brakes harder)
  person_separation: 0.25   # m kept to a camera-labelled person: intrusion 0.1 + detection 0.13 + robot pose 0.02
  unknown_separation: 0.15  # m kept to an unlabelled sonar return: intrusion 0.1 + sonar 0.03 + pose 0.02
  person_approach_speed: 0.0  # m/s a person is assumed to close in at least; 0: their tracked velocity (study: docs/results/safety_study/study.md)
  standing_hypothesis: true  # a track that moves is also judged standing where it is (a person may stop; a noisy velocity may say they leave; study: docs/results/safety_study_default/study.md)
  slack: 0.02         # m a turn in place may sweep a corner closer
  time_step: 0.05     # s between predicted poses
  speed_steps: 20     # commands tried: the learner's times 20/20, 19/20, ..., 1/20
  back_away_speed: 0.0  # m/s; > 0 lets the robot reverse away from someone closing in
  escape: false       # true: when every speed is refused, the motion that leaves the most room
  turn_away_speed: 0.5  # rad/s; when the command and its turn are refused, turn in place the way that leaves more room, if no one comes closer; 0: stop (study: docs/results/safety_study_default/study.md)
  turn_away_after: 0.0  # s; > 0: refused this long in a row, the node's turn (kept one way) replaces the learner's own
  lookahead: 0.0      # s; > 0: also refuse a command that, kept this long, meets someone
  robot_length: 0.455 # m, the body box (config/robot.yaml)
  robot_width: 0.381
tracks:
  gate: 0.6           # m: a detection farther than this from every track starts a new one
  timeout: 1.0        # s a track is kept without a detection (a person who left the view)
  accel_sigma: 2.0    # m/s^2: how fast walkers change velocity
  camera_sigma: 0.15  # m, error of a camera person point
  sonar_sigma: 0.05   # m, error of a sonar return
