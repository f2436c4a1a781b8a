"""The demo's markers from a world file and message fields (ROS-free)."""
import math
import os
from types import SimpleNamespace

import pytest
import yaml

from ekf_dqn_viz import markers

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..')
WORLD = os.path.join(ROOT, 'config', 'worlds', 'track_people.yaml')


def load_world():
    with open(WORLD) as stream:
        return yaml.safe_load(stream)


def test_every_wall_obstacle_and_target_of_the_world_is_drawn():
    world = load_world()
    shapes = markers.world_shapes(world)
    by_ns = {}
    for shape in shapes:
        by_ns.setdefault(shape.ns, []).append(shape)
    assert len(by_ns['walls']) == len(world['walls'])
    assert len(by_ns['obstacles']) == len(world['obstacles'])
    assert len(by_ns['targets']) == len(by_ns['target_labels']) == len(world['targets'])
    assert [s.text for s in by_ns['target_labels']] == ['1 green', '2 white', '3 black']
    cabinet = by_ns['obstacles'][[o['name'] for o in world['obstacles']].index('cabinet')]
    assert cabinet.pose == (3.4, 3.0, 0.45, 0.4) and cabinet.scale == (0.6, 0.6, 0.9)
    assert cabinet.colour == pytest.approx((90 / 255, 110 / 255, 140 / 255, 1.0))
    green = by_ns['targets'][0]
    assert green.pose[:2] == (3.0, 0.0) and green.scale[:2] == (0.7, 0.7)
    # Unique (ns, id): rviz replaces a marker of the same ns and id.
    assert len({(s.ns, s.id) for s in shapes}) == len(shapes)


def test_people_robot_and_mission_line():
    people = markers.latest_people([SimpleNamespace(
        name='walker', position=SimpleNamespace(x=1.0, y=2.0), radius=0.2, height=1.7)])
    shapes = markers.people_shapes(people)
    assert [s.kind for s in shapes] == ['cylinder', 'sphere', 'text']
    assert shapes[0].pose[:2] == (1.0, 2.0) and shapes[2].text == 'walker'
    assert shapes[1].pose[2] == pytest.approx(1.5)  # head on top of the body
    colours = markers.people_colours({'people': [{'name': 'walker', 'color': [255, 0, 0]}]})
    assert markers.people_shapes(people, colours)[0].colour == (1.0, 0.0, 0.0, 1.0)
    robot = markers.robot_shapes(0.5, -0.2, 0.3, (0.455, 0.381, 0.237), 'hello')
    assert robot[0].pose == (0.5, -0.2, 0.237 / 2, 0.3) and robot[2].text == 'hello'
    assert markers.mission_text(2, 40, 'white', 1, 3) == \
        'episode 2, tick 40: 1/3 targets, next white'
    assert 'collision with wall' in markers.mission_text(2, 41, '', 1, 3, True,
                                                         'collision with wall')


@pytest.mark.parametrize('braking,scale,level,colour', [
    (False, 1.0, 'clear', markers.GREEN), (True, 0.4, 'slowed', markers.ORANGE),
    (True, 0.0, 'stopped', markers.RED)])
def test_safety_status_in_words_and_colour(braking, scale, level, colour):
    view = markers.safety_view(braking, scale, 'person near' if braking else 'released',
                               'person 1', 0.83, 'person')
    assert view.level == level and view.colour == colour
    assert view.text.endswith('nearest person 0.83 m')
    if level == 'slowed':
        assert '40 %' in view.text


def test_quaternion_round_trip():
    for yaw in (-3.0, -0.5, 0.0, 1.2, 3.1):
        assert markers.yaw_of(*markers.yaw_quaternion(yaw)) == pytest.approx(yaw)
    assert markers.yaw_quaternion(math.pi)[3] == pytest.approx(0.0, abs=1e-12)
