"""Per-episode records and the paper's run metrics (Section 6: return, MA20, success rate)."""

import math
from dataclasses import asdict, dataclass, fields

import numpy as np

MOVING_AVERAGE_WINDOW = 20


@dataclass
class EpisodeRecord:
    """One row of episodes.csv (and one ekf_dqn_msgs/EpisodeSummary)."""

    episode: int
    steps: int
    episode_return: float
    success: bool
    targets_reached: int
    collision: bool       # ended on a wall or obstacle
    hit_person: bool      # ended on a person
    timeout: bool
    epsilon: float
    mean_loss: float      # NaN when no update was made
    mean_q: float         # mean over the steps of max_a Q(s, a)
    sim_s: float
    wall_s: float
    safety_braked_ticks: int = 0  # ticks whose command the safety node replaced by zero
    # Ground truth from the simulator's last status of the episode (MissionStatus):
    robot_caused_contact: bool = False  # ended on a person the robot drove into
    contact_speed: float = 0.0          # m/s toward the person at that contact
    min_person_separation: float = -1.0  # m, closest base-to-person gap; -1: no people

    @property
    def steps_per_s(self):
        return self.steps / self.wall_s if self.wall_s > 0 else float('nan')

    def to_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, data):
        names = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in names})


def moving_average(values, window=MOVING_AVERAGE_WINDOW):
    """Trailing mean over the last `window` values (fewer at the start, as in Figure 9)."""
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        return values
    cumulative = np.cumsum(np.insert(values, 0, 0.0))
    ends = np.arange(1, values.size + 1)
    starts = np.maximum(ends - window, 0)
    return (cumulative[ends] - cumulative[starts]) / (ends - starts)


class RunMetrics:
    """Running totals over the episodes of one run."""

    def __init__(self, records=()):
        self.records = list(records)

    def add(self, record):
        self.records.append(record)

    def __len__(self):
        return len(self.records)

    def returns(self):
        return [r.episode_return for r in self.records]

    def ma20(self):
        ma = moving_average(self.returns())
        return float(ma[-1]) if ma.size else float('nan')

    def success_rate(self):
        if not self.records:
            return float('nan')
        return sum(r.success for r in self.records) / float(len(self.records))

    def summary(self):
        returns = self.returns()
        total_wall = sum(r.wall_s for r in self.records)
        total_steps = sum(r.steps for r in self.records)
        return {
            'episodes': len(self.records),
            'success_rate': self.success_rate(),
            'successes': int(sum(r.success for r in self.records)),
            'mean_return': float(np.mean(returns)) if returns else float('nan'),
            'best_return': float(np.max(returns)) if returns else float('nan'),
            'final_return_ma20': self.ma20(),
            'collisions': int(sum(r.collision for r in self.records)),
            'person_hits': int(sum(r.hit_person for r in self.records)),
            'timeouts': int(sum(r.timeout for r in self.records)),
            'safety_braked_episodes': int(sum(r.safety_braked_ticks > 0 for r in self.records)),
            'safety_braked_ticks': int(sum(r.safety_braked_ticks for r in self.records)),
            'total_steps': int(total_steps),
            'sim_s': float(sum(r.sim_s for r in self.records)),
            'wall_s': float(total_wall),
            'steps_per_s': total_steps / total_wall if total_wall > 0 else float('nan'),
        }


class WallTimeSplit:
    """Wall seconds per training step, split by who spent them.

    act: the greedy forward pass; env: waiting for the environment (for the ROS stack:
    transport + simulator + EKF); features: building the state vector; learn: replay write
    and network updates.
    """

    PARTS = ('act', 'env', 'features', 'learn')

    def __init__(self):
        self.seconds = dict.fromkeys(self.PARTS, 0.0)
        self.steps = 0

    def add(self, **seconds):
        for part, value in seconds.items():
            self.seconds[part] += value
        self.steps += 1

    def summary(self):
        total = sum(self.seconds.values())
        return {
            'steps': self.steps,
            'seconds': dict(self.seconds),
            'share': {p: (v / total if total > 0 else float('nan'))
                      for p, v in self.seconds.items()},
            'ms_per_step': {p: (1e3 * v / self.steps if self.steps else float('nan'))
                            for p, v in self.seconds.items()},
        }


def json_safe(value):
    """NaN/inf are not JSON; write them as null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value
