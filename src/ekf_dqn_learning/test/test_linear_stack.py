"""The hand-run update (linear_stack.py, td_loss.py, adam_step.py) gives bit for bit what
nn.Module, loss.backward() and torch.optim.Adam give, in every DQN option that touches it."""

import numpy as np
import pytest
import torch
from torch import nn

from ekf_dqn_learning.agents import DQNAgent
from ekf_dqn_learning.agents.adam_step import AdamStep
from ekf_dqn_learning.agents.linear_stack import LinearStack
from ekf_dqn_learning.agents.td_loss import TdLoss
from ekf_dqn_learning.schedules import ExponentialSchedule


def reference_loss(options):
    """The loss module the options ask for, from the options (not from the agent under test)."""
    if options.get('loss', 'mse') == 'huber':
        return nn.SmoothL1Loss(beta=options.get('huber_delta', 1.0))
    return nn.MSELoss()


def autograd_update(agent, indices, loss_fn):
    """The update as it was written before linear_stack.py: the reference."""
    torch.set_flush_denormal(True)
    agent.replay.gather(indices, agent._np_states, agent._np_actions, agent._np_rewards,
                        agent._np_next, agent._np_dones)
    predicted = agent.online(agent._t_states).gather(1, agent._t_actions).squeeze(1)
    with torch.no_grad():
        bootstrap = agent.target if agent.target is not None else agent.online
        next_q = bootstrap(agent._t_next)
        if agent.double_dqn:
            chosen = agent.online(agent._t_next).argmax(dim=1, keepdim=True)
            next_value = next_q.gather(1, chosen).squeeze(1)
        else:
            next_value = next_q.max(dim=1).values
        targets = agent._t_rewards + agent.bootstrap_discount * (1.0 - agent._t_dones) * next_value
    loss = loss_fn(predicted, targets)
    agent._flat_params.grad.zero_()
    loss.backward()
    if agent.grad_clip_norm > 0.0:
        nn.utils.clip_grad_norm_([agent._flat_params], agent.grad_clip_norm)
    agent.optimizer.step()
    if agent.average is not None:
        agent._average_flat.data.lerp_(agent._flat_params.data, 1.0 - agent.policy_average_decay)
    agent.updates += 1
    if agent.target is not None and agent.updates % agent.target_sync_every == 0:
        agent.target.load_state_dict(agent.online.state_dict())
    return float(loss.item())


def filled_agent(state_dim, hidden, options):
    torch.manual_seed(1)
    agent = DQNAgent(state_dim, 3, ExponentialSchedule(), seed=4, hidden_layers=hidden,
                     replay_capacity=500, **options)
    rng = np.random.default_rng(2)
    for i in range(500):
        # Large rewards push Huber's gradient into both of its branches.
        agent.replay.add(rng.normal(size=state_dim), i % 3, float(5.0 * rng.normal()),
                         rng.normal(size=state_dim), i % 11 == 10)
    return agent


def bits(tensor):
    return tensor.detach().contiguous().view(torch.int32).clone()


@pytest.mark.parametrize('state_dim, hidden, options', [
    # The project's default network and batch (the kernels BLAS picks depend on the sizes).
    (40, (200, 200), {'loss': 'huber', 'target_network': True, 'target_sync_every': 40,
                      'double_dqn': True}),
    (40, (200, 200), {'loss': 'mse'}),
    (5, (16, 8, 12), {'loss': 'huber', 'huber_delta': 0.3, 'target_network': True,
                      'target_sync_every': 7, 'grad_clip_norm': 0.5, 'batch_size': 10}),
    (5, (16,), {'loss': 'mse', 'double_dqn': True, 'policy_average_decay': 0.9,
                'batch_size': 7, 'learning_rate': 3e-3}),
    # No hidden layer; the default Huber delta; a batch of one row through a width of one.
    (5, (), {'loss': 'huber', 'target_network': True, 'target_sync_every': 5}),
    (1, (1,), {'loss': 'huber', 'batch_size': 1}),
])
def test_hand_run_update_equals_autograd_and_adam_bit_for_bit(state_dim, hidden, options):
    reference, agent = (filled_agent(state_dim, hidden, options) for _ in range(2))
    loss_fn = reference_loss(options)
    state = np.linspace(-1.0, 1.0, state_dim).astype(np.float32)
    for _ in range(120):
        indices = reference.replay.sample_indices(reference.batch_size, reference.rng)
        assert agent._learn_on(indices) == autograd_update(reference, indices, loss_fn)
    # Acting reads the online network, the greedy policy the average one where there is one.
    assert np.array_equal(agent.q_values(state), reference.q_values(state))
    assert np.array_equal(agent.greedy_q_values(state), reference.greedy_q_values(state))
    with torch.no_grad():
        greedy = reference.average if reference.average is not None else reference.online
        assert np.array_equal(agent.greedy_q_values(state),
                              greedy(torch.from_numpy(state)[None]).numpy()[0])
    assert torch.equal(bits(agent._flat_params), bits(reference._flat_params))
    ours, theirs = (a.optimizer.state_dict()['state'][0] for a in (agent, reference))
    for key in ('step', 'exp_avg', 'exp_avg_sq'):
        assert torch.equal(bits(ours[key].float()), bits(theirs[key].float())), key
    for name in ('target', 'average'):
        ours, theirs = getattr(agent, name), getattr(reference, name)
        if ours is not None:
            for a, b in zip(ours.parameters(), theirs.parameters()):
                assert torch.equal(bits(a), bits(b)), name
    # The parameters moved (a comparison of two frozen networks would prove nothing).
    assert not torch.equal(agent._flat_params, filled_agent(state_dim, hidden,
                                                            options)._flat_params)


