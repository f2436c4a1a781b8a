"""run.training_worlds: each training episode runs in a world drawn from (seed, episode), the
features steer by that world's targets, greedy evaluation runs in ~world_file's world, and
a resumed run draws the same worlds. Bad entries are refused by name."""

import pytest
import yaml

from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.seeding import episode_world
from ekf_dqn_learning.trainer import Trainer
from ekf_dqn_learning.world_targets import training_worlds
from synthetic_env import PointRobotWorld
from test_trainer import HardKill, deterministic_rows, make_config

HOME = ((0.0, -1.5), (1.5, 0.0), (0.0, 1.5))
ROOMS = {'room_a.yaml': ((1.5, -1.5), (1.5, 1.5), (-1.5, 1.5)),
         'room_b.yaml': ((-1.0, 0.0), (1.0, -1.0), (1.0, 1.0))}


class SwitchingWorld(PointRobotWorld):
    """The synthetic world with the targets of whichever world a reset names."""

    def __init__(self, killed_at_reset=None):
        super().__init__(targets=HOME)
        self.resets = []
        self.killed_at_reset = killed_at_reset

    def reset_mission(self, seed, world_file=None):
        if len(self.resets) == self.killed_at_reset:
            raise HardKill()
        self.resets.append(world_file)
        targets = HOME if world_file == 'home.yaml' else ROOMS[world_file]
        self.mission.targets = [tuple(t) for t in targets]
        return super().reset_mission(seed)


def worlds():
    return {'home': ('home.yaml', [list(t) for t in HOME]),
            'training': [(name, [list(t) for t in ROOMS[name]]) for name in sorted(ROOMS)]}


def trainer(tmp_path, name, env):
    return Trainer(make_config(episodes=8), env, runs_root=str(tmp_path), run_name=name,
                   handle_signals=False, worlds=worlds())


def test_training_draws_the_worlds_and_evaluation_runs_at_home(tmp_path):
    env = SwitchingWorld()
    run = trainer(tmp_path, 'a', env)
    seen = []
    extract = run.features.extract
    run.features.extract = lambda obs: (seen.append(list(run.features.target_centres)),
                                        extract(obs))[1]
    run.train()
    drawn = [episode_world(11, e, 2) for e in range(8)]
    assert env.resets == [sorted(ROOMS)[i] for i in drawn]
    assert set(env.resets) == set(ROOMS)  # both worlds, in 8 episodes of seed 11
    # Every state of an episode is built against the targets of the episode's world.
    assert {tuple(map(tuple, s)) for s in seen} == {tuple(ROOMS[w]) for w in ROOMS}
    env.resets.clear()
    run.evaluate(episodes=2)
    assert env.resets == ['home.yaml', 'home.yaml']


def test_the_same_seed_draws_the_same_worlds_and_a_resume_continues_them(tmp_path):
    straight_env = SwitchingWorld()
    straight = trainer(tmp_path, 'straight', straight_env)
    straight.train()
    again_env = SwitchingWorld()
    trainer(tmp_path, 'again', again_env).train()
    assert again_env.resets == straight_env.resets
    assert deterministic_rows(trainer(tmp_path, 'again', SwitchingWorld()).run.episodes.path) \
        == deterministic_rows(straight.run.episodes.path)
    # Killed at the start of the 4th episode, then resumed: the worlds and the rows of a
    # straight run.
    with pytest.raises(HardKill):
        trainer(tmp_path, 'resumed', SwitchingWorld(killed_at_reset=3)).train()
    resumed_env = SwitchingWorld()
    resumed = trainer(tmp_path, 'resumed', resumed_env)
    resumed.train(resume=True)
    # It goes on from its last checkpoint (every 2 episodes here) in the worlds a straight
    # run drew for those episodes.
    redone = len(resumed_env.resets)
    assert 5 <= redone < 8 and resumed_env.resets == straight_env.resets[8 - redone:]
    assert deterministic_rows(resumed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)


def write_world(path, targets):
    path.write_text(yaml.safe_dump({'targets': [{'center': list(t)} for t in targets]}))


