"""Policy files (weights only) and the demo's greedy driving (Trainer.drive), without ROS."""
import csv
import json
import os

import pytest
import torch

from ekf_dqn_learning.errors import CheckpointError, LearnerError
from ekf_dqn_learning.features import FeatureExtractor
from ekf_dqn_learning.policy import (POLICY_FORMAT, GreedyPolicy, export_policy,
                                     read_policy)
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.trainer import Trainer
from synthetic_env import PointRobotWorld
from test_trainer import ALGORITHMS, InterruptingWorld, make_config, train


def rows_of(path):
    with open(path, newline='') as stream:
        return list(csv.DictReader(stream))


@pytest.mark.parametrize('algorithm', sorted(ALGORITHMS))
def test_policy_file_acts_like_the_checkpoint_and_holds_no_replay(tmp_path, algorithm):
    trainer, _ = train(tmp_path, 'r', make_config(algorithm, episodes=3))
    final = trainer.run.final_checkpoint_path()
    out = str(tmp_path / 'policy.pt')
    export_policy(final, out, note='test export')
    payload = torch.load(out, weights_only=True)  # no pickled code: plain values, tensors
    assert payload['format'] == POLICY_FORMAT and 'replay' not in payload['agent']
    source = json.loads(payload['source'])
    assert source['note'] == 'test export' and source['episodes_done'] == 3
    assert os.path.getsize(out) < os.path.getsize(final)
    from_file, from_checkpoint = GreedyPolicy.from_file(out), GreedyPolicy.from_file(final)
    env = PointRobotWorld()
    obs = env.reset(5)
    for _ in range(30):
        expected, q_values = trainer.agent.act(trainer.features.extract(obs), greedy=True)
        for policy in (from_file, from_checkpoint):
            action, q = policy.act(obs)
            assert q.tolist() == q_values.tolist()
            # Q-learning breaks ties at random (its own RNG): only a unique best is certain.
            if (q_values == q_values.max()).sum() == 1:
                assert action == expected
        obs, _, done, _ = env.step(expected)
        if done:
            break


def test_missing_or_foreign_policy_files_are_refused_by_name(tmp_path):
    missing = str(tmp_path / 'nowhere.pt')
    with pytest.raises(CheckpointError, match='nowhere.pt: policy file not found'):
        read_policy(missing)
    garbage = tmp_path / 'garbage.pt'
    garbage.write_bytes(b'not a torch file')
    with pytest.raises(CheckpointError, match='garbage.pt'):
        read_policy(str(garbage))
    foreign = str(tmp_path / 'foreign.pt')
    torch.save({'format': 'something else', 'weights': torch.zeros(2)}, foreign)
    with pytest.raises(CheckpointError, match='neither a policy file'):
        read_policy(foreign)


def test_a_policy_that_does_not_fit_the_state_is_refused(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config('dqn', episodes=1))
    policy = read_policy(trainer.run.final_checkpoint_path())
    other = resolve(dict(make_config('dqn'), features={'heading': True}))
    with pytest.raises(CheckpointError, match='was trained on the state'):
        policy.build_agent(other, FeatureExtractor.from_config(other))


def demo(tmp_path, env, policy_path, name='demo', **kwargs):
    policy = read_policy(policy_path)
    config = resolve(policy.config)
    seen = []
    trainer = Trainer(config, env, runs_root=str(tmp_path), run_name=name,
                      handle_signals=False, environment={'world': 'w.yaml'},
                      on_episode=lambda record, metrics: seen.append(record.episode))
    agent = policy.build_agent(config, trainer.features)
    return trainer, trainer.drive(agent, policy_path=policy_path, **kwargs), seen


def test_drive_is_greedy_writes_episodes_csv_and_learns_nothing(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config('dqn', episodes=3))
    final = trainer.run.final_checkpoint_path()
    before = {k: v.clone() for k, v in trainer.agent.online.state_dict().items()}
    driver, result, seen = demo(tmp_path, PointRobotWorld(), final, episodes=3)
    rows = rows_of(driver.run.episodes.path)
    assert result.completed and seen == [0, 1, 2] and len(rows) == 3
    assert all(float(r['epsilon']) == 0.0 for r in rows)
    assert driver.agent.total_steps == 0 and len(driver.agent.replay) == 0
    after = driver.agent.online.state_dict()
    assert all(torch.equal(before[k], after[k]) for k in before)
    # The same episodes as the greedy evaluation of the run itself (same seed stream).
    evaluated = trainer.evaluate(episodes=3)
    assert [float(r['return']) for r in rows] == evaluated.returns()
    summary = json.load(open(driver.run.summary_path))
    assert summary['mode'] == 'demo' and summary['status'] == 'completed'
    assert summary['episodes'] == 3 and summary['policy'] == final
    assert json.load(open(driver.run.file('environment.json'))) == {'world': 'w.yaml'}


def test_drive_stops_after_the_episode_that_crosses_the_duration(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config('dqn', episodes=1))
    driver, result, _ = demo(tmp_path, PointRobotWorld(), trainer.run.final_checkpoint_path(),
                             duration=1e-6)
    assert result.completed and len(rows_of(driver.run.episodes.path)) == 1
    summary = json.load(open(driver.run.summary_path))
    assert summary['sim_s_driven'] == pytest.approx(float(rows_of(
        driver.run.episodes.path)[0]['sim_s']))


def test_ctrl_c_ends_a_demo_with_its_finished_episodes_written(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config('dqn', episodes=1))
    final = trainer.run.final_checkpoint_path()
    probe, _, _ = demo(tmp_path, PointRobotWorld(), final, name='probe', episodes=1)
    steps = int(rows_of(probe.run.episodes.path)[0]['steps'])
    driver, result, seen = demo(tmp_path, InterruptingWorld(steps + 2), final)
    assert result.status == 'interrupted' and seen == [0]
    assert len(rows_of(driver.run.episodes.path)) == 1
    assert json.load(open(driver.run.summary_path))['status'] == 'interrupted'


def test_a_demo_never_writes_into_a_training_run_but_replaces_an_old_demo(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config('dqn', episodes=1))
    final = trainer.run.final_checkpoint_path()
    with pytest.raises(LearnerError, match='holds a training run'):
        demo(tmp_path, PointRobotWorld(), final, name='r', episodes=1)
    assert os.path.isfile(final)
    demo(tmp_path, PointRobotWorld(), final, episodes=2)
    driver, _, _ = demo(tmp_path, PointRobotWorld(), final, episodes=1)
    assert len(rows_of(driver.run.episodes.path)) == 1