def test_a_checkpoint_loaded_into_a_stepped_agent_steps_as_autograd_would():
    # The loaded optimizer replaces its param group (here with another learning rate) and
    # its state tensors; the next steps must use those, as torch.optim.Adam does.
    options = {'loss': 'huber', 'target_network': True, 'target_sync_every': 9}
    donor = filled_agent(5, (16, 8), dict(options, learning_rate=3e-3))
    loss_fn = reference_loss(options)
    for _ in range(13):
        donor._learn_on(donor.replay.sample_indices(donor.batch_size, donor.rng))
    checkpoint = donor.state_dict()
    reference, agent = (filled_agent(5, (16, 8), options) for _ in range(2))
    for _ in range(5):
        indices = agent.replay.sample_indices(agent.batch_size, agent.rng)
        agent._learn_on(indices)
        autograd_update(reference, indices, loss_fn)
    agent.load_state_dict(checkpoint)
    reference.load_state_dict(checkpoint)
    for _ in range(20):
        indices = agent.replay.sample_indices(agent.batch_size, agent.rng)
        assert agent._learn_on(indices) == autograd_update(reference, indices, loss_fn)
    assert torch.equal(bits(agent._flat_params), bits(reference._flat_params))


@pytest.mark.parametrize('kind, delta', [('mse', 1.0), ('huber', 1.0), ('huber', 0.3)])
def test_td_loss_and_its_gradient_equal_the_loss_modules_with_backward(kind, delta):
    predicted = torch.linspace(-3.0, 3.0, 64).requires_grad_()
    targets = torch.cos(torch.arange(64.0))
    module = nn.MSELoss() if kind == 'mse' else nn.SmoothL1Loss(beta=delta)
    expected = module(predicted, targets)
    expected.backward()
    loss, grad = TdLoss(kind, delta)(predicted.detach(), targets)
    assert torch.equal(bits(loss), bits(expected))
    assert torch.equal(bits(grad), bits(predicted.grad))


def test_a_weight_re_seated_after_the_stack_was_made_is_refused():
    agent = filled_agent(5, (16,), {})
    agent.online.layers[0].weight.data = agent.online.layers[0].weight.data.clone()
    with pytest.raises(RuntimeError, match='re-seated'):
        agent._learn_on(agent.replay.sample_indices(agent.batch_size, agent.rng))


def test_hand_run_forward_equals_the_module_and_follows_loaded_weights():
    agent = filled_agent(40, (200, 200), {'target_network': True})
    states = torch.randn(64, 40)
    with torch.no_grad():
        assert torch.equal(bits(agent._online_ops.forward(states)), bits(agent.online(states)))
        agent.online.load_state_dict({k: v * 2.0 for k, v in agent.online.state_dict().items()})
        assert torch.equal(bits(agent._online_ops.forward(states)), bits(agent.online(states)))
    state = np.ones(40, np.float32)
    assert np.array_equal(agent.q_values(state),
                          agent.online(torch.from_numpy(state)[None]).detach().numpy()[0])


def test_the_hand_run_parts_refuse_what_they_do_not_replicate():
    with pytest.raises(ValueError, match='huber_delta'):
        TdLoss('huber', 0.0)
    with pytest.raises(ValueError, match='unknown loss'):
        TdLoss('l1')
    for layers in ((nn.Linear(2, 2), nn.Tanh(), nn.Linear(2, 2)),
                   (nn.Linear(2, 2), nn.Linear(2, 2), nn.ReLU())):
        with pytest.raises(ValueError, match='Linear'):
            LinearStack(type('Net', (), {'layers': nn.Sequential(*layers)})())
    param = nn.Parameter(torch.zeros(3))
    with pytest.raises(ValueError, match='amsgrad'):
        AdamStep(torch.optim.Adam([param], amsgrad=True), param)
    with pytest.raises(ValueError, match='exactly one'):
        AdamStep(torch.optim.Adam([param, nn.Parameter(torch.zeros(2))]), param)
    # A loaded state dict replaces the group: its options are checked again at the step.
    optimizer = torch.optim.Adam([param])
    step = AdamStep(optimizer, param)
    param.grad = torch.ones(3)
    step.step()
    optimizer.param_groups[0]['weight_decay'] = 0.1
    with pytest.raises(ValueError, match='weight_decay'):
        step.step()
