"""Each study knob changes what it claims: target-relative features, epsilon per step,
world targets, greedy trajectories."""

import csv
import math
import os

import numpy as np
import pytest

from ekf_dqn_learning.agents import Transition, make_agent
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.features import FeatureExtractor
from ekf_dqn_learning.observation import MissionState, Observation, PredictedState
from ekf_dqn_learning.trainer import Trainer
from ekf_dqn_learning.world_targets import load_target_centres
from synthetic_env import PointRobotWorld

TARGETS = [(3.0, 0.0), (3.0, 4.0)]


def observation(x, y, yaw, next_target, prediction=None):
    return Observation(stamp=0.5, gps_x=x, gps_y=y, odom_v=0.2, imu_omega=0.0, yaw=yaw,
                       mission=MissionState(next_target=next_target, num_targets=len(TARGETS)),
                       predictions=[prediction] if prediction else [])


def test_target_relative_is_bearing_from_heading_and_scaled_distance():
    features = FeatureExtractor(normalise=True, position_scale=2.0, target_relative=True,
                                target_centres=TARGETS)
    assert features.names[-3:] == ('target_bearing_sin', 'target_bearing_cos',
                                   'target_distance')
    # Robot at the origin facing +y: target 0 (3, 0) lies 90 degrees to the right.
    vector = features.extract(observation(0.0, 0.0, math.pi / 2, 0))
    np.testing.assert_allclose(vector[-3:], [-1.0, 0.0, 1.5], atol=1e-6)
    # Target 1 (3, 4) from (0, 0) facing +x: bearing atan2(4, 3), distance 5.
    vector = features.extract(observation(0.0, 0.0, 0.0, 1))
    np.testing.assert_allclose(vector[-3:], [0.8, 0.6, 2.5], atol=1e-6)
    # Every target reached: nothing to point at.
    np.testing.assert_array_equal(features.extract(observation(0, 0, 0, 2))[-3:], [0, 0, 0])


def test_target_relative_uses_the_sources_own_pose():
    features = FeatureExtractor(source='ekf_prediction', normalise=False, target_relative=True,
                                target_centres=TARGETS)
    predicted = PredictedState(1, 3.0, -2.0, math.pi / 2, 0.2, 0.0)
    # GPS says (0, 0); the prediction says (3, -2) facing the target straight ahead.
    vector = features.extract(observation(0.0, 0.0, 0.0, 0, prediction=predicted))
    np.testing.assert_allclose(vector[-3:], [0.0, 1.0, 2.0], atol=1e-6)


def test_target_relative_needs_centres_and_config_carries_them():
    with pytest.raises(ValueError, match='target centres'):
        FeatureExtractor(target_relative=True, target_centres=())
    config = resolve({'features': {'target_relative': True, 'target_centres': [[1, 2]]}})
    features = FeatureExtractor.from_config(config)
    assert features.dim == 7 and features.target_centres == [(1.0, 2.0)]


@pytest.mark.parametrize('per,expected_after_one_episode', [('episode', 0.5), ('step', 0.5 ** 3)])
def test_epsilon_counts_episodes_or_steps(per, expected_after_one_episode):
    config = resolve({'epsilon': {'decay': 0.5, 'per': per, 'minimum': 0.0},
                      'dqn': {'hidden_layers': [8], 'learning_starts': 1000}})
    features = FeatureExtractor.from_config(config)
    agent = make_agent(config, features, seed=1)
    assert agent.epsilon == 1.0
    state = np.zeros(features.dim, dtype=np.float32)
    for _ in range(3):
        agent.observe(Transition(state, 0, 0.0, state, False))
    agent.end_episode()
    assert agent.epsilon == pytest.approx(expected_after_one_episode)


def test_world_targets_come_from_the_world_file(tmp_path):
    world = tmp_path / 'w.yaml'
    world.write_text('targets:\n  - {name: a, center: [1.0, 2.5], radius: 0.3}\n'
                     '  - {name: b, center: [-3, 4], radius: 0.3}\n')
    assert load_target_centres(str(world)) == [(1.0, 2.5), (-3.0, 4.0)]
    world.write_text('targets:\n  - {name: a, center: [1.0, .nan]}\n')
    with pytest.raises(ConfigError, match=r'targets\[0\].center'):
        load_target_centres(str(world))
    world.write_text('walls: []\n')
    with pytest.raises(ConfigError, match='targets'):
        load_target_centres(str(world))
    with pytest.raises(ConfigError, match='not found'):
        load_target_centres(str(tmp_path / 'none.yaml'))


def test_shipped_world_targets_match_the_config_default():
    path = os.path.join(os.path.dirname(__file__), '..', '..', '..', 'config', 'worlds',
                        'track.yaml')
    default = resolve({})['features']['target_centres']
    assert [list(c) for c in load_target_centres(path)] == default


def test_greedy_evaluation_writes_each_ticks_pose(tmp_path):
    config = resolve({'run': {'name': 'r', 'episodes': 2, 'eval_episodes': 2},
                      'dqn': {'hidden_layers': [16]}})
    trainer = Trainer(config, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False)
    trainer.train()
    metrics = trainer.evaluate()
    with open(tmp_path / 'r' / 'eval_trajectory.csv', newline='') as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == sum(r.steps + 1 for r in metrics.records)   # + each final pose
    assert {int(r['episode']) for r in rows} == {0, 1}
    first = rows[0]
    assert int(first['step']) == 0 and int(first['action']) in (0, 1, 2)
    # The measured source: the state pose is the GPS fix.
    assert float(first['x']) == pytest.approx(float(first['gps_x']), abs=1e-4)


def test_a_run_resumes_and_evaluates_only_in_its_own_environment(tmp_path):
    config = resolve({'run': {'name': 'r', 'episodes': 2, 'checkpoint_every': 1,
                              'eval_episodes': 1}, 'dqn': {'hidden_layers': [8]}})
    task = {'simulator/control_period': 0.5, 'world': 'track.yaml'}
    Trainer(config, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False,
            environment=task).train()
    more = dict(config, run=dict(config['run'], episodes=3))
    same = Trainer(more, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False,
                   environment=dict(task))
    assert same.train(resume=True).completed
    other = dict(task, **{'simulator/control_period': 0.1})
    with pytest.raises(ConfigError, match='control_period'):
        Trainer(more, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False,
                environment=other).train(resume=True)
    with pytest.raises(ConfigError, match='control_period'):
        Trainer(more, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False,
                environment=other).evaluate()
    changed = dict(more, learning=dict(more['learning'], gamma=0.5))
    with pytest.raises(ConfigError, match='learning'):
        Trainer(changed, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False,
                environment=dict(task)).evaluate()


def test_greedy_trajectory_ends_with_the_final_pose(tmp_path):
    config = resolve({'run': {'name': 'r', 'episodes': 1, 'eval_episodes': 1},
                      'dqn': {'hidden_layers': [8]}})
    trainer = Trainer(config, PointRobotWorld(), runs_root=str(tmp_path), handle_signals=False)
    trainer.train()
    steps = trainer.evaluate().records[0].steps
    with open(tmp_path / 'r' / 'eval_trajectory.csv', newline='') as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == steps + 1
    assert int(rows[-1]['step']) == steps and int(rows[-1]['action']) == -1
