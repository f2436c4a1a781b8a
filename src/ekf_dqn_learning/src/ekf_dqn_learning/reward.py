"""The paper's reward, Eq. 10, from what the simulator reports in MissionStatus.

R = -1 on a collision (wall, obstacle or person), +1 when a target is reached, otherwise
dist_{k-1} - dist_k to the active target (MissionStatus.progress). The cases are exclusive
as in Eq. 10; `target_includes_progress` adds the last approach to the +1 instead.
"""

from dataclasses import dataclass


@dataclass
class RewardFunction:
    collision_penalty: float = 1.0
    target_bonus: float = 1.0
    target_includes_progress: bool = False

    @classmethod
    def from_config(cls, config):
        rcfg = config['reward']
        return cls(collision_penalty=rcfg['collision_penalty'],
                   target_bonus=rcfg['target_bonus'],
                   target_includes_progress=rcfg['target_includes_progress'])

    def __call__(self, mission):
        # A collision ends the episode, so it outranks a target touched in the same tick.
        if mission.collided or mission.hit_person:
            return -self.collision_penalty
        if mission.target_reached:
            bonus = self.target_bonus
            return bonus + mission.progress if self.target_includes_progress else bonus
        return float(mission.progress)
