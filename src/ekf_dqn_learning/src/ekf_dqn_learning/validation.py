"""Greedy validation during training, and which network a run hands on.

The final network of a DQN run is one sample of a policy that still moves: on the report
seeds its greedy success ranged from 50 % to 100 % between seeds whose training curves look
alike. So every `validation.every` episodes from `validation.start` (and after the last
episode) the trainer drives `validation.episodes` greedy episodes, the same ones every round,
from a seed stream of their own (disjoint from training and from the final greedy evaluation,
which reports on other episodes). The network of the best round is the run's selected policy
(checkpoints/selected.pt). The rule, fixed before any result: most successes, then the higher
mean return, then the later round.

A round learns nothing and puts the agent's and the global random streams back as they were
(greedy Q-learning draws to break ties), so training is the same episode for episode with
validation on or off. A run shorter than `validation.start` has no round and hands on its
final network. A resume that extends run.episodes keeps the round after the old last episode
(an uninterrupted longer run has none there): its training is still the same.
"""

import csv
import os
from dataclasses import asdict, dataclass

import numpy as np

# Separates validation episodes' reset seeds from training and evaluation ones
# (seeding.episode_seed), whatever the run's seed: a hash, not an affine stream.
_VALIDATION_SALT = 0x76616c6964


def validation_seed(run_seed, index):
    """Reset seed of validation episode `index` (uint32), the same in every round."""
    return int(np.random.SeedSequence([run_seed, index, _VALIDATION_SALT]).generate_state(1)[0])


class ValidationSchedule:

    def __init__(self, every=0, start=0, episodes=10):
        self.every = int(every)
        self.start = int(start)
        self.episodes = int(episodes)

    @classmethod
    def from_config(cls, config):
        section = config['validation']
        return cls(section['every'], section['start'], section['episodes'])

    @property
    def enabled(self):
        return self.every > 0 and self.episodes > 0

    def due(self, episodes_done, total):
        """Whether a round follows the episode that brought the run to `episodes_done`."""
        if not self.enabled or episodes_done < max(self.start, 1):
            return False
        return (episodes_done - self.start) % self.every == 0 or episodes_done == total


VALIDATION_COLUMNS = ('episodes_done', 'episodes', 'successes', 'mean_return',
                      'mean_targets_reached', 'selected')


@dataclass
class ValidationRound:
    episodes_done: int      # training episodes behind the network that was validated
    episodes: int
    successes: int
    mean_return: float
    mean_targets_reached: float

    @classmethod
    def from_records(cls, episodes_done, records):
        n = len(records)
        return cls(episodes_done=episodes_done, episodes=n,
                   successes=sum(int(r.success) for r in records),
                   mean_return=float(sum(r.episode_return for r in records) / n),
                   mean_targets_reached=float(sum(r.targets_reached for r in records) / n))

    def to_dict(self):
        return asdict(self)

    def key(self):
        return (self.successes, self.mean_return, self.episodes_done)


def selected_round(rounds):
    """The round whose network the run hands on (None before the first round)."""
    return max(rounds, key=ValidationRound.key) if rounds else None


def write_validation_csv(path, rounds):
    """validation.csv: one row per round, `selected` 1 on the round selected_round() picks."""
    best = selected_round(rounds)
    tmp = path + '.tmp'
    with open(tmp, 'w', newline='') as stream:
        writer = csv.writer(stream)
        writer.writerow(VALIDATION_COLUMNS)
        for r in rounds:
            writer.writerow([r.episodes_done, r.episodes, r.successes, repr(r.mean_return),
                             repr(r.mean_targets_reached), int(r is best)])
    os.replace(tmp, path)
