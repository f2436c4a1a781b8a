"""The committed generated worlds are what scripts/generate_worlds.py writes today, and the
simulator's own checks (check_world) accept them and more seeds. Needs the built workspace
(make test builds it first)."""

import glob
import math
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHECK_WORLD = os.path.join(ROOT, 'catkin_ws', 'devel', 'lib', 'ekf_dqn_sim', 'check_world')
GENERATE = os.path.join(ROOT, 'scripts', 'generate_worlds.py')
COMMITTED = os.path.join(ROOT, 'config', 'worlds', 'generated')


def generate(seeds, out):
    done = subprocess.run([sys.executable, GENERATE, '--seeds', seeds, '--out', str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return sorted(glob.glob(os.path.join(str(out), '*.yaml')))


def test_the_committed_worlds_are_what_the_generator_writes(tmp_path):
    committed = sorted(glob.glob(os.path.join(COMMITTED, '*.yaml')))
    # Rooms 1-10 (held out), 101-169 and 171-201 (multi-world training; seed 170 has none).
    assert len(committed) == 110
    fresh = generate('1-10,101-169,171-201', tmp_path)
    assert [os.path.basename(p) for p in fresh] == [os.path.basename(p) for p in committed]
    for mine, theirs in zip(fresh, committed):
        with open(mine) as a, open(theirs) as b:
            assert a.read() == b.read(), theirs


def test_check_world_accepts_the_committed_worlds_and_more_seeds(tmp_path):
    worlds = sorted(glob.glob(os.path.join(COMMITTED, '*.yaml'))) + generate('11-13', tmp_path)
    checked = subprocess.run([CHECK_WORLD, '--drive'] + worlds, capture_output=True, text=True)
    assert checked.returncode == 0, checked.stderr
    assert checked.stdout.count('3 target(s) reachable') == 113, checked.stdout
    # The simulator's physics agrees with the generator's drive model: at most its 100 ticks.
    ticks = [int(line.rsplit(' in ', 1)[1].split()[0]) for line in checked.stdout.splitlines()]
    assert len(ticks) == 113 and max(ticks) <= 100, checked.stdout


def test_check_world_drive_refuses_a_mission_the_three_actions_cannot_finish(tmp_path):
    with open(os.path.join(COMMITTED, 'room_1.yaml')) as stream:
        world = yaml.safe_load(stream)
    # The first target 0.75 m from the south wall, approached heading south: the robot turns
    # on 0.83 m arcs only and touches the wall before it faces the next target.
    west, south = -1.55, -2.05
    world['obstacles'] = []
    for target, (x, y) in zip(world['targets'], [(2.0, 0.75), (4.5, 3.0), (6.5, 4.0)]):
        target['center'] = [west + x, south + y]
    world['start'].update(x=west + 2.0, y=south + 4.5, theta=-math.pi / 2)
    path = tmp_path / 'tight.yaml'
    path.write_text(yaml.safe_dump(world))
    plain = subprocess.run([CHECK_WORLD, str(path)], capture_output=True, text=True)
    assert plain.returncode == 0, plain.stderr
    driven = subprocess.run([CHECK_WORLD, '--drive', str(path)], capture_output=True, text=True)
    assert driven.returncode == 1
    assert 'tight.yaml: the paper\'s three actions do not finish the mission' in driven.stderr
    assert 'collision' in driven.stderr, driven.stderr


def test_bad_seeds_are_refused_by_name(tmp_path):
    for bad in ('x', '5-2', '-3'):
        done = subprocess.run([sys.executable, GENERATE, '--seeds', bad, '--out', str(tmp_path)],
                              capture_output=True, text=True)
        assert done.returncode == 2 and 'seeds' in done.stderr, (bad, done.stderr)
