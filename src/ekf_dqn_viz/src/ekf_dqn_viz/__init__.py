"""ROS-free core of the demo's rviz helpers: markers from a world file and the stack's
messages' fields, and the topics an rviz config shows."""
