import json
import os
import signal

import pytest
import torch

from ekf_dqn_learning.config import DEFAULTS, resolve
from ekf_dqn_learning.errors import CheckpointError, ConfigError, LearnerError
from ekf_dqn_learning.run_io import deterministic_rows
from ekf_dqn_learning.trainer import Trainer
from synthetic_env import PointRobotWorld

ALGORITHMS = {
    'dqn': {'algorithm': 'dqn'},
    'ekf_dqn': {'algorithm': 'ekf_dqn', 'features': {'source': 'ekf_prediction',
                                                     'prediction_horizon': 2}},
    'qlearning': {'algorithm': 'qlearning', 'qlearning': {
        'low': [-2.5, -2.0, 0.0], 'high': [2.5, 2.0, 0.3]}},
}


def make_config(algorithm='dqn', episodes=6, seed=11, **run):
    overrides = dict(ALGORITHMS[algorithm])
    overrides['run'] = dict({'name': 'run', 'episodes': episodes, 'seed': seed,
                             'checkpoint_every': 2, 'keep_checkpoint_every': 2,
                             'eval_episodes': 2}, **run)
    overrides['epsilon'] = {'decay': 0.8}
    overrides['dqn'] = {'hidden_layers': [32, 32], 'target_network': True,
                        'target_sync_every': 50}
    return resolve(overrides)


class EnvironmentLost(RuntimeError):
    pass


class InterruptingWorld(PointRobotWorld):
    """Raises the given interruption on its `at_step`-th step (counting every episode)."""

    def __init__(self, at_step, how='keyboard', trainer=None):
        super().__init__()
        self.at_step = at_step
        self.how = how
        self.steps = 0

    def advance(self, action):
        self.steps += 1
        if self.steps == self.at_step:
            if self.how == 'keyboard':
                raise KeyboardInterrupt()
            if self.how == 'crash':
                raise EnvironmentLost('simulator gone')
            os.kill(os.getpid(), signal.SIGTERM)
        return super().advance(action)


def rewrite_checkpoints(trainer, edit):
    """edit(payload) on every checkpoint of `trainer`'s run, saved back in place: a run
    written by older code, whose checkpoints lack what was added since."""
    for name in os.listdir(trainer.run.checkpoint_dir):
        path = os.path.join(trainer.run.checkpoint_dir, name)
        payload = torch.load(path, map_location='cpu')
        edit(payload)
        torch.save(payload, path)


def train(tmp_path, name, config, env=None, resume=False, handle_signals=False):
    trainer = Trainer(config, env or PointRobotWorld(), runs_root=str(tmp_path), run_name=name,
                      handle_signals=handle_signals)
    return trainer, trainer.train(resume=resume)


@pytest.mark.parametrize('algorithm', sorted(ALGORITHMS))
def test_same_seed_gives_identical_csv_and_other_seed_differs(tmp_path, algorithm):
    first, result = train(tmp_path, 'a', make_config(algorithm))
    second, _ = train(tmp_path, 'b', make_config(algorithm))
    third, _ = train(tmp_path, 'c', make_config(algorithm, seed=12))
    rows = deterministic_rows(first.run.episodes.path)
    assert result.completed and len(rows) == 6
    assert rows == deterministic_rows(second.run.episodes.path)
    assert rows != deterministic_rows(third.run.episodes.path)


@pytest.mark.parametrize('algorithm', sorted(ALGORITHMS))
def test_interrupt_and_resume_reproduce_a_straight_run(tmp_path, algorithm):
    straight, _ = train(tmp_path, 'straight', make_config(algorithm))
    # Step 130 falls inside the third episode: the partial episode must be replayed.
    broken, result = train(tmp_path, 'broken', make_config(algorithm),
                           env=InterruptingWorld(at_step=130))
    assert result.status == 'interrupted'
    done = len(result.metrics)
    assert 0 < done < 6 and result.checkpoint.endswith('checkpoint_%06d.pt' % done)
    assert len(deterministic_rows(broken.run.episodes.path)) == done
    assert json.load(open(broken.run.summary_path))['status'] == 'interrupted'
    resumed, result = train(tmp_path, 'broken', make_config(algorithm), resume=True)
    assert result.completed
    assert deterministic_rows(resumed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)
    if algorithm != 'qlearning':
        for name, value in straight.agent.online.state_dict().items():
            assert torch.equal(value, resumed.agent.online.state_dict()[name])


def test_resume_from_an_older_checkpoint_truncates_the_csv(tmp_path):
    straight, _ = train(tmp_path, 'straight', make_config())
    crashed, _ = train(tmp_path, 'crashed', make_config())
    # As if the process died after episode 5 with only the episode-2 checkpoint on disk.
    for name in os.listdir(crashed.run.checkpoint_dir):
        if name != 'checkpoint_000002.pt':
            os.remove(os.path.join(crashed.run.checkpoint_dir, name))
    resumed, _ = train(tmp_path, 'crashed', make_config(), resume=True)
    assert deterministic_rows(resumed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)


