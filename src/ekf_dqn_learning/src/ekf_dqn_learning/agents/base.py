"""The interface every agent implements, so the trainer and the ROS node treat them alike."""

import abc
from dataclasses import dataclass

import numpy as np

from ..seeding import capture_global_rng, restore_global_rng


@dataclass
class Transition:
    """(s, a, r, s', done) with s and s' the feature vectors of consecutive ticks."""

    state: np.ndarray
    action: int
    reward: float
    next_state: np.ndarray
    done: bool


class Agent(abc.ABC):
    """Epsilon-greedy, off-policy value learner over a discrete action set."""

    algorithm = ''

    def __init__(self, num_actions, epsilon_schedule, seed, epsilon_per='episode'):
        self.num_actions = int(num_actions)
        self.epsilon_schedule = epsilon_schedule
        self.epsilon_per = epsilon_per
        self.episode = 0                 # episodes completed; selects epsilon
        self.total_steps = 0
        self.rng = np.random.default_rng(seed)
        self._episode_losses = []

    @property
    def epsilon(self):
        """Exploration rate now: of this episode, or of this training step (epsilon.per)."""
        index = self.total_steps if self.epsilon_per == 'step' else self.episode
        return self.epsilon_schedule.value(index)

    def act(self, state, greedy=False):
        """(action index, q values of `state`); explores with probability epsilon unless greedy."""
        q_values = self.greedy_q_values(state) if greedy else self.q_values(state)
        # Greedy evaluation draws nothing, so it never shifts the training RNG stream.
        if not greedy and self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.num_actions)), q_values
        return self.greedy_action(q_values), q_values

    def greedy_action(self, q_values):
        return int(np.argmax(q_values))

    @abc.abstractmethod
    def q_values(self, state):
        """Q(state, .) as a float numpy array of length num_actions."""

    def greedy_q_values(self, state):
        """Q(state, .) of the greedy policy, when that is not the network that explores."""
        return self.q_values(state)

    @abc.abstractmethod
    def observe(self, transition):
        """Store/learn from one transition; called once per control tick while training."""

    def learn_ahead(self):
        """Called after act() while the environment steps: may make now whatever part of
        the coming observe() does not depend on the transition it brings, so that the two
        overlap. It must leave every result of the run as it would be without it."""

    def end_episode(self):
        """Finish the episode (epsilon decays per episode); returns the episode's mean loss."""
        losses = self._episode_losses
        mean_loss = float(np.mean(losses)) if losses else float('nan')
        self._episode_losses = []
        self.episode += 1
        return mean_loss

    def abort_episode(self):
        """Drop the statistics of an episode that will be replayed after a resume."""
        self._episode_losses = []

    def state_dict(self):
        """Everything needed to continue bit-identically, global RNGs included."""
        return {'algorithm': self.algorithm, 'episode': self.episode,
                'total_steps': self.total_steps, 'rng': self.rng.bit_generator.state,
                'global_rng': capture_global_rng()}

    def policy_state_dict(self):
        """What acting greedily needs and nothing else (no replay, optimiser or RNG state):
        the content of a policy file (ekf_dqn_learning.policy). Tensors and plain values
        only, so the file loads with torch.load(weights_only=True)."""
        raise NotImplementedError

    def load_policy_state_dict(self, state):
        """Take the greedy policy of policy_state_dict(); the agent then only acts."""
        raise NotImplementedError

    @classmethod
    def policy_state_from_full(cls, state):
        """policy_state_dict() of the agent whose state_dict() (a checkpoint's) is `state`."""
        raise NotImplementedError

    def _check_algorithm(self, state):
        if state.get('algorithm') != self.algorithm:
            raise ValueError('the file holds a %r agent, this config builds %r'
                             % (state.get('algorithm'), self.algorithm))

    def load_state_dict(self, state):
        if state.get('algorithm') != self.algorithm:
            raise ValueError('checkpoint holds a %r agent, this run uses %r'
                             % (state.get('algorithm'), self.algorithm))
        self.episode = int(state['episode'])
        self.total_steps = int(state['total_steps'])
        self.rng.bit_generator.state = state['rng']
        restore_global_rng(state['global_rng'])
        self._episode_losses = []
