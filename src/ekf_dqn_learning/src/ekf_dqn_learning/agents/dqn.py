"""DQN with the paper's defaults, plus the usual stabilisers as options.

Paper (Table 1, Section 6): MLP input-200-200-actions, Adam 1e-3, batch 64, replay 6000,
MSE on r + gamma max_a Q(s', a), no target network. Options: target network with a sync
period, Double DQN, Huber loss, gradient-norm clipping, several updates per step, updates
at the end of each episode instead (Algorithm 1's placement), learning starts, n-step returns,
and a greedy policy that is a moving average of the online network's weights.
EKF-DQN(p) is this class fed with EKF-predicted states (see features.py).
"""

import numpy as np
import torch
from torch import nn

from ..blas_threads import pin_blas_threads
from .adam_step import AdamStep
from .base import Agent
from .flat_parameters import flatten_parameters
from .linear_stack import LinearStack
from .network import QNetwork
from .td_loss import TdLoss
from ..replay import ReplayBuffer


class DQNAgent(Agent):

    algorithm = 'dqn'

    def __init__(self, state_dim, num_actions, epsilon_schedule, seed, gamma=0.95,
                 hidden_layers=(200, 200), learning_rate=1e-3, batch_size=64,
                 replay_capacity=6000, sample_with_replacement=False, learning_starts=64,
                 update_schedule='per_step', updates_per_step=1, updates_per_episode=50,
                 target_network=False, target_sync_every=500, double_dqn=False, loss='mse',
                 huber_delta=1.0, grad_clip_norm=0.0, n_step=1, policy_average_decay=0.0):
        super().__init__(num_actions, epsilon_schedule, seed)
        # One thread: the networks are tiny, so thread start-up costs more than it saves,
        # and it keeps the two shared cores free for the simulator.
        torch.set_num_threads(1)
        pin_blas_threads()
        # numpy computes its float limits lazily and warns if that happens after the flush.
        for dtype in (np.float16, np.float32, np.float64, np.longdouble):
            np.finfo(dtype)
        _flush_denormals()
        self.state_dim = int(state_dim)
        self.gamma = float(gamma)
        self.batch_size = int(batch_size)
        self.sample_with_replacement = bool(sample_with_replacement)
        self.learning_starts = max(int(learning_starts), 1)
        self.update_schedule = update_schedule
        self.updates_per_step = int(updates_per_step)
        self.updates_per_episode = int(updates_per_episode)
        self.target_sync_every = int(target_sync_every)
        self.double_dqn = bool(double_dqn)
        self.grad_clip_norm = float(grad_clip_norm)
        # n-step returns: the replay holds (s_k, a_k, r_{k+1} + ... + gamma^(n-1) r_{k+n},
        # s_{k+n}, done), bootstrapped with gamma^n; a terminal step stores the episode's last
        # n - 1 states' returns to the end. n = 1 is one-step DQN (gamma ** 1 == gamma).
        self.n_step = int(n_step)
        if self.n_step < 1:
            raise ValueError('n_step must be >= 1')
        self.bootstrap_discount = self.gamma ** self.n_step
        self._pending = []  # (state, action, reward) of this episode's steps not yet stored
        self.updates = 0
        self._ahead = None  # learn_ahead()'s (batch indices, loss or None) per update

        self.online = QNetwork(self.state_dim, self.num_actions, hidden_layers)
        self.target = None
        if target_network:
            self.target = QNetwork(self.state_dim, self.num_actions, hidden_layers)
            self.target.load_state_dict(self.online.state_dict())
            self.target.requires_grad_(False)
        self._flat_params = flatten_parameters(self.online)
        # The greedy policy can be an exponential moving average of the online weights (one
        # lerp of the flat buffers per update): it only acts greedily, so training explores
        # and learns exactly as without it, and the policy handed on averages over the last
        # ~1 / (1 - decay) updates instead of being one sample of a network that still moves.
        self.policy_average_decay = float(policy_average_decay)
        self.average = None
        if self.policy_average_decay > 0.0:
            # Its initial weights are overwritten: drawing them must not move torch's stream.
            with torch.random.fork_rng(devices=[]):
                self.average = QNetwork(self.state_dim, self.num_actions, hidden_layers)
            self.average.load_state_dict(self.online.state_dict())
            self._average_flat = flatten_parameters(self.average)
        self.optimizer = torch.optim.Adam([self._flat_params], lr=learning_rate)
        self.td_loss = TdLoss(loss, huber_delta)
        # The update runs the networks' ops by hand (linear_stack.py): the same numbers as
        # the modules with autograd and torch.optim.Adam, a fifth less time an update.
        self._online_ops = LinearStack(self.online)
        self._target_ops = LinearStack(self.target) if self.target is not None else None
        self._average_ops = LinearStack(self.average) if self.average is not None else None
        self._adam = AdamStep(self.optimizer, self._flat_params)
        self.replay = ReplayBuffer(replay_capacity, self.state_dim)
        self._allocate_batch()

    @classmethod
    def from_config(cls, config, state_dim, epsilon_schedule, seed):
        dcfg = config['dqn']
        return cls(state_dim, len(config['actions']), epsilon_schedule, seed,
                   gamma=config['learning']['gamma'], hidden_layers=dcfg['hidden_layers'],
                   learning_rate=dcfg['learning_rate'], batch_size=dcfg['batch_size'],
                   replay_capacity=dcfg['replay_capacity'],
                   sample_with_replacement=dcfg['sample_with_replacement'],
                   learning_starts=dcfg['learning_starts'],
                   update_schedule=dcfg['update_schedule'],
                   updates_per_step=dcfg['updates_per_step'],
                   updates_per_episode=dcfg['updates_per_episode'],
                   target_network=dcfg['target_network'],
                   target_sync_every=dcfg['target_sync_every'], double_dqn=dcfg['double_dqn'],
                   loss=dcfg['loss'], huber_delta=dcfg['huber_delta'],
                   grad_clip_norm=dcfg['grad_clip_norm'], n_step=dcfg['n_step'],
                   policy_average_decay=dcfg['policy_average_decay'])

    def _allocate_batch(self):
        # numpy arrays and the tensors viewing them share memory, so filling a batch is a
        # np.take into these buffers with no per-update tensor allocation.
        b, d = self.batch_size, self.state_dim
        self._np_states = np.zeros((b, d), dtype=np.float32)
        self._np_actions = np.zeros(b, dtype=np.int64)
        self._np_rewards = np.zeros(b, dtype=np.float32)
        self._np_next = np.zeros((b, d), dtype=np.float32)
        self._np_dones = np.zeros(b, dtype=np.float32)
        self._t_states = torch.from_numpy(self._np_states)
        self._t_actions = torch.from_numpy(self._np_actions).unsqueeze(1)
        self._t_rewards = torch.from_numpy(self._np_rewards)
        self._t_next = torch.from_numpy(self._np_next)
        self._t_dones = torch.from_numpy(self._np_dones)
        self._np_act_input = np.zeros((1, d), dtype=np.float32)
        self._t_act_input = torch.from_numpy(self._np_act_input)

    def q_values(self, state):
        return self._q_values_of(self._online_ops, state)

    def greedy_q_values(self, state):
        return self._q_values_of(self._greedy_ops, state)

    @property
    def _greedy_network(self):
        return self.online if self.average is None else self.average

    @property
    def _greedy_ops(self):
        return self._online_ops if self._average_ops is None else self._average_ops

    def _q_values_of(self, network_ops, state):
        _flush_denormals()
        self._np_act_input[0] = state
        return network_ops.forward(self._t_act_input)[0].numpy().copy()

    def learn_ahead(self):
        """Makes now the updates the coming observe() makes, as far as they do not read the
        transition it brings: called while the environment steps, so the two overlap.

        observe() adds the transition into one replay slot, then draws each update's batch.
        The draws depend only on the replay's size and the RNG, so they are made here in the
        same order; an update whose batch misses that slot reads exactly what it would read
        after the add and runs now. From the first batch that holds the slot on, the updates
        wait for observe(). The run is bit-identical either way.
        With n-step returns a step's updates read the replay as it was before the step (see
        observe()), so all of them are made here.
        """
        self._ahead = []
        if self.update_schedule != 'per_step':
            return
        if self.n_step > 1:
            self._ahead = [(None, loss) for loss in self._updates_before_storing()]
            return
        size = min(len(self.replay) + 1, self.replay.capacity)
        if size < self.learning_starts:
            return
        slot = self.replay.next_slot
        blocked = False
        for _ in range(self.updates_per_step):
            indices = self.replay.sample_indices(self.batch_size, self.rng,
                                                 replace=self.sample_with_replacement,
                                                 size=size)
            blocked = blocked or bool(np.any(indices == slot))
            self._ahead.append((indices, None if blocked else self._learn_on(indices)))

    def observe(self, transition):
        ahead, self._ahead = self._ahead, None
        if self.n_step > 1:
            # A step stores none, one or (ending an episode) up to n transitions, which
            # learn_ahead() cannot know, so its updates sample the replay as it was before
            # the step stores any: then they never wait for the step. (The one-step order,
            # store then update, is kept for n = 1: every result so far was made with it.)
            if ahead is None:
                self._episode_losses.extend(self._updates_before_storing())
            else:
                self._episode_losses.extend(loss for _, loss in ahead)
            for stored in self._transitions_to_store(transition):
                self.replay.add(*stored)
            self.total_steps += 1
            return
        self.replay.add(transition.state, transition.action, transition.reward,
                        transition.next_state, transition.done)
        self.total_steps += 1
        if ahead is not None:
            for indices, loss in ahead:
                self._episode_losses.append(self._learn_on(indices) if loss is None else loss)
        elif self.update_schedule == 'per_step' and len(self.replay) >= self.learning_starts:
            for _ in range(self.updates_per_step):
                self._episode_losses.append(self.learn())

    def _updates_before_storing(self):
        if self.update_schedule != 'per_step' or len(self.replay) < self.learning_starts:
            return []
        return [self.learn() for _ in range(self.updates_per_step)]

    def _transitions_to_store(self, t):
        self._pending.append((np.array(t.state, copy=True), t.action, t.reward))
        stored = []
        if t.done:
            while self._pending:
                stored.append(self._pop_n_step(t.next_state, True))
        elif len(self._pending) == self.n_step:
            stored.append(self._pop_n_step(t.next_state, False))
        return stored

    def _pop_n_step(self, next_state, done):
        state, action, _ = self._pending[0]
        ret = sum(self.gamma ** i * r for i, (_, _, r) in enumerate(self._pending))
        del self._pending[0]
        return state, action, ret, next_state, done

    def end_episode(self):
        # Every training episode ends on a terminal step (config.py refuses n-step returns
        # with learning.terminal_on_timeout false), which stored all of its steps.
        self._pending = []
        if self.update_schedule == 'per_episode' and len(self.replay) >= self.learning_starts:
            for _ in range(self.updates_per_episode):
                self._episode_losses.append(self.learn())
        return super().end_episode()

    def learn(self):
        """One gradient step on a sampled batch; returns the loss."""
        return self._learn_on(self.replay.sample_indices(
            self.batch_size, self.rng, replace=self.sample_with_replacement))

    def _learn_on(self, indices):
        _flush_denormals()
        self.replay.gather(indices, self._np_states, self._np_actions, self._np_rewards,
                           self._np_next, self._np_dones)
        activations = []
        q = self._online_ops.forward(self._t_states, activations)
        predicted = q.gather(1, self._t_actions).squeeze(1)
        targets = self.td_targets(self._t_rewards, self._t_next, self._t_dones)
        loss, grad_predicted = self.td_loss(predicted, targets)
        # What autograd does for gather(1, actions).squeeze(1) (gather_backward).
        grad_q = grad_predicted.new_zeros(q.shape).scatter_add_(
            1, self._t_actions, grad_predicted.unsqueeze(1))
        # The per-layer gradients are views of this buffer, so one fill zeroes them all.
        self._flat_params.grad.zero_()
        self._online_ops.backward(grad_q, self._t_states, activations)
        self._step_on_gradients()
        return float(loss.item())

    def _step_on_gradients(self):
        """The update's tail once the gradients are in: clipping, Adam's step, the moving
        average and the target network's sync."""
        if self.grad_clip_norm > 0.0:
            nn.utils.clip_grad_norm_([self._flat_params], self.grad_clip_norm)
        self._adam.step()
        if self.average is not None:
            self._average_flat.data.lerp_(self._flat_params.data,
                                          1.0 - self.policy_average_decay)
        self.updates += 1
        if self.target is not None and self.updates % self.target_sync_every == 0:
            self.target.load_state_dict(self.online.state_dict())

    def abort_episode(self):
        # Forgets the updates still waiting for the step that never came; those made ahead
        # stay made, as the ones of the aborted episode's earlier steps do: the trainer
        # replays an aborted episode from the last episode boundary's snapshot.
        super().abort_episode()
        self._ahead = None
        self._pending = []

    def td_targets(self, rewards, next_states, dones):
        """r + gamma^n (1 - done) Q(s', a*) (Eq. 1 / Eq. 12; n = 1 but with n-step
        returns): a* = argmax of the bootstrap
        network (the target network if any) for DQN, argmax of the online network evaluated
        by the target network for Double DQN."""
        with torch.no_grad():
            bootstrap = self._target_ops if self._target_ops is not None else self._online_ops
            next_q = bootstrap.forward(next_states)
            if self.double_dqn:
                chosen = self._online_ops.forward(next_states).argmax(dim=1, keepdim=True)
                next_value = next_q.gather(1, chosen).squeeze(1)
            else:
                next_value = next_q.max(dim=1).values
            return rewards + self.bootstrap_discount * (1.0 - dones) * next_value

    def state_dict(self):
        state = super().state_dict()
        state.update({
            'updates': self.updates,
            'online': self.online.state_dict(),
            'target': self.target.state_dict() if self.target is not None else None,
            'average': self.average.state_dict() if self.average is not None else None,
            'optimizer': self.optimizer.state_dict(),
            'replay': self.replay.state_dict(),
            'n_step_pending': [(s.copy(), a, r) for s, a, r in self._pending],
        })
        return state

    def load_state_dict(self, state):
        super().load_state_dict(state)
        self.updates = int(state['updates'])
        self.online.load_state_dict(state['online'])
        if (state['target'] is None) != (self.target is None):
            raise ValueError('checkpoint and config disagree on dqn.target_network')
        if self.target is not None:
            self.target.load_state_dict(state['target'])
        if (state.get('average') is None) != (self.average is None):
            raise ValueError('checkpoint and config disagree on dqn.policy_average_decay '
                             '(whether the greedy policy is a moving average)')
        if self.average is not None:
            self.average.load_state_dict(state['average'])
        self.optimizer.load_state_dict(state['optimizer'])
        self.replay.load_state_dict(state['replay'])
        self._pending = [(np.array(s, copy=True), int(a), float(r))
                         for s, a, r in state.get('n_step_pending', [])]
        self._ahead = None

    def policy_state_dict(self):
        # A policy file's 'online' is the network that acts greedily, whichever it is.
        return {'algorithm': self.algorithm,
                'online': {k: v.detach().clone()
                           for k, v in self._greedy_network.state_dict().items()}}

    @classmethod
    def policy_state_from_full(cls, state):
        average = state.get('average')
        return {'algorithm': state.get('algorithm'),
                'online': state['online'] if average is None else average}

    def load_policy_state_dict(self, state):
        self._check_algorithm(state)
        for network in (self.online, self.target, self.average):
            if network is not None:
                network.load_state_dict(state['online'])


def _flush_denormals():
    # Adam's second-moment estimates decay into subnormal floats, which the CPU handles in
    # microcode at ~100x the cost; flushing them to zero halves the optimizer step. The flag
    # is per thread, so it is set on every call (~0.04 us) in case the caller changed threads;
    # that also keeps a resumed run numerically identical to a straight one.
    torch.set_flush_denormal(True)


class EkfDQNAgent(DQNAgent):
    """DQN over the EKF's p-step predictions; identical learning, tagged for checkpoints."""

    algorithm = 'ekf_dqn'