def test_a_dying_environment_leaves_a_resumable_run(tmp_path):
    straight, _ = train(tmp_path, 'straight', make_config())
    with pytest.raises(EnvironmentLost):
        train(tmp_path, 'crash', make_config(), env=InterruptingWorld(at_step=130, how='crash'))
    crashed = Trainer(make_config(), PointRobotWorld(), runs_root=str(tmp_path),
                      run_name='crash', handle_signals=False)
    assert json.load(open(crashed.run.summary_path))['status'] == 'failed'
    done = len(deterministic_rows(crashed.run.episodes.path))
    assert crashed.run.latest_checkpoint().endswith('checkpoint_%06d.pt' % done)
    crashed.train(resume=True)
    assert deterministic_rows(crashed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)


class HardKill(BaseException):
    """Like SIGKILL: no handler of the trainer runs (no stop checkpoint, no summary)."""


class KilledWorld(PointRobotWorld):

    def __init__(self, at_episode):
        super().__init__()
        self.at_episode = at_episode
        self.resets = 0

    def reset_mission(self, seed):
        self.resets += 1
        if self.resets == self.at_episode + 1:
            raise HardKill()
        return super().reset_mission(seed)


def default_checkpoints_config(**run):
    """make_config with the default checkpoint settings."""
    config = make_config(**run)
    for key in ('checkpoint_every', 'keep_checkpoint_every'):
        config['run'][key] = DEFAULTS['run'][key]
    return config


@pytest.mark.parametrize('killed_after', [1, 3])
def test_a_hard_kill_by_default_loses_no_finished_episode(tmp_path, killed_after):
    straight, _ = train(tmp_path, 'straight', default_checkpoints_config())
    with pytest.raises(HardKill):
        train(tmp_path, 'killed', default_checkpoints_config(),
              env=KilledWorld(at_episode=killed_after))
    killed = Trainer(default_checkpoints_config(), PointRobotWorld(), runs_root=str(tmp_path),
                     run_name='killed', handle_signals=False)
    assert not os.path.exists(killed.run.summary_path)
    assert len(deterministic_rows(killed.run.episodes.path)) == killed_after
    assert killed.run.latest_checkpoint().endswith('checkpoint_%06d.pt' % killed_after)
    killed.train(resume=True)
    assert deterministic_rows(killed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)


def test_checkpoints_every_episode_keep_one_per_keep_checkpoint_every(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config(episodes=7, checkpoint_every=1,
                                                  keep_checkpoint_every=3))
    assert sorted(os.listdir(trainer.run.checkpoint_dir)) == [
        'checkpoint_000003.pt', 'checkpoint_000006.pt', 'checkpoint_000007.pt', 'final.pt']


def test_episodes_without_a_checkpoint_are_never_overwritten_silently(tmp_path):
    # A config that checkpoints rarely, killed before its first checkpoint.
    config = make_config(checkpoint_every=5)
    with pytest.raises(HardKill):
        train(tmp_path, 'r', config, env=KilledWorld(at_episode=3))
    with pytest.raises(LearnerError, match='3 finished episodes.*overwrite'):
        train(tmp_path, 'r', config)
    trainer = Trainer(config, PointRobotWorld(), runs_root=str(tmp_path), run_name='r',
                      handle_signals=False)
    assert len(deterministic_rows(trainer.run.episodes.path)) == 3


def test_overwrite_leaves_nothing_of_the_earlier_run(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config(episodes=6))
    stale = trainer.run.checkpoint_path(6)
    assert os.path.isfile(stale)
    result = Trainer(make_config(episodes=2), PointRobotWorld(), runs_root=str(tmp_path),
                     run_name='r', handle_signals=False).train(overwrite=True)
    assert result.completed
    # The 6-episode checkpoint would otherwise be resumed as if it were this run's.
    assert sorted(os.listdir(trainer.run.checkpoint_dir)) == [
        'checkpoint_000002.pt', 'final.pt']
    assert len(deterministic_rows(trainer.run.episodes.path)) == 2


def test_sigterm_stops_with_a_checkpoint(tmp_path):
    trainer, result = train(tmp_path, 'term', make_config(), env=InterruptingWorld(
        at_step=70, how='sigterm'), handle_signals=True)
    assert result.status == 'interrupted' and os.path.isfile(result.checkpoint)
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # handler restored


def test_resume_may_extend_episodes_but_not_change_learning(tmp_path):
    train(tmp_path, 'r', make_config(episodes=2))
    trainer, result = train(tmp_path, 'r', make_config(episodes=4), resume=True)
    assert len(result.metrics) == 4
    changed = make_config(episodes=6)
    changed['learning']['gamma'] = 0.9
    with pytest.raises(ConfigError) as err:
        train(tmp_path, 'r', changed, resume=True)
    assert err.value.key == 'learning'


def test_fresh_start_refuses_to_overwrite_and_resume_needs_a_checkpoint(tmp_path):
    train(tmp_path, 'r', make_config(episodes=2))
    with pytest.raises(LearnerError, match='already holds a run'):
        train(tmp_path, 'r', make_config(episodes=2))
    result = Trainer(make_config(episodes=2), PointRobotWorld(), runs_root=str(tmp_path),
                     run_name='r', handle_signals=False).train(overwrite=True)
    assert result.completed
    with pytest.raises(CheckpointError, match='no checkpoint'):
        train(tmp_path, 'empty', make_config(), resume=True)


