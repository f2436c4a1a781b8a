import csv
import json
import os

import pytest

from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.run_io import deterministic_rows, load_checkpoint, policy_checkpoint
from ekf_dqn_learning.seeding import episode_seed
from ekf_dqn_learning.trainer import EVAL_SEED_STREAM, TRAIN_SEED_STREAM, Trainer
from ekf_dqn_learning.validation import (ValidationRound, ValidationSchedule, selected_round,
                                         validation_seed)
from synthetic_env import PointRobotWorld
from test_trainer import ALGORITHMS, make_config, rewrite_checkpoints, train

VALIDATION = {'every': 2, 'start': 1, 'episodes': 2}


def with_validation(algorithm='dqn', episodes=6, **validation):
    config = make_config(algorithm, episodes=episodes)
    config['validation'] = dict(VALIDATION, **validation)
    return config


def validation_rows(trainer):
    with open(trainer.run.file('validation.csv'), newline='') as stream:
        return list(csv.DictReader(stream))


class InterruptOnReset(PointRobotWorld):
    """Ctrl-C on the `count`-th reset with `seed` (a validation episode's start)."""

    def __init__(self, seed, count):
        super().__init__()
        self.seed, self.count = seed, count

    def reset_mission(self, seed):
        if seed == self.seed:
            self.count -= 1
            if self.count == 0:
                raise KeyboardInterrupt()
        return super().reset_mission(seed)


def test_rounds_follow_start_every_and_the_last_episode():
    schedule = ValidationSchedule(every=10, start=60, episodes=5)
    assert [n for n in range(1, 156) if schedule.due(n, 155)] == \
        [60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 155]
    assert not any(ValidationSchedule(every=0).due(n, 10) for n in range(1, 11))
    assert [n for n in range(1, 7) if ValidationSchedule(every=2).due(n, 6)] == [2, 4, 6]


def test_selection_prefers_successes_then_return_then_the_later_round():
    def r(done, successes, ret):
        return ValidationRound(done, 10, successes, ret, 0.0)
    assert selected_round([]) is None
    assert selected_round([r(10, 9, 1.0), r(20, 8, 5.0)]).episodes_done == 10
    assert selected_round([r(10, 9, 1.0), r(20, 9, 2.0), r(30, 9, 1.5)]).episodes_done == 20
    assert selected_round([r(10, 9, 2.0), r(20, 9, 2.0)]).episodes_done == 20


def test_validation_episodes_are_neither_training_nor_evaluation_episodes():
    for run_seed in range(5):
        validation = {validation_seed(run_seed, i) for i in range(50)}
        others = {episode_seed(s, e, stream) for s in range(6) for e in range(1000)
                  for stream in (TRAIN_SEED_STREAM, EVAL_SEED_STREAM)}
        assert len(validation) == 50 and not validation & others


@pytest.mark.parametrize('algorithm', sorted(ALGORITHMS))
def test_validating_leaves_training_unchanged_and_selects_a_round(tmp_path, algorithm):
    plain, _ = train(tmp_path, 'plain', make_config(algorithm))
    validated, result = train(tmp_path, 'validated', with_validation(algorithm))
    assert result.completed
    assert deterministic_rows(validated.run.episodes.path) == \
        deterministic_rows(plain.run.episodes.path)
    rows = validation_rows(validated)
    assert [int(r['episodes_done']) for r in rows] == [1, 3, 5, 6]
    assert sum(int(r['selected']) for r in rows) == 1
    chosen = next(int(r['episodes_done']) for r in rows if r['selected'] == '1')
    selected = load_checkpoint(validated.run.selected_checkpoint_path())
    assert selected['episodes_done'] == chosen
    summary = json.load(open(validated.run.summary_path))
    assert summary['validation']['selected']['episodes_done'] == chosen
    assert policy_checkpoint(validated.run.path) == validated.run.selected_checkpoint_path()
    assert policy_checkpoint(plain.run.path) == plain.run.final_checkpoint_path()
    assert not os.path.exists(plain.run.file('validation.csv'))
    plain.evaluate()  # the network in memory, right after training: final.pt's
    assert json.load(open(plain.run.file('eval_summary.json')))['policy'] == \
        {'checkpoint': 'final.pt', 'episodes_done': 6}


def test_evaluation_drives_the_selected_network(tmp_path):
    trainer, _ = train(tmp_path, 'v', with_validation('ekf_dqn'))
    chosen = load_checkpoint(trainer.run.selected_checkpoint_path())['episodes_done']
    metrics = trainer.evaluate()
    summary = json.load(open(trainer.run.file('eval_summary.json')))
    assert summary['policy'] == {'checkpoint': 'selected.pt', 'episodes_done': chosen}
    explicit = trainer.evaluate(checkpoint=trainer.run.selected_checkpoint_path())
    assert explicit.returns() == metrics.returns()
    final = trainer.evaluate(checkpoint=trainer.run.final_checkpoint_path())
    assert json.load(open(trainer.run.file('eval_summary.json')))['policy'] == \
        {'checkpoint': 'final.pt', 'episodes_done': 6}
    assert len(final) == len(metrics)


