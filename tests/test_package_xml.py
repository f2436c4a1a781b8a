"""tests/package.xml declares every ROS package its test nodes import or start, so that
rosdep and an installed workspace have them (a missing one only showed when a test ran)."""
import os
import re
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.realpath(__file__))
# Python modules that are not ROS packages of their own name.
MODULE_PACKAGE = {'ekf_dqn_learning_ros': 'ekf_dqn_learning', 'yaml': 'python3-yaml',
                  'numpy': 'python3-numpy', 'scipy': 'python3-scipy'}
# The standard library needs no declaration; nor do the test nodes' own helper modules.
STDLIB_OR_LOCAL = set(sys.stdlib_module_names) | {
    'bag_replay', 'learner_process', 'lockstep_driver', 'stack_process'}


def declared():
    root = ET.parse(os.path.join(HERE, 'package.xml')).getroot()
    return {e.text for e in root if e.tag.endswith('depend')}


def used():
    needed = set()
    nodes = os.path.join(HERE, 'nodes')
    for name in os.listdir(nodes):
        if not name.endswith('.py'):
            continue
        with open(os.path.join(nodes, name)) as stream:
            text = stream.read()
        for module in re.findall(r'^(?:from|import) ([\w.]+)', text, re.M):
            top = module.split('.')[0]
            if top not in STDLIB_OR_LOCAL:
                needed.add(MODULE_PACKAGE.get(top, top))
        # Nodes started by package name: rosrun PKG / find_node('PKG', ...) /
        # node_executable('PKG', ...).
        needed.update(re.findall(r"'rosrun', '(\w+)'", text))
        needed.update(re.findall(r"(?:find_node|node_executable)\('(\w+)'", text))
    for name in os.listdir(HERE):
        if name.endswith('.test'):
            with open(os.path.join(HERE, name)) as stream:
                needed.update(re.findall(r'pkg="(\w+)"', stream.read()))
    needed.discard('ekf_dqn_system_tests')
    return needed


def test_every_imported_or_started_package_is_declared():
    missing = used() - declared()
    assert not missing, 'tests/package.xml lacks: %s' % ', '.join(sorted(missing))
