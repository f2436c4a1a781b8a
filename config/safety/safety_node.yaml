# safety_node (src/ekf_dqn_safety/README.md documents every key).
threshold: 0.5        # brake when p(person near) >= threshold
clear_frames: 2       # consecutive clear frames before the brake is released
camera_timeout: 1.0   # s (ROS time) from the last good frame to a command: brake after it
frame_wait: 2.0       # lockstep: wall s a command waits for its tick's frame, then brakes
threads: 2            # OpenCV threads for inference
