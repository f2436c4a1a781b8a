"""dqn.policy_average_decay: the greedy policy as a moving average of the online weights."""

import numpy as np
import pytest
import torch

from ekf_dqn_learning.agents import DQNAgent, Transition
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.policy import read_policy
from ekf_dqn_learning.run_io import deterministic_rows, load_checkpoint
from ekf_dqn_learning.schedules import ExponentialSchedule
from test_trainer import make_config, train

DECAY = 0.9


def agent(decay=DECAY, seed=0):
    torch.manual_seed(seed)
    return DQNAgent(2, 3, ExponentialSchedule(), seed=seed, batch_size=8, learning_starts=8,
                    target_network=True, target_sync_every=5, double_dqn=True,
                    policy_average_decay=decay)


def transitions(count=40, seed=1):
    rng = np.random.default_rng(seed)
    return [Transition(rng.normal(size=2).astype(np.float32), int(rng.integers(3)),
                       float(rng.normal()), rng.normal(size=2).astype(np.float32), i % 13 == 12)
            for i in range(count)]


def flat(network):
    return torch.cat([p.detach().reshape(-1) for p in network.parameters()])


def test_the_average_follows_the_online_weights_update_by_update():
    averaged = agent()
    expected = flat(averaged.online).double()
    for t in transitions():
        updates = averaged.updates
        averaged.observe(t)
        if averaged.updates > updates:
            expected = DECAY * expected + (1.0 - DECAY) * flat(averaged.online).double()
    assert averaged.updates > 20
    assert torch.allclose(flat(averaged.average).double(), expected, atol=1e-6)
    assert not torch.allclose(flat(averaged.average), flat(averaged.online), atol=1e-3)


def test_learning_is_the_same_with_and_without_the_average():
    plain, averaged = agent(decay=0.0), agent()
    assert plain.average is None
    for t in transitions():
        for a in (plain, averaged):
            a.act(t.state)
            a.observe(t)
    assert plain._episode_losses == averaged._episode_losses
    assert torch.equal(flat(plain.online), flat(averaged.online))
    assert torch.equal(flat(plain.target), flat(averaged.target))


def test_greedy_acting_uses_the_average_and_exploring_the_online_network():
    averaged = agent()
    for t in transitions():
        averaged.observe(t)
    state = np.array([0.3, -0.7], np.float32)
    with torch.no_grad():
        online_q = averaged.online(torch.from_numpy(state[None]))[0].numpy()
        average_q = averaged.average(torch.from_numpy(state[None]))[0].numpy()
    assert not np.allclose(online_q, average_q)
    assert np.array_equal(averaged.act(state, greedy=True)[1], average_q)
    assert np.array_equal(averaged.act(state)[1], online_q)


def test_policy_files_and_checkpoints_hand_on_the_average():
    averaged = agent()
    for t in transitions():
        averaged.observe(t)
    average = averaged.average.state_dict()
    for state in (averaged.policy_state_dict(),
                  DQNAgent.policy_state_from_full(averaged.state_dict())):
        assert all(torch.equal(state['online'][k], v) for k, v in average.items())
    consumer = agent(seed=5)
    consumer.load_policy_state_dict(averaged.policy_state_dict())
    state = np.array([0.1, 0.2], np.float32)
    assert np.array_equal(consumer.act(state, greedy=True)[1],
                          averaged.act(state, greedy=True)[1])


def test_a_resumed_agent_continues_the_same_average():
    straight, stream = agent(), transitions(60)
    for t in stream[:30]:
        straight.observe(t)
    resumed = agent(seed=7)
    resumed.load_state_dict(straight.state_dict())
    for t in stream[30:]:
        straight.observe(t)
        resumed.observe(t)
    assert torch.equal(flat(straight.average), flat(resumed.average))
    with pytest.raises(ValueError, match='policy_average_decay'):
        agent(decay=0.0).load_state_dict(straight.state_dict())


def averaged_config(decay):
    config = make_config(episodes=6)
    config['dqn']['policy_average_decay'] = decay
    config['validation'] = {'every': 2, 'start': 1, 'episodes': 2, 'worlds': []}
    return resolve(config)


def test_a_run_trains_the_same_and_its_selected_policy_is_the_average(tmp_path):
    plain, _ = train(tmp_path, 'plain', averaged_config(0.0))
    averaged, result = train(tmp_path, 'averaged', averaged_config(0.95))
    assert result.completed
    assert deterministic_rows(averaged.run.episodes.path) == \
        deterministic_rows(plain.run.episodes.path)
    selected = load_checkpoint(averaged.run.selected_checkpoint_path())['agent']
    policy = read_policy(averaged.run.selected_checkpoint_path())
    assert all(torch.equal(policy.agent_state['online'][k], v)
               for k, v in selected['average'].items())
    assert not all(torch.equal(selected['online'][k], v)
                   for k, v in selected['average'].items())
    final = load_checkpoint(averaged.run.final_checkpoint_path())['agent']
    assert all(torch.equal(final['average'][k], v)
               for k, v in averaged.agent.average.state_dict().items())


@pytest.mark.parametrize('decay', [1.0, 1.5, -0.1])
def test_a_decay_outside_zero_to_one_is_refused_by_key(decay):
    with pytest.raises(ConfigError, match='dqn.policy_average_decay'):
        resolve({'dqn': {'policy_average_decay': decay}})


def test_building_the_average_draws_nothing_from_torchs_stream():
    draws = []
    for decay in (0.0, DECAY):
        torch.manual_seed(3)
        DQNAgent(2, 3, ExponentialSchedule(), seed=0, policy_average_decay=decay)
        draws.append(torch.rand(4))
    assert torch.equal(*draws)
