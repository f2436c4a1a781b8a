"""n-step returns (dqn.n_step): what the replay stores, how it bootstraps, and that a run
with them is still a function of its seed, straight or interrupted and resumed."""

import copy

import numpy as np
import pytest
import torch

from ekf_dqn_learning.agents import DQNAgent, Transition
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.run_io import deterministic_rows
from ekf_dqn_learning.schedules import ExponentialSchedule
from test_trainer import InterruptingWorld, make_config, rewrite_checkpoints, train


def state(i):
    return np.full(2, float(i), dtype=np.float32)


def episode(rewards):
    """Transitions s_i -> s_{i+1} with reward rewards[i]; the last one is terminal."""
    last = len(rewards) - 1
    return [Transition(state(i), i % 3, r, state(i + 1), i == last)
            for i, r in enumerate(rewards)]


def stored(agent):
    return [agent.replay.transition(i) for i in range(len(agent.replay))]


def test_each_state_stores_its_n_step_return_and_the_end_stores_the_rest():
    agent = DQNAgent(2, 3, ExponentialSchedule(), seed=0, gamma=0.5, n_step=3,
                     learning_starts=100)
    steps = episode([1.0, 2.0, 3.0, 4.0])
    for t in steps[:2]:
        agent.observe(t)
    assert len(agent.replay) == 0  # s_0's return needs three rewards
    agent.observe(steps[2])
    s, a, r, s2, done = stored(agent)[0]
    assert (s[0], a, r, s2[0], done) == (0.0, 0, 1.0 + 0.5 * 2.0 + 0.25 * 3.0, 3.0, False)
    agent.observe(steps[3])  # terminal: s_1, s_2 and s_3 are stored with returns to the end
    assert [(s[0], a, r, s2[0], done) for s, a, r, s2, done in stored(agent)[1:]] == [
        (1.0, 1, 2.0 + 0.5 * 3.0 + 0.25 * 4.0, 4.0, True),
        (2.0, 2, 3.0 + 0.5 * 4.0, 4.0, True),
        (3.0, 0, 4.0, 4.0, True)]
    agent.end_episode()
    agent.observe(episode([5.0])[0])  # a one-step episode: nothing of the last one is left
    assert stored(agent)[-1][2] == 5.0 and len(agent.replay) == 5


def test_an_aborted_episode_leaves_nothing_pending():
    agent = DQNAgent(2, 3, ExponentialSchedule(), seed=0, n_step=3, learning_starts=100)
    for t in episode([1.0, 2.0, 3.0])[:2]:
        agent.observe(t)
    agent.abort_episode()
    agent.observe(episode([7.0])[0])
    assert [r for _, _, r, _, _ in stored(agent)] == [7.0]


def test_the_bootstrap_is_discounted_by_gamma_to_the_n():
    torch.manual_seed(0)
    agent = DQNAgent(2, 3, ExponentialSchedule(), seed=0, gamma=0.9, n_step=4)
    next_states = torch.tensor([[0.3, -0.2], [1.0, 0.5]])
    with torch.no_grad():
        best = agent.online(next_states).max(dim=1).values
    targets = agent.td_targets(torch.tensor([1.0, 2.0]), next_states, torch.tensor([0.0, 1.0]))
    assert torch.allclose(targets, torch.stack([1.0 + 0.9 ** 4 * best[0], torch.tensor(2.0)]))


def test_n_step_needs_timeouts_to_be_terminal_and_at_least_one_step():
    with pytest.raises(ConfigError, match='terminal_on_timeout'):
        resolve({'dqn': {'n_step': 3}, 'learning': {'terminal_on_timeout': False}})
    with pytest.raises(ConfigError, match='n_step'):
        resolve({'dqn': {'n_step': 0}})


def n_step_config():
    config = make_config('dqn')
    config['dqn']['n_step'] = 3
    return config