def test_training_worlds_are_read_beside_the_home_world(tmp_path):
    (tmp_path / 'generated').mkdir()
    write_world(tmp_path / 'home.yaml', HOME)
    write_world(tmp_path / 'generated' / 'room_a.yaml', ROOMS['room_a.yaml'])
    config = make_config(training_worlds=['generated/room_a', 'generated/room_a.yaml'])
    config['features']['target_centres'] = [list(t) for t in HOME]
    found = training_worlds(config, str(tmp_path / 'home.yaml'), 'cfg.yaml')
    assert found['home'] == (str(tmp_path / 'home.yaml'), [list(t) for t in HOME])
    assert [p for p, _ in found['training']] == [str(tmp_path / 'generated' / 'room_a.yaml')] * 2
    assert found['training'][0][1] == list(ROOMS['room_a.yaml'])
    assert training_worlds(make_config(), str(tmp_path / 'home.yaml'), 'cfg.yaml') is None
    # ~worlds_dir: the names are relative to it, whatever folder ~world_file is in.
    elsewhere = training_worlds(config, str(tmp_path / 'generated' / 'room_a.yaml'), 'cfg.yaml',
                                worlds_dir=str(tmp_path))
    room_a = str(tmp_path / 'generated' / 'room_a.yaml')
    assert [p for p, _ in elsewhere['training']] == [room_a] * 2


def test_bad_training_worlds_are_refused_by_name(tmp_path):
    write_world(tmp_path / 'home.yaml', HOME)
    write_world(tmp_path / 'two.yaml', HOME[:2])
    home = str(tmp_path / 'home.yaml')
    for names, message in ((['missing'], 'no world file'), (['two'], 'has 2 targets')):
        with pytest.raises(ConfigError) as err:
            training_worlds(make_config(training_worlds=names), home, 'cfg.yaml')
        assert message in str(err.value) and 'run.training_worlds[0]' in str(err.value)
    with pytest.raises(ConfigError, match='needs ~world_file'):
        training_worlds(make_config(training_worlds=['room']), '', 'cfg.yaml')
    with pytest.raises(ConfigError, match=r'run.training_worlds\[1\]'):
        resolve({'run': {'training_worlds': ['room', '']}})


def test_validation_rounds_drive_their_own_worlds_in_turn(tmp_path):
    config = make_config(episodes=4)
    config['validation'].update(every=2, start=2, episodes=3)
    env = SwitchingWorld()
    plain_env = SwitchingWorld()
    room_b = ('room_b.yaml', [list(t) for t in ROOMS['room_b.yaml']])
    with_rooms = dict(worlds(), validation=[room_b, ('home.yaml', [list(t) for t in HOME])])
    validated = Trainer(config, env, runs_root=str(tmp_path), run_name='v',
                        handle_signals=False, worlds=with_rooms)
    validated.train()
    plain = Trainer(make_config(episodes=4), plain_env, runs_root=str(tmp_path), run_name='p',
                    handle_signals=False, worlds=worlds())
    plain.train()
    rounds = ['room_b.yaml', 'home.yaml', 'room_b.yaml']
    training = plain_env.resets
    assert env.resets == training[:2] + rounds + training[2:] + rounds
    assert deterministic_rows(validated.run.episodes.path) == \
        deterministic_rows(plain.run.episodes.path)


def test_validation_worlds_alone_keep_training_at_home(tmp_path):
    write_world(tmp_path / 'home.yaml', HOME)
    write_world(tmp_path / 'room_b.yaml', ROOMS['room_b.yaml'])
    config = make_config()
    config['features']['target_centres'] = [list(t) for t in HOME]
    config['validation']['worlds'] = ['room_b']
    found = training_worlds(config, str(tmp_path / 'home.yaml'), 'cfg.yaml')
    assert found['training'] == [] and [p for p, _ in found['validation']] == \
        [str(tmp_path / 'room_b.yaml')]
    env = SwitchingWorld()
    config['validation'].update(every=1, episodes=1)
    found = {'home': ('home.yaml', found['home'][1]), 'training': [],
             'validation': [('room_b.yaml', found['validation'][0][1])]}
    Trainer(config, env, runs_root=str(tmp_path), run_name='h', handle_signals=False,
            worlds=found).train(overwrite=True)
    assert env.resets == ['home.yaml', 'room_b.yaml'] * 6
    with pytest.raises(ConfigError, match=r'validation.worlds\[0\]'):
        config['validation']['worlds'] = ['missing']
        training_worlds(config, str(tmp_path / 'home.yaml'), 'cfg.yaml')
    with pytest.raises(ConfigError, match=r'validation.worlds\[0\]'):
        resolve({'validation': {'worlds': ['']}})
