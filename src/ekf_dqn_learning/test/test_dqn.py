import numpy as np
import pytest
import torch

from ekf_dqn_learning.agents import DQNAgent, Transition, make_agent
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.features import FeatureExtractor
from ekf_dqn_learning.schedules import ExponentialSchedule
from ekf_dqn_learning.trainer import Trainer
from synthetic_env import LineWorld


def test_network_shape_and_optimizer_follow_the_paper():
    config = resolve({})
    agent = make_agent(config, FeatureExtractor.from_config(config), seed=0)
    linear = [m for m in agent.online.modules() if isinstance(m, torch.nn.Linear)]
    assert [(m.in_features, m.out_features) for m in linear] == [(4, 200), (200, 200), (200, 3)]
    assert isinstance(agent.optimizer, torch.optim.Adam)
    assert agent.optimizer.param_groups[0]['lr'] == 1e-3
    assert agent.batch_size == 64 and agent.replay.capacity == 6000 and agent.target is None
    assert torch.get_num_threads() == 1


def test_act_returns_q_values_and_respects_greedy():
    agent = DQNAgent(4, 3, ExponentialSchedule(1.0, 0.995, 0.01), seed=0)
    state = np.array([0.1, 0.2, 0.3, 0.4], np.float32)
    action, q = agent.act(state, greedy=True)
    assert q.shape == (3,) and action == int(np.argmax(q))
    # epsilon = 1: every non-greedy action is random, so all actions show up.
    assert {agent.act(state)[0] for _ in range(60)} == {0, 1, 2}


def test_no_update_before_learning_starts_then_one_per_step():
    agent = DQNAgent(2, 3, ExponentialSchedule(), seed=0, batch_size=4, learning_starts=8)
    s = np.zeros(2, np.float32)
    for _ in range(7):
        agent.observe(Transition(s, 0, 0.0, s, False))
    assert agent.updates == 0
    agent.observe(Transition(s, 0, 0.0, s, False))
    agent.observe(Transition(s, 0, 0.0, s, False))
    assert agent.updates == 2


def test_terminal_transitions_do_not_bootstrap():
    agent = DQNAgent(1, 2, ExponentialSchedule(), seed=0, batch_size=1, learning_starts=1,
                     learning_rate=0.05, gamma=0.99)
    s = np.zeros(1, np.float32)
    for _ in range(400):
        agent.observe(Transition(s, 0, 1.0, s, True))
    # With no bootstrap the fixed point is Q(s, 0) = r = 1 (not 1 / (1 - gamma) = 100).
    assert agent.q_values(s)[0] == pytest.approx(1.0, abs=0.05)


@pytest.mark.parametrize('options', [
    {'target_network': True, 'target_sync_every': 5},
    {'target_network': True, 'target_sync_every': 4, 'double_dqn': True, 'loss': 'huber',
     'grad_clip_norm': 1.0},
    {'updates_per_step': 2},
    {'update_schedule': 'per_episode', 'updates_per_episode': 7},
])
def test_options_train_with_finite_losses(options):
    agent = DQNAgent(2, 3, ExponentialSchedule(), seed=0, batch_size=8, learning_starts=8,
                     **options)
    rng = np.random.default_rng(0)
    for i in range(30):
        s, s2 = rng.normal(size=2).astype(np.float32), rng.normal(size=2).astype(np.float32)
        agent.observe(Transition(s, i % 3, float(rng.normal()), s2, i % 10 == 9))
    loss = agent.end_episode()
    assert np.isfinite(loss)
    if options.get('update_schedule') == 'per_episode':
        assert agent.updates == 7
    if options.get('target_network'):
        online = agent.online.state_dict()
        synced = all(torch.equal(online[k], v) for k, v in agent.target.state_dict().items())
        assert synced == (agent.updates % options['target_sync_every'] == 0)