def test_a_run_with_n_step_returns_is_a_function_of_its_seed_even_when_resumed(tmp_path):
    straight, _ = train(tmp_path, 'straight', n_step_config())
    one_step, _ = train(tmp_path, 'one_step', make_config('dqn'))
    rows = deterministic_rows(straight.run.episodes.path)
    assert rows != deterministic_rows(one_step.run.episodes.path)
    # Step 130 falls inside the third episode: the partial episode must be replayed.
    broken, result = train(tmp_path, 'broken', n_step_config(),
                           env=InterruptingWorld(at_step=130))
    assert result.status == 'interrupted'
    resumed, result = train(tmp_path, 'broken', n_step_config(), resume=True)
    assert result.completed and deterministic_rows(resumed.run.episodes.path) == rows
    for name, value in straight.agent.online.state_dict().items():
        assert torch.equal(value, resumed.agent.online.state_dict()[name]), name


def test_with_n_step_returns_every_update_is_made_ahead_and_changes_nothing():
    from test_learn_ahead import count_updates, transitions

    def agent():
        torch.manual_seed(0)
        return DQNAgent(3, 3, ExponentialSchedule(), seed=5, batch_size=8, learning_starts=8,
                        replay_capacity=24, hidden_layers=(16, 16), n_step=3,
                        updates_per_step=2, target_network=True, target_sync_every=7,
                        double_dqn=True)
    plain, ahead = agent(), agent()
    counts = count_updates(ahead)
    for transition in transitions(120, 3):  # every 9th is terminal; the replay wraps
        plain.act(transition.state)
        plain.observe(transition)
        ahead.act(transition.state)
        ahead.learn_ahead()
        ahead.observe(transition)
        if transition.done:
            assert repr(plain.end_episode()) == repr(ahead.end_episode())  # nan before updates
    assert plain.updates == ahead.updates > 0
    assert counts == {'ahead': ahead.updates, 'after': 0}  # none waits for the step
    for name, value in plain.online.state_dict().items():
        assert torch.equal(value, ahead.online.state_dict()[name]), name
    assert [plain.replay.transition(i)[2] for i in range(24)] == \
        [ahead.replay.transition(i)[2] for i in range(24)]


def strip_n_step(payload):
    payload['config']['dqn'].pop('n_step')
    payload['agent'].pop('n_step_pending')


def test_a_checkpoint_from_before_n_step_resumes_as_one_step_and_not_as_three(tmp_path):
    straight, _ = train(tmp_path, 'straight', make_config('dqn'))
    old, _ = train(tmp_path, 'old', make_config('dqn', episodes=4))
    rewrite_checkpoints(old, strip_n_step)
    with pytest.raises(ConfigError, match='differs from the checkpoint'):
        train(tmp_path, 'old', n_step_config(), resume=True)
    resumed, result = train(tmp_path, 'old', make_config('dqn'), resume=True)
    assert result.completed
    assert deterministic_rows(resumed.run.episodes.path) == \
        deterministic_rows(straight.run.episodes.path)


def test_the_steps_pending_mid_episode_survive_a_state_dict_round_trip():
    def agent():
        return DQNAgent(2, 3, ExponentialSchedule(), seed=0, gamma=0.9, n_step=3,
                        learning_starts=100)
    rewards = [np.float32(0.1), np.float32(-1.0), np.float32(0.37), np.float32(2.0)]
    steps = episode(rewards)
    straight, first = agent(), agent()
    for t in steps[:2]:
        straight.observe(t)
        first.observe(t)
    saved = copy.deepcopy(first.state_dict())
    assert len(saved['n_step_pending']) == 2
    resumed = agent()
    resumed.load_state_dict(saved)
    for t in steps[2:]:
        straight.observe(t)
        resumed.observe(t)
    assert len(stored(straight)) == len(stored(resumed)) == 4
    for a, b in zip(stored(straight), stored(resumed)):
        assert repr(a[1:3]) == repr(b[1:3]) and a[4] == b[4]
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[3], b[3])
