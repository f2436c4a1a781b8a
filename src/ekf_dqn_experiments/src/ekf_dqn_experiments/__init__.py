"""Experiments and reports over finished runs (ROS-free but for reading bags, which the
rosbag Python API does without a master). Today: the run report from a run's rosbag."""
