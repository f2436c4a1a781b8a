"""Reads a sweep's run folders into per-run results for the reports and figures.
A sweep (sweep.py) leaves one folder per (group, seed); this module turns each finished
one (summary.json status 'completed') into a RunResult (Table 2's training metrics, the first
episode with MA20 >= MA20_THRESHOLD, the greedy evaluation), each other one into a MissingRun
saying why it does not count, and collects them per spec group (GroupResults); it also names
the groups the reports compare (TABLE2_GROUPS, BASELINE, TREATMENTS, COMPARISONS). Units:
success rates in % (0..100), returns in the reward's units, episodes 1-based. ROS-free.
"""

import csv
import math
import os
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from ekf_dqn_learning.metrics import MOVING_AVERAGE_WINDOW, moving_average

from .sweep import Group, read_json

MA20_THRESHOLD = 7.0
# The paper's three columns, then EKF-DQN(0) (not in the paper).
TABLE2_GROUPS = ('dqn', 'ekf_dqn_p1', 'ekf_dqn_p2', 'ekf_dqn_p0')
BASELINE = 'dqn'
TREATMENTS = ('ekf_dqn_p1', 'ekf_dqn_p2')
# (treatment, baseline) pairs the report tests: the paper's EKF-DQN vs DQN, then what the
# predictions add over the filter alone (EKF-DQN(p) vs EKF-DQN(0)) and the filter over DQN.
COMPARISONS = (('ekf_dqn_p1', 'dqn'), ('ekf_dqn_p2', 'dqn'), ('ekf_dqn_p0', 'dqn'),
               ('ekf_dqn_p1', 'ekf_dqn_p0'), ('ekf_dqn_p2', 'ekf_dqn_p0'))


@dataclass
class RunResult:
    """One finished run: its training metrics (Table 2's) and its greedy evaluation."""

    group: str
    seed: int
    run_dir: str
    episodes: int
    success_rate: float                   # % of training episodes that were successes
    reward_average: float                 # mean return over all training episodes
    final_ma20: float                     # MA20 of the return after the last episode
    best_return: float
    first_ma20_episode: Optional[int]     # first episode (1-based) with MA20 >= threshold
    greedy_success_rate: Optional[float]  # % (epsilon = 0 evaluation), None: not evaluated
    greedy_mean_return: Optional[float]
    greedy_episodes: Optional[int]
    wall_s: float                         # learner wall seconds of the training episodes
    returns: List[float] = field(default_factory=list, repr=False)

    def to_dict(self):
        return {k: v for k, v in self.__dict__.items() if k != 'returns'}


@dataclass
class MissingRun:
    group: str
    seed: int
    run_dir: str
    reason: str

    def to_dict(self):
        return dict(self.__dict__)


@dataclass
class GroupResults:
    group: Group
    runs: List[RunResult]        # finished runs, in the spec's seed order
    missing: List[MissingRun]

    @property
    def name(self):
        return self.group.name

    @property
    def label(self):
        return self.group.label

    def values(self, attribute):
        """The finished runs' `attribute`, None values left out."""
        return [getattr(r, attribute) for r in self.runs if getattr(r, attribute) is not None]

    def run_for_seed(self, seed):
        for run in self.runs:
            if run.seed == seed:
                return run
        return None

    def missing_for_seed(self, seed):
        for run in self.missing:
            if run.seed == seed:
                return run
        return None


def read_csv_rows(path):
    """A CSV as a list of dicts, [] when the file is missing."""
    try:
        with open(path, newline='') as stream:
            return list(csv.DictReader(stream))
    except FileNotFoundError:
        return []


def first_episode_at_or_above(returns, threshold=MA20_THRESHOLD, window=MOVING_AVERAGE_WINDOW):
    """First episode (1-based) whose trailing `window`-episode average is >= threshold, else None.

    Only full windows count (episode >= window): the shorter averages of Figure 9's first
    episodes would let one lucky early episode pass the bar.
    """
    ma = moving_average(returns, window)
    hits = np.nonzero(ma[window - 1:] >= threshold)[0]
    return int(hits[0]) + window if hits.size else None


def float_or_nan(value):
    """float(value), NaN when it is not a number (e.g. an empty CSV cell)."""
    try:
        return float(value)
    except (TypeError, ValueError):
        return float('nan')


def _opt_float(value):
    if value is None:
        return None
    value = float_or_nan(value)
    return value if math.isfinite(value) else None


def load_run(group_name, seed, run_dir, threshold=MA20_THRESHOLD):
    """RunResult of a finished run folder, or MissingRun saying why it does not count."""
    def missing(reason):
        return MissingRun(group_name, seed, run_dir, reason)

    if not os.path.isdir(run_dir):
        return missing('no run folder')
    summary = read_json(os.path.join(run_dir, 'summary.json'))
    if summary is None:
        return missing('not finished (no readable summary.json)')
    if summary.get('status') != 'completed':
        return missing('not finished (status %s)' % summary.get('status'))
    rows = read_csv_rows(os.path.join(run_dir, 'episodes.csv'))
    if not rows:
        return missing('completed but episodes.csv is missing or empty')
    returns = [float_or_nan(row['return']) for row in rows]
    successes = [float_or_nan(row['success']) for row in rows]
    wall = summary.get('wall_s')
    if wall is None:
        wall = sum(float_or_nan(row.get('wall_s')) for row in rows)
    evaluation = read_json(os.path.join(run_dir, 'eval_summary.json'))
    greedy_rate = greedy_return = greedy_episodes = None
    if evaluation is not None and evaluation.get('episodes'):
        rate = _opt_float(evaluation.get('success_rate'))
        greedy_rate = None if rate is None else 100.0 * rate
        greedy_return = _opt_float(evaluation.get('mean_return'))
        greedy_episodes = int(evaluation['episodes'])
    return RunResult(
        group=group_name, seed=seed, run_dir=run_dir, episodes=len(rows),
        success_rate=100.0 * float(np.mean(successes)),
        reward_average=float(np.mean(returns)),
        final_ma20=float(moving_average(returns)[-1]), best_return=float(np.max(returns)),
        first_ma20_episode=first_episode_at_or_above(returns, threshold),
        greedy_success_rate=greedy_rate, greedy_mean_return=greedy_return,
        greedy_episodes=greedy_episodes, wall_s=float(wall), returns=returns)


def load_group_results(spec, group, threshold=MA20_THRESHOLD):
    """GroupResults of `group` (a Group or its name): finished runs and the missing ones."""
    if not isinstance(group, Group):
        group = spec.group(group)
    runs, missing = [], []
    for job in spec.jobs([group.name]):
        result = load_run(group.name, job.seed, job.run_dir, threshold)
        (runs if isinstance(result, RunResult) else missing).append(result)
    return GroupResults(group, runs, missing)


def load_results(spec, names, threshold=MA20_THRESHOLD):
    """{name: GroupResults or None (no such group in the spec)}."""
    names_in_spec = {g.name for g in spec.groups}
    return {name: (load_group_results(spec, name, threshold) if name in names_in_spec else None)
            for name in names}


def finished_run_count(spec):
    return sum(len(load_group_results(spec, g).runs) for g in spec.groups)
