"""Every scenario of config/scenarios/ composes to a world the simulator's own check accepts,
and check_world refuses a scenario world whose walker would have to stand in an obstacle.

Needs the built workspace (make test builds it first)."""

import os
import subprocess
import sys

import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments import safety_suite as ss  # noqa: E402

CHECK_WORLD = os.path.join(ROOT, 'catkin_ws', 'devel', 'lib', 'ekf_dqn_sim', 'check_world')
SCENARIOS = sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, 'config', 'scenarios'))
                   if f.endswith('.yaml'))


def check(path):
    assert os.access(CHECK_WORLD, os.X_OK), 'build the workspace first (make build)'
    return subprocess.run([CHECK_WORLD, str(path)], capture_output=True, text=True)


@pytest.mark.parametrize('name', SCENARIOS)
def test_scenario_world_passes_check_world(tmp_path, name):
    scenario = ss.load_scenario(os.path.join(ROOT, 'config', 'scenarios', name + '.yaml'), ROOT)
    path = ss.write_world(scenario, str(tmp_path / (name + '.yaml')))
    result = check(path)
    assert result.returncode == 0, result.stderr


def test_check_world_names_a_waypoint_inside_an_obstacle(tmp_path):
    scenario = ss.load_scenario(os.path.join(ROOT, 'config', 'scenarios', 'crossing_social.yaml'),
                                ROOT)
    world = ss.compose_world(scenario)
    world['people'][1]['path'][1] = [3.4, 3.0]  # the cabinet's centre
    path = tmp_path / 'inside.yaml'
    path.write_text(yaml.safe_dump(world))
    result = check(path)
    assert result.returncode == 1
    assert 'inside.yaml' in result.stderr and "people[1].path[1]" in result.stderr
    assert 'cabinet' in result.stderr
