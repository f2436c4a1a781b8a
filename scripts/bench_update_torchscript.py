#!/usr/bin/env python3
"""What would a learner without Python gain? The DQN update of `ekf_dqn_p1.yaml` as the
learner runs it (agents/linear_stack.py, td_loss.py, adam_step.py), against the same ops in a
TorchScript function, which runs them with no Python between them, as a C++ node would; and
the same again with the update's independent products on a second thread (torch.jit.fork:
the two next-state passes beside the online pass, each weight's gradient beside the
gradient it passes down), the one parallelism that keeps every product single-threaded and
so keeps the bits. All must give the same bits; `make bench` prints the times.
"""

import argparse
import os
import sys
import time
from typing import List

import numpy as np
import torch
from torch import Tensor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))

from ekf_dqn_learning.agents import make_agent  # noqa: E402
from ekf_dqn_learning.config import load_config  # noqa: E402
from ekf_dqn_learning.features import FeatureExtractor  # noqa: E402


@torch.jit.script
def _forward(x: Tensor, weights_t: List[Tensor], biases: List[Tensor],
             activations: List[Tensor], keep: bool) -> Tensor:
    h = x
    for i in range(len(weights_t)):
        h = torch.addmm(biases[i], h, weights_t[i])
        if i < len(weights_t) - 1:
            h = torch.relu(h)
            if keep:
                activations.append(h)
    return h


@torch.jit.script
def _next_pass(x: Tensor, weights_t: List[Tensor], biases: List[Tensor]) -> Tensor:
    unused: List[Tensor] = []
    return _forward(x, weights_t, biases, unused, False)


@torch.jit.script
def _weight_gradient(grad: Tensor, layer_input: Tensor) -> Tensor:
    return grad.t().mm(layer_input)


@torch.jit.script
def _gradients(states: Tensor, actions: Tensor, rewards: Tensor, next_states: Tensor,
               dones: Tensor, weights_t: List[Tensor], weights: List[Tensor],
               biases: List[Tensor], target_t: List[Tensor], target_b: List[Tensor],
               flat_grad: Tensor, discount: float, beta: float, fork: bool) -> Tensor:
    """Huber loss, Double DQN with a target network: ekf_dqn_p1.yaml's update up to Adam.
    With `fork`, the products that do not wait for each other run on two threads."""
    activations: List[Tensor] = []
    if fork:
        next_future = torch.jit.fork(_next_pass, next_states, target_t, target_b)
        chosen_future = torch.jit.fork(_next_pass, next_states, weights_t, biases)
        q = _forward(states, weights_t, biases, activations, True)
        next_q = torch.jit.wait(next_future)
        chosen = torch.jit.wait(chosen_future).argmax(1, True)
    else:
        q = _forward(states, weights_t, biases, activations, True)
        next_q = _next_pass(next_states, target_t, target_b)
        chosen = _next_pass(next_states, weights_t, biases).argmax(1, True)
    predicted = q.gather(1, actions).squeeze(1)
    targets = rewards + discount * (1.0 - dones) * next_q.gather(1, chosen).squeeze(1)
    loss = torch.ops.aten.smooth_l1_loss(predicted, targets, 1, beta)
    grad = torch.ops.aten.smooth_l1_loss_backward(torch.ones_like(loss), predicted, targets,
                                                  1, beta)
    grad = grad.new_zeros(q.shape).scatter_add_(1, actions, grad.unsqueeze(1))
    flat_grad.zero_()
    inputs = [states] + activations
    for j in range(len(weights)):
        i = len(weights) - 1 - j
        passed_down = grad
        if fork:
            weight_future = torch.jit.fork(_weight_gradient, grad, inputs[i])
            biases[i].grad.add_(grad.sum([0], keepdim=True).squeeze(0))
            if i > 0:
                passed_down = torch.ops.aten.threshold_backward(grad.mm(weights[i]),
                                                                activations[i - 1], 0)
            weights[i].grad.add_(torch.jit.wait(weight_future))
        else:
            weights[i].grad.add_(_weight_gradient(grad, inputs[i]))
            biases[i].grad.add_(grad.sum([0], keepdim=True).squeeze(0))
            if i > 0:
                passed_down = torch.ops.aten.threshold_backward(grad.mm(weights[i]),
                                                                activations[i - 1], 0)
        grad = passed_down
    return loss