@pytest.mark.parametrize('algorithm', ['qlearning', 'ekf_dqn'])
def test_ctrl_c_inside_a_round_resumes_to_the_straight_run(tmp_path, algorithm):
    straight, _ = train(tmp_path, 'straight', with_validation(algorithm))
    # The third round's second episode (after episode 5): the round and episode 5 replay.
    env = InterruptOnReset(validation_seed(11, 1), count=3)
    broken, result = train(tmp_path, 'broken', with_validation(algorithm), env=env)
    assert result.status == 'interrupted' and len(result.metrics) == 4
    assert [r['episodes_done'] for r in validation_rows(broken)] == ['1', '3']
    resumed, result = train(tmp_path, 'broken', with_validation(algorithm), resume=True)
    assert result.completed
    assert deterministic_rows(resumed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)
    assert validation_rows(resumed) == validation_rows(straight)
    assert load_checkpoint(resumed.run.selected_checkpoint_path())['episodes_done'] == \
        load_checkpoint(straight.run.selected_checkpoint_path())['episodes_done']


def test_a_fresh_start_removes_an_earlier_runs_selection(tmp_path):
    first, _ = train(tmp_path, 'r', with_validation())
    assert os.path.isfile(first.run.selected_checkpoint_path())
    again = Trainer(make_config(), PointRobotWorld(), runs_root=str(tmp_path), run_name='r',
                    handle_signals=False)
    again.train(overwrite=True)
    assert not os.path.exists(again.run.selected_checkpoint_path())
    assert not os.path.exists(again.run.file('validation.csv'))


@pytest.mark.parametrize('key, value', [('every', -1), ('start', -3), ('episodes', 0),
                                        ('episodes', 1.5)])
def test_bad_validation_settings_are_refused_by_key(key, value):
    config = make_config()
    with pytest.raises(ConfigError, match='validation.%s' % key):
        from ekf_dqn_learning.config import resolve
        resolve({'validation': {key: value}, 'run': config['run']})


def test_a_round_puts_back_the_global_random_streams_too(tmp_path, monkeypatch):
    import random

    import numpy as np
    import torch
    from ekf_dqn_learning.seeding import capture_global_rng
    trainer, _ = train(tmp_path, 'drawing', with_validation('ekf_dqn', episodes=2))
    run_episode = trainer._run_episode

    def drawing_episode(episode, learn, trajectory=None, seed=None, world=None):
        random.random(), np.random.random(), torch.rand(1)  # greedy code that draws
        trainer.agent.rng.random()
        return run_episode(episode, learn, trajectory, seed, world)
    monkeypatch.setattr(trainer, '_run_episode', drawing_episode)
    before = capture_global_rng(), trainer.agent.rng.bit_generator.state
    trainer._validate()
    after = capture_global_rng(), trainer.agent.rng.bit_generator.state
    assert after[0]['python'] == before[0]['python']
    assert after[0]['numpy'][1].tolist() == before[0]['numpy'][1].tolist()
    assert torch.equal(after[0]['torch'], before[0]['torch'])
    assert after[1] == before[1]


def strip_validation(payload):
    payload['config'].pop('validation')
    payload.pop('validation')


def test_a_checkpoint_from_before_validation_resumes_and_evaluates(tmp_path):
    straight, _ = train(tmp_path, 'straight', make_config('dqn'))
    old, _ = train(tmp_path, 'old', make_config('dqn', episodes=4))
    rewrite_checkpoints(old, strip_validation)
    evaluator = Trainer(make_config('dqn', episodes=4), PointRobotWorld(),
                        runs_root=str(tmp_path), run_name='old', handle_signals=False)
    assert len(evaluator.evaluate()) == 2
    resumed, result = train(tmp_path, 'old', make_config('dqn'), resume=True)
    assert result.completed
    assert deterministic_rows(resumed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)


def test_ctrl_c_while_selected_pt_is_written_leaves_the_right_network(tmp_path, monkeypatch):
    import ekf_dqn_learning.trainer as trainer_module
    straight, _ = train(tmp_path, 'straight', with_validation())
    chosen = load_checkpoint(straight.run.selected_checkpoint_path())['episodes_done']
    real_save = trainer_module.save_checkpoint
    writes = []

    def interrupted_save(path, payload):
        if path.endswith('selected.pt') and payload['episodes_done'] == chosen:
            writes.append(path)
            if len(writes) == 1:
                raise KeyboardInterrupt()
        real_save(path, payload)
    monkeypatch.setattr(trainer_module, 'save_checkpoint', interrupted_save)
    broken, result = train(tmp_path, 'broken', with_validation())
    assert result.status == 'interrupted' and len(result.metrics) == chosen
    monkeypatch.setattr(trainer_module, 'save_checkpoint', real_save)
    assert load_checkpoint(broken.run.selected_checkpoint_path())['episodes_done'] == chosen
    resumed, _ = train(tmp_path, 'broken', with_validation(), resume=True)
    assert validation_rows(resumed) == validation_rows(straight)
    assert resumed.evaluate().returns() == straight.evaluate().returns()
