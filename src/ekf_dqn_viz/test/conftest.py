import os
import sys

# The ROS-free module runs from the source tree: no catkin build needed.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