def test_corrupt_latest_checkpoint_is_reported_on_resume(tmp_path):
    trainer, _ = train(tmp_path, 'r', make_config(episodes=2))
    latest = trainer.run.latest_checkpoint()
    with open(latest, 'wb') as stream:
        stream.write(b'garbage')
    with pytest.raises(CheckpointError) as err:
        train(tmp_path, 'r', make_config(episodes=4), resume=True)
    assert err.value.path == latest


def test_run_folder_contents_and_greedy_evaluation(tmp_path):
    trainer, result = train(tmp_path, 'r', make_config(episodes=4, plot=True))
    names = set(os.listdir(trainer.run.path))
    assert {'config.yaml', 'episodes.csv', 'summary.json', 'scores.png', 'checkpoints'} <= names
    assert sorted(os.listdir(trainer.run.checkpoint_dir)) == [
        'checkpoint_000002.pt', 'checkpoint_000004.pt', 'final.pt']
    summary = json.load(open(trainer.run.summary_path))
    assert summary['episodes'] == 4 and summary['status'] == 'completed'
    assert summary['success_rate'] == result.metrics.success_rate()
    # A fresh trainer evaluates the saved final model greedily, on its own seeds.
    evaluator = Trainer(make_config(episodes=4), PointRobotWorld(), runs_root=str(tmp_path),
                        run_name='r', handle_signals=False)
    metrics = evaluator.evaluate()
    assert len(metrics) == 2 and all(r.epsilon == 0.0 for r in metrics.records)
    assert len(deterministic_rows(evaluator.run.eval_episodes.path)) == 2
    assert evaluator.evaluate().returns() == metrics.returns()  # greedy is deterministic
    assert os.path.isfile(evaluator.run.file('eval_summary.json'))


def test_on_episode_callback_sees_every_record(tmp_path):
    seen = []
    trainer = Trainer(make_config(episodes=3), PointRobotWorld(), runs_root=str(tmp_path),
                      on_episode=lambda record, metrics: seen.append((record.episode,
                                                                      len(metrics))),
                      handle_signals=False)
    trainer.train()
    assert seen == [(0, 1), (1, 2), (2, 3)]


def test_greedy_policy_replays_the_evaluation_actions(tmp_path):
    from ekf_dqn_learning.policy import GreedyPolicy
    trainer, _ = train(tmp_path, 'r', make_config('ekf_dqn', episodes=2))
    policy = GreedyPolicy.from_checkpoint(trainer.run.final_checkpoint_path())
    env = PointRobotWorld()
    obs = env.reset(123)
    for _ in range(20):
        action, q_values = policy.act(obs)
        expected, _ = trainer.agent.act(trainer.features.extract(obs), greedy=True)
        assert action == expected and q_values.shape == (3,)
        assert policy.command(obs) == trainer.actions.twist(action)
        obs, _, done, _ = env.step(action)
        if done:
            break
    with pytest.raises(CheckpointError):
        GreedyPolicy.from_checkpoint(str(tmp_path / 'missing.pt'))


def test_an_episode_row_is_written_only_once_its_checkpoint_is_on_disk(tmp_path):
    config = default_checkpoints_config()
    trainer = Trainer(config, PointRobotWorld(), runs_root=str(tmp_path), run_name='r',
                      handle_signals=False)
    covered = []
    append = trainer.run.episodes.append

    def checked_append(record):
        covered.append(os.path.isfile(trainer.run.checkpoint_path(record.episode + 1)))
        append(record)
    trainer.run.episodes.append = checked_append
    trainer.train()
    assert covered == [True] * config['run']['episodes']


def test_a_checkpoint_of_a_3_target_world_is_refused_by_name_on_a_4_target_world(tmp_path):
    from ekf_dqn_learning.world_targets import apply_world_targets
    three = [(0.0, -1.5), (1.5, 0.0), (0.0, 1.5)]
    four = three + [(-1.5, 1.0)]

    def config(targets):
        c = make_config(episodes=2)
        c['features']['target_one_hot'] = True
        return apply_world_targets(c, targets)
    trained, _ = train(tmp_path, 'three', config(three))
    final = trained.run.final_checkpoint_path()
    evaluator = Trainer(config(four), PointRobotWorld(targets=four), runs_root=str(tmp_path),
                        run_name='four', handle_signals=False)
    with pytest.raises(CheckpointError, match='trained on a world with 3 targets.*this world '
                       r'has 4 \(features.num_targets 4\)'):
        evaluator.evaluate(checkpoint=final)
    # Resuming the 3-target run on the 4-target world: the same refusal, not a config diff.
    resumed = Trainer(config(four), PointRobotWorld(targets=four), runs_root=str(tmp_path),
                      run_name='three', handle_signals=False)
    with pytest.raises(CheckpointError, match='trained on a world with 3 targets'):
        resumed.train(resume=True)
