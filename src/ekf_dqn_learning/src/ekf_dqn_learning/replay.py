"""Experience replay: a ring buffer over preallocated numpy arrays.

Preallocation keeps the per-step cost to a few array writes, and the arrays serialise as
they are, so a checkpoint restores the exact memory and a resumed run samples the same
batches as an uninterrupted one.
"""

import numpy as np


class ReplayBuffer:

    def __init__(self, capacity, state_dim):
        if capacity <= 0:
            raise ValueError('replay capacity must be > 0')
        self.capacity = int(capacity)
        self.state_dim = int(state_dim)
        self.states = np.zeros((self.capacity, self.state_dim), dtype=np.float32)
        self.actions = np.zeros(self.capacity, dtype=np.int64)
        self.rewards = np.zeros(self.capacity, dtype=np.float32)
        self.next_states = np.zeros((self.capacity, self.state_dim), dtype=np.float32)
        self.dones = np.zeros(self.capacity, dtype=np.float32)
        self._next = 0   # slot the next transition goes to
        self._size = 0

    def __len__(self):
        return self._size

    def add(self, state, action, reward, next_state, done):
        """Store one transition, overwriting the oldest once the buffer is full."""
        i = self._next
        self.states[i] = state
        self.actions[i] = action
        self.rewards[i] = reward
        self.next_states[i] = next_state
        self.dones[i] = 1.0 if done else 0.0
        self._next = (i + 1) % self.capacity
        self._size = min(self._size + 1, self.capacity)

    @property
    def next_slot(self):
        """The slot add() writes next (the oldest transition's once the buffer is full)."""
        return self._next

    def sample_indices(self, batch_size, rng, replace=False, size=None):
        """Uniform indices of stored transitions drawn with the caller's numpy Generator;
        `size` (default: the current size) draws for the buffer as it will be after adds."""
        size = self._size if size is None else int(size)
        if size == 0:
            raise ValueError('cannot sample from an empty replay buffer')
        if replace or batch_size > size:
            return rng.integers(0, size, size=batch_size)
        return rng.choice(size, size=batch_size, replace=False)

    def gather(self, indices, out_states, out_actions, out_rewards, out_next, out_dones):
        """Copy the transitions at `indices` into caller-owned arrays (no allocation)."""
        np.take(self.states, indices, axis=0, out=out_states)
        np.take(self.actions, indices, out=out_actions)
        np.take(self.rewards, indices, out=out_rewards)
        np.take(self.next_states, indices, axis=0, out=out_next)
        np.take(self.dones, indices, out=out_dones)

    def transition(self, index):
        """Transition `index` in insertion order (0 = oldest still stored)."""
        if not 0 <= index < self._size:
            raise IndexError(index)
        start = self._next - self._size
        slot = (start + index) % self.capacity
        return (self.states[slot].copy(), int(self.actions[slot]), float(self.rewards[slot]),
                self.next_states[slot].copy(), bool(self.dones[slot]))

    def state_dict(self):
        n = self._size
        return {'capacity': self.capacity, 'state_dim': self.state_dim,
                'next': self._next, 'size': n,
                'states': self.states[:n].copy(),
                'actions': self.actions[:n].copy(), 'rewards': self.rewards[:n].copy(),
                'next_states': self.next_states[:n].copy(), 'dones': self.dones[:n].copy()}

    def load_state_dict(self, state):
        if state['capacity'] != self.capacity or state['state_dim'] != self.state_dim:
            raise ValueError('replay buffer shape %dx%d does not match the stored %dx%d'
                             % (self.capacity, self.state_dim, state['capacity'],
                                state['state_dim']))
        n = int(state['size'])
        # Until the buffer wraps, slots 0..n-1 are the filled ones, so a prefix copy suffices.
        self.states[:n] = state['states'][:n]
        self.actions[:n] = state['actions']
        self.rewards[:n] = state['rewards']
        self.next_states[:n] = state['next_states']
        self.dones[:n] = state['dones']
        self._next = int(state['next'])
        self._size = n
