import os

import numpy as np
import pytest
import torch

from ekf_dqn_learning.agents import make_agent
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.errors import CheckpointError
from ekf_dqn_learning.features import FeatureExtractor
from ekf_dqn_learning.metrics import EpisodeRecord
from ekf_dqn_learning.run_io import (CSV_COLUMNS, EpisodeCsv, RunDirectory, load_checkpoint,
                                     save_checkpoint)


def payload(agent, config):
    return {'episodes_done': 0, 'agent': agent.state_dict(), 'records': [], 'config': config}


def record(i):
    return EpisodeRecord(episode=i, steps=10 + i, episode_return=0.1 * i, success=i % 2 == 0,
                         targets_reached=i % 4, collision=False, hit_person=i == 3,
                         timeout=True, epsilon=0.995 ** i, mean_loss=float('nan'),
                         mean_q=0.5, sim_s=1.0 + i, wall_s=0.25)


def test_checkpoint_round_trip_restores_agent(tmp_path):
    config = resolve({'dqn': {'target_network': True}})
    features = FeatureExtractor.from_config(config)
    agent = make_agent(config, features, seed=0)
    state = np.array([0.1, -0.2, 0.5, 0.0], np.float32)
    path = str(tmp_path / 'checkpoint_000000.pt')
    save_checkpoint(path, payload(agent, config))
    assert not os.path.exists(path + '.tmp')
    other = make_agent(config, features, seed=5)
    assert not np.array_equal(other.q_values(state), agent.q_values(state))
    other.load_state_dict(load_checkpoint(path)['agent'])
    np.testing.assert_array_equal(other.q_values(state), agent.q_values(state))
    assert other.rng.random() == agent.rng.random()


def test_missing_corrupt_and_foreign_checkpoints_name_the_file(tmp_path):
    missing = str(tmp_path / 'none.pt')
    with pytest.raises(CheckpointError, match='not found') as err:
        load_checkpoint(missing)
    assert err.value.path == missing
    garbage = tmp_path / 'garbage.pt'
    garbage.write_bytes(b'\x00not a checkpoint' * 10)
    with pytest.raises(CheckpointError, match='corrupt') as err:
        load_checkpoint(str(garbage))
    assert 'garbage.pt' in str(err.value)
    config = resolve({})
    good = str(tmp_path / 'good.pt')
    save_checkpoint(good, payload(make_agent(config, FeatureExtractor.from_config(config), 0),
                                  config))
    truncated = tmp_path / 'truncated.pt'
    truncated.write_bytes(open(good, 'rb').read()[:2000])
    with pytest.raises(CheckpointError, match='truncated.pt'):
        load_checkpoint(str(truncated))
    foreign = str(tmp_path / 'foreign.pt')
    torch.save({'weights': torch.zeros(3)}, foreign)
    with pytest.raises(CheckpointError, match='not an ekf_dqn_learning checkpoint'):
        load_checkpoint(foreign)


def test_latest_checkpoint_is_the_highest_episode_count(tmp_path):
    run = RunDirectory(str(tmp_path), 'r')
    run.create()
    assert run.latest_checkpoint() is None
    for n in (2, 10, 4):
        open(run.checkpoint_path(n), 'wb').close()
    open(run.final_checkpoint_path(), 'wb').close()
    assert run.latest_checkpoint() == run.checkpoint_path(10)


def test_episode_csv_columns_and_rewrite(tmp_path):
    csv_file = EpisodeCsv(str(tmp_path / 'episodes.csv'))
    csv_file.rewrite([record(0), record(1)])
    csv_file.append(record(2))
    rows = csv_file.read_rows()
    assert tuple(rows[0].keys()) == CSV_COLUMNS
    assert [r['episode'] for r in rows] == ['0', '1', '2']
    assert rows[1]['return'] == repr(0.1) and rows[0]['mean_loss'] == 'nan'
    assert rows[2]['steps_per_s'] == '48.000'
    csv_file.rewrite([record(0)])
    assert len(csv_file.read_rows()) == 1
