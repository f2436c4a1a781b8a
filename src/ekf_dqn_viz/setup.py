# Do not run this by hand: catkin_python_setup() in CMakeLists.txt calls it.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=['ekf_dqn_viz'],
    package_dir={'': 'src'},
))
