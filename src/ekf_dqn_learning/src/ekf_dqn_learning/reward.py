"""The paper's reward, Eq. 10, from what the simulator reports in MissionStatus.

R = -1 on a collision (wall, obstacle or person), +1 when a target is reached, otherwise
dist_{k-1} - dist_k to the active target (MissionStatus.progress). The cases are exclusive
as in Eq. 10; `target_includes_progress` adds the last approach to the +1 instead.
An option, off by default: `proximity_penalty` per tick that ends with anything nearer to a
sonar than `proximity_range`, so that a policy learns to keep room around what it passes
(the safety node holds a robot that passes people closer than its protective distance).
"""

from dataclasses import dataclass

from .errors import ObservationError


@dataclass
class RewardFunction:
    collision_penalty: float = 1.0
    target_bonus: float = 1.0
    target_includes_progress: bool = False
    proximity_penalty: float = 0.0
    proximity_range: float = 0.35

    @classmethod
    def from_config(cls, config):
        rcfg = config['reward']
        return cls(collision_penalty=rcfg['collision_penalty'],
                   target_bonus=rcfg['target_bonus'],
                   target_includes_progress=rcfg['target_includes_progress'],
                   proximity_penalty=rcfg['proximity_penalty'],
                   proximity_range=rcfg['proximity_range'])

    def __call__(self, mission, sonar_ranges=None):
        # A collision ends the episode, so it outranks a target touched in the same tick.
        if mission.collided or mission.hit_person:
            return -self.collision_penalty
        if mission.target_reached:
            bonus = self.target_bonus
            reward = bonus + mission.progress if self.target_includes_progress else bonus
        else:
            reward = float(mission.progress)
        if self.proximity_penalty > 0.0:
            if sonar_ranges is None or len(sonar_ranges) == 0:
                raise ObservationError('reward.proximity_penalty needs the sonar ranges of '
                                       'the tick (features.sonar: true)')
            if min(sonar_ranges) < self.proximity_range:
                reward -= self.proximity_penalty
        return reward