def scripted_update(agent, indices, fork=False):
    """The agent's _learn_on with its gradients in TorchScript (the rest as it runs)."""
    torch.set_flush_denormal(True)
    agent.replay.gather(indices, agent._np_states, agent._np_actions, agent._np_rewards,
                        agent._np_next, agent._np_dones)
    online, target = agent._online_ops, agent._target_ops
    with torch.no_grad():
        loss = _gradients(agent._t_states, agent._t_actions, agent._t_rewards, agent._t_next,
                          agent._t_dones, online._weights_t, online.weights, online.biases,
                          target._weights_t, target.biases, agent._flat_params.grad,
                          agent.bootstrap_discount, agent.td_loss.beta, fork)
    agent._step_on_gradients()
    return float(loss.item())


def filled_agent(config):
    torch.manual_seed(0)
    agent = make_agent(config, FeatureExtractor.from_config(config), 0)
    rng = np.random.default_rng(1)
    for _ in range(agent.replay.capacity):
        agent.replay.add(rng.normal(size=agent.state_dim), int(rng.integers(agent.num_actions)),
                         float(rng.normal()), rng.normal(size=agent.state_dim),
                         bool(rng.random() < 0.05))
    return agent


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--updates', type=int, default=500)
    parser.add_argument('--rounds', type=int, default=5)
    args = parser.parse_args(argv)
    config = load_config(os.path.join(ROOT, 'config', 'learner', 'ekf_dqn_p1.yaml'))
    dqn = config['dqn']
    if not (dqn['target_network'] and dqn['double_dqn'] and dqn['loss'] == 'huber'):
        print('the scripted gradients cover ekf_dqn_p1.yaml as it was: Huber loss, Double DQN '
              'and a target network')
        return 1
    # Two inter-op threads for the forked variant; each product stays on one BLAS thread.
    torch.set_num_interop_threads(2)
    python, scripted, forked = (filled_agent(config) for _ in range(3))
    updates = {'python': lambda i: python._learn_on(i),
               'torchscript': lambda i: scripted_update(scripted, i),
               'forked': lambda i: scripted_update(forked, i, fork=True)}
    for _ in range(600):   # past a target sync, and past TorchScript's profiling runs
        indices = python.replay.sample_indices(python.batch_size, python.rng)
        losses = {update(indices) for update in updates.values()}
        assert len(losses) == 1, losses
    same = all(torch.equal(python._flat_params.view(torch.int32),
                           agent._flat_params.view(torch.int32)) for agent in (scripted, forked))
    ms = {name: [] for name in updates}
    for _ in range(args.rounds):
        for name, update in updates.items():
            batches = [python.replay.sample_indices(python.batch_size, python.rng)
                       for _ in range(args.updates)]
            start = time.perf_counter()
            for indices in batches:
                update(indices)
            ms[name].append(1e3 * (time.perf_counter() - start) / args.updates)
    print('| DQN update of ekf_dqn_p1.yaml, one BLAS thread | ms per update, median of %d '
          'rounds (best) |' % args.rounds)
    print('|---|---|')
    print('| as the learner runs it (Python between the ops) | %.3f (%.3f) |'
          % (np.median(ms['python']), min(ms['python'])))
    print('| the same ops in TorchScript (no Python between them) | %.3f (%.3f) |'
          % (np.median(ms['torchscript']), min(ms['torchscript'])))
    print('| the same, the independent products on a second thread (torch.jit.fork) '
          '| %.3f (%.3f) |' % (np.median(ms['forked']), min(ms['forked'])))
    print('| parameters equal bit for bit after 600 updates each | %s |'
          % ('yes' if same else 'NO'))
    return 0 if same else 1


if __name__ == '__main__':
    sys.exit(main())