def test_state_dict_restores_bit_identical_learning():
    agent = DQNAgent(2, 3, ExponentialSchedule(), seed=0, batch_size=8, learning_starts=8,
                     target_network=True, target_sync_every=3)
    rng = np.random.default_rng(1)
    transitions = [Transition(rng.normal(size=2).astype(np.float32), int(rng.integers(3)),
                              float(rng.normal()), rng.normal(size=2).astype(np.float32), False)
                   for _ in range(40)]
    for t in transitions[:20]:
        agent.observe(t)
    copy = DQNAgent(2, 3, ExponentialSchedule(), seed=99, batch_size=8, learning_starts=8,
                    target_network=True, target_sync_every=3)
    copy.load_state_dict(agent.state_dict())
    for t in transitions[20:]:
        agent.observe(t)
        copy.observe(t)
    assert agent._episode_losses[-20:] == copy._episode_losses[-20:]
    for name, value in agent.online.state_dict().items():
        assert torch.equal(value, copy.online.state_dict()[name])


def random_policy_returns(episodes=50):
    env, rng, returns, successes = LineWorld(), np.random.default_rng(0), [], []
    for episode in range(episodes):
        env.reset(episode)
        done, total = False, 0.0
        while not done:
            _, reward, done, info = env.step(int(rng.integers(3)))
            total += reward
        returns.append(total)
        successes.append(info['success'])
    return np.mean(returns), np.mean(successes)


def test_dqn_learns_the_corridor(tmp_path):
    config = resolve({'run': {'name': 'corridor', 'episodes': 40, 'seed': 3, 'plot': False},
                      'epsilon': {'decay': 0.9, 'minimum': 0.05},
                      'learning': {'gamma': 0.9},
                      'features': {'position_center': [0.0, 0.0], 'position_scale': 1.0,
                                   'speed_scale': 0.1},
                      'dqn': {'learning_starts': 32, 'hidden_layers': [64, 64]}})
    trainer = Trainer(config, LineWorld(), runs_root=str(tmp_path), handle_signals=False)
    trainer.train()
    evaluation = trainer.evaluate(episodes=5)
    random_return, random_success = random_policy_returns()
    assert random_success < 0.2 and random_return < 0.0  # the task is not solved by chance
    # Greedy: straight to the target, 0.9 m of approach plus the +1 of the target.
    assert evaluation.success_rate() == 1.0
    assert np.mean(evaluation.returns()) == pytest.approx(1.9, abs=1e-6)


def _set_bias(network, bias):
    linear = [m for m in network.modules() if isinstance(m, torch.nn.Linear)]
    with torch.no_grad():
        linear[0].weight.zero_()
        linear[0].bias.copy_(torch.tensor(bias))


@pytest.mark.parametrize('target_network,double_dqn,expected', [
    (False, False, 0.5 + 0.9 * 1.0),  # max over the online network
    (True, False, 0.5 + 0.9 * 5.0),   # max over the target network
    (True, True, 0.5 + 0.9 * 2.0),    # online argmax (action 0), valued by the target network
])
def test_td_targets_pick_and_value_with_the_right_network(target_network, double_dqn, expected):
    # One linear layer with zero weights: Q(s) is its bias, so every case is exact.
    agent = DQNAgent(1, 2, ExponentialSchedule(1.0, 0.995, 0.01), seed=0, gamma=0.9,
                     hidden_layers=(), target_network=target_network, double_dqn=double_dqn)
    _set_bias(agent.online, [1.0, 0.0])
    if agent.target is not None:
        _set_bias(agent.target, [2.0, 5.0])
    rewards = torch.tensor([0.5, 0.5])
    next_states = torch.zeros(2, 1)
    dones = torch.tensor([0.0, 1.0])
    targets = agent.td_targets(rewards, next_states, dones)
    assert targets[0].item() == pytest.approx(expected)
    assert targets[1].item() == pytest.approx(0.5)  # terminal: no bootstrap
