"""Tabular Q-learning (Eq. 1) on a uniform grid over chosen state features."""

import numpy as np
import torch

from .base import Agent


class GridDiscretiser:
    """Maps a state vector to a tuple of bin indices; values outside [low, high) clamp."""

    def __init__(self, feature_indices, bins, low, high):
        self.feature_indices = np.asarray(feature_indices, dtype=np.int64)
        self.bins = np.asarray(bins, dtype=np.int64)
        self.low = np.asarray(low, dtype=np.float64)
        self.width = (np.asarray(high, dtype=np.float64) - self.low) / self.bins

    def __call__(self, state):
        values = np.asarray(state, dtype=np.float64)[self.feature_indices]
        cells = np.floor((values - self.low) / self.width).astype(np.int64)
        return tuple(np.clip(cells, 0, self.bins - 1))


class QLearningAgent(Agent):
    """Q(s,a) <- Q(s,a) + alpha (r + gamma max_a' Q(s',a') - Q(s,a)); no bootstrap at the end."""

    algorithm = 'qlearning'

    def __init__(self, num_actions, discretiser, alpha, gamma, epsilon_schedule, seed):
        super().__init__(num_actions, epsilon_schedule, seed)
        self.discretiser = discretiser
        self.alpha = float(alpha)
        self.gamma = float(gamma)
        self.table = np.zeros(tuple(discretiser.bins) + (self.num_actions,), dtype=np.float64)

    @classmethod
    def from_config(cls, config, feature_names, epsilon_schedule, seed):
        qcfg = config['qlearning']
        indices = [list(feature_names).index(name) for name in qcfg['state_features']]
        discretiser = GridDiscretiser(indices, qcfg['bins'], qcfg['low'], qcfg['high'])
        return cls(len(config['actions']), discretiser, qcfg['alpha'],
                   config['learning']['gamma'], epsilon_schedule, seed)

    def q_values(self, state):
        return self.table[self.discretiser(state)].copy()

    def greedy_action(self, q_values):
        # Unvisited cells are all zero; breaking ties at random avoids always picking action 0.
        best = np.flatnonzero(q_values == q_values.max())
        if len(best) == 1:
            return int(best[0])
        return int(best[self.rng.integers(len(best))])

    def observe(self, transition):
        cell = self.discretiser(transition.state) + (int(transition.action),)
        target = float(transition.reward)
        if not transition.done:
            target += self.gamma * float(self.table[self.discretiser(transition.next_state)].max())
        td_error = target - self.table[cell]
        self.table[cell] += self.alpha * td_error
        self._episode_losses.append(td_error * td_error)
        self.total_steps += 1

    def state_dict(self):
        state = super().state_dict()
        state['table'] = self.table.copy()
        return state

    def load_state_dict(self, state):
        super().load_state_dict(state)
        if state['table'].shape != self.table.shape:
            raise ValueError('Q-table shape %s does not match the configured %s'
                             % (state['table'].shape, self.table.shape))
        self.table[...] = state['table']

    def policy_state_dict(self):
        return {'algorithm': self.algorithm, 'table': torch.from_numpy(self.table.copy())}

    @classmethod
    def policy_state_from_full(cls, state):
        table = state['table']
        return {'algorithm': state.get('algorithm'),
                'table': torch.from_numpy(np.asarray(table, dtype=np.float64).copy())}

    def load_policy_state_dict(self, state):
        self._check_algorithm(state)
        table = state['table'].numpy() if torch.is_tensor(state['table']) else state['table']
        if table.shape != self.table.shape:
            raise ValueError('Q-table shape %s does not match the configured %s'
                             % (table.shape, self.table.shape))
        self.table[...] = table
