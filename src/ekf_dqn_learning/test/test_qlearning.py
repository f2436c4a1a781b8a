import numpy as np
import pytest

from ekf_dqn_learning.agents import GridDiscretiser, QLearningAgent, Transition, make_agent
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.features import FeatureExtractor
from ekf_dqn_learning.schedules import ExponentialSchedule


def make(alpha=0.5, gamma=0.9):
    grid = GridDiscretiser([0, 1, 2], bins=[4, 4, 2], low=[0.0, 0.0, 0.0], high=[4.0, 4.0, 1.0])
    return QLearningAgent(3, grid, alpha, gamma, ExponentialSchedule(1.0, 0.5, 0.1), seed=0)


def state(x, y, v):
    return np.array([x, y, v, 0.0], dtype=np.float32)


def test_discretiser_bins_and_clamps():
    grid = GridDiscretiser([0, 2], bins=[4, 2], low=[0.0, 0.0], high=[4.0, 1.0])
    assert grid(state(0.0, 9.0, 0.0)) == (0, 0)
    assert grid(state(3.99, 0.0, 0.6)) == (3, 1)
    assert grid(state(-5.0, 0.0, 7.0)) == (0, 1)
    assert grid(state(1.0, 0.0, 0.49)) == (1, 0)


def test_eq1_updates_with_exact_numbers():
    agent = make()
    s, s_next = state(0.5, 0.5, 0.2), state(1.5, 0.5, 0.7)
    agent.observe(Transition(s, 1, 1.0, s_next, False))
    # Q(s,1) = 0 + 0.5 * (1 + 0.9 * max Q(s', .) - 0) with Q(s', .) = 0
    assert agent.table[0, 0, 0, 1] == pytest.approx(0.5)
    agent.table[1, 0, 1] = [0.2, 0.8, 0.1]
    agent.observe(Transition(s, 1, 0.5, s_next, False))
    # 0.5 + 0.5 * (0.5 + 0.9 * 0.8 - 0.5) = 0.86
    assert agent.table[0, 0, 0, 1] == pytest.approx(0.86)
    agent.observe(Transition(s, 2, -1.0, s_next, True))
    # Terminal: no bootstrap from s', whatever Q(s', .) holds.
    assert agent.table[0, 0, 0, 2] == pytest.approx(-0.5)
    np.testing.assert_allclose(agent.q_values(s), [0.0, 0.86, -0.5])
    assert agent.end_episode() == pytest.approx(np.mean([1.0, 0.72 ** 2, 1.0]))


def test_greedy_picks_the_best_action_and_breaks_ties_randomly():
    agent = make()
    s = state(0.5, 0.5, 0.2)
    agent.table[0, 0, 0] = [0.1, 0.3, 0.2]
    assert all(agent.act(s, greedy=True)[0] == 1 for _ in range(20))
    agent.table[0, 0, 0] = 0.0
    assert {agent.act(s, greedy=True)[0] for _ in range(60)} == {0, 1, 2}


def test_epsilon_decays_per_episode():
    agent = make()
    assert agent.epsilon == 1.0
    agent.end_episode()
    assert agent.epsilon == 0.5
    for _ in range(10):
        agent.end_episode()
    assert agent.epsilon == 0.1


def test_state_dict_round_trip():
    agent = make()
    agent.observe(Transition(state(0.5, 0.5, 0.2), 0, 2.0, state(3.0, 3.0, 0.9), False))
    agent.end_episode()
    copy = make()
    copy.load_state_dict(agent.state_dict())
    np.testing.assert_array_equal(copy.table, agent.table)
    assert copy.episode == 1
    assert [copy.act(state(1, 1, 0))[0] for _ in range(20)] == \
        [agent.act(state(1, 1, 0))[0] for _ in range(20)]


def test_factory_builds_the_configured_grid():
    config = resolve({'algorithm': 'qlearning', 'qlearning': {
        'state_features': ['x', 'y', 'v'], 'bins': [10, 8, 3], 'low': [-5.0, -4.0, 0.0],
        'high': [5.0, 4.0, 0.6], 'alpha': 0.2}})
    agent = make_agent(config, FeatureExtractor.from_config(config), seed=1)
    assert agent.table.shape == (10, 8, 3, 3) and agent.alpha == 0.2
    assert agent.gamma == config['learning']['gamma']


def test_the_grid_may_hold_dqn_features_in_physical_units():
    config = resolve({'algorithm': 'qlearning',
                      'features': {'target_one_hot': True, 'target_relative': True},
                      'qlearning': {'state_features': ['target_bearing_sin', 'target_bearing_cos',
                                                       'target_distance', 'target_1'],
                                    'bins': [8, 8, 6, 2], 'low': [-1.0, -1.0, 0.0, 0.0],
                                    'high': [1.0, 1.0, 9.0, 1.0]}})
    features = FeatureExtractor.from_config(config)
    assert not features.normalise  # metres, whatever the DQN features normalise
    agent = make_agent(config, features, seed=1)
    assert agent.table.shape == (8, 8, 6, 2, 3)
    names = [features.names[i] for i in agent.discretiser.feature_indices]
    assert names == ['target_bearing_sin', 'target_bearing_cos', 'target_distance', 'target_1']
    # The paper's grid is untouched by the new switches (all off by default).
    plain = resolve({'algorithm': 'qlearning'})
    assert FeatureExtractor.from_config(plain).names == ('x', 'y', 'v', 'omega')
