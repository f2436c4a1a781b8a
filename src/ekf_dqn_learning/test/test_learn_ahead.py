"""learn_ahead(): the updates made while the environment steps leave every number as it was."""

import numpy as np
import pytest
import torch

from ekf_dqn_learning.agents import DQNAgent, Transition
from ekf_dqn_learning.agents.base import Agent
from ekf_dqn_learning.schedules import ExponentialSchedule
from test_trainer import deterministic_rows, make_config, train


def transitions(count, dim, seed=0):
    rng = np.random.default_rng(seed)
    for i in range(count):
        s, s2 = rng.normal(size=dim).astype(np.float32), rng.normal(size=dim).astype(np.float32)
        yield Transition(s, i % 3, float(rng.normal()), s2, i % 9 == 8)


def count_updates(agent):
    """Wraps agent._learn_on to count the updates made ahead and those left to observe()."""
    counts = {'ahead': 0, 'after': 0}
    learn_on, ahead = agent._learn_on, agent.learn_ahead
    phase = ['after']

    def counted(indices):
        counts[phase[0]] += 1
        return learn_on(indices)

    def learn_ahead():
        phase[0] = 'ahead'
        try:
            ahead()
        finally:
            phase[0] = 'after'
    agent._learn_on = counted
    agent.learn_ahead = learn_ahead
    return counts


@pytest.mark.parametrize('options', [
    {},
    {'updates_per_step': 3, 'target_network': True, 'target_sync_every': 7,
     'double_dqn': True, 'loss': 'huber'},
    {'sample_with_replacement': True, 'grad_clip_norm': 0.5},
])
def test_an_agent_learning_ahead_matches_one_that_does_not(options):
    def agent():
        torch.manual_seed(0)
        # Capacity 24, batch 8: the buffer fills and wraps, so batches hold the slot being
        # written both before and after it is full.
        return DQNAgent(3, 3, ExponentialSchedule(), seed=5, batch_size=8, learning_starts=8,
                        replay_capacity=24, hidden_layers=(16, 16), **options)
    plain, ahead = agent(), agent()
    counts = count_updates(ahead)
    for transition in transitions(120, 3):
        plain.act(transition.state)
        plain.observe(transition)
        ahead.act(transition.state)
        ahead.learn_ahead()
        ahead.observe(transition)
    assert plain.end_episode() == ahead.end_episode()
    assert plain.updates == ahead.updates
    assert counts['ahead'] > 0 and counts['after'] > 0  # both paths ran
    for name, value in plain.online.state_dict().items():
        assert torch.equal(value, ahead.online.state_dict()[name]), name
    assert plain.rng.bit_generator.state == ahead.rng.bit_generator.state


def test_nothing_is_learnt_ahead_before_learning_starts_or_per_episode():
    for options in ({'learning_starts': 50}, {'update_schedule': 'per_episode'}):
        agent = DQNAgent(3, 3, ExponentialSchedule(), seed=0, batch_size=8, **options)
        counts = count_updates(agent)
        for transition in transitions(20, 3):
            agent.learn_ahead()
            agent.observe(transition)
        assert counts == {'ahead': 0, 'after': 0}


def test_an_aborted_episode_forgets_the_updates_still_waiting_for_its_transition():
    # The updates made ahead stay made: an aborted episode is replayed from the snapshot of
    # the last episode boundary, which the trainer restores.
    agent = DQNAgent(3, 3, ExponentialSchedule(), seed=0, batch_size=4, learning_starts=4)
    for transition in transitions(10, 3):
        agent.observe(transition)
    agent.learn_ahead()
    agent.abort_episode()  # the step never came back (the simulator died)
    counts = count_updates(agent)
    agent.observe(next(transitions(1, 3, seed=1)))
    assert counts == {'ahead': 0, 'after': 1}


@pytest.mark.parametrize('algorithm', ['dqn', 'ekf_dqn'])
def test_a_trainer_run_is_the_same_with_and_without_learning_ahead(tmp_path, monkeypatch,
                                                                   algorithm):
    config = make_config(algorithm)
    config['dqn'].update(replay_capacity=150, batch_size=16, learning_starts=16,
                         updates_per_step=2)
    calls = []
    learn_ahead = DQNAgent.learn_ahead

    def counted(agent):
        calls.append(len(agent.replay))
        return learn_ahead(agent)
    monkeypatch.setattr(DQNAgent, 'learn_ahead', counted)
    ahead, _ = train(tmp_path, 'ahead', config)
    assert len(calls) == ahead.agent.total_steps  # once a training step
    monkeypatch.setattr(DQNAgent, 'learn_ahead', Agent.learn_ahead)
    plain, _ = train(tmp_path, 'plain', config)
    rows = deterministic_rows(ahead.run.episodes.path)
    assert len(rows) == 6 and rows == deterministic_rows(plain.run.episodes.path)
    for name, value in plain.agent.online.state_dict().items():
        assert torch.equal(value, ahead.agent.online.state_dict()[name]), name
