"""The robot and the datum are config/robot.yaml's and config/datum.yaml's: the learner's
config defaults (used only by ROS-free tools and tests; learner_node takes ~robot and
~datum from those files) must not drift from them."""
import os

import yaml

from ekf_dqn_learning.config import DEFAULTS

CONFIG = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', '..', 'config')


def load(name):
    with open(os.path.join(CONFIG, name)) as stream:
        return yaml.safe_load(stream)


def test_robot_defaults_are_config_robot_yaml():
    robot = load('robot.yaml')['robot']
    for key, value in DEFAULTS['robot'].items():
        assert value == robot[key], key


def test_datum_default_is_config_datum_yaml():
    assert DEFAULTS['features']['gps_datum'] == load('datum.yaml')['datum']
