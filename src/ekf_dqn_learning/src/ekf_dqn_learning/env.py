"""The environment interface the trainer drives: reset(seed) -> obs; step(a) -> obs, r, done, info.

The ROS node implements MissionEnv over the lockstep simulator (reset via sim/reset; advance
by publishing nav/cmd_vel stamped t_k and collecting tick k+1 by its manifest); the tests
implement it over a small numpy world. Reward and termination then come from the same code
for both: Eq. 10 on MissionStatus.
"""

import abc

from .observation import TERM_COLLISION, TERM_PERSON, TERM_SUCCESS, TERM_TIMEOUT
from .reward import RewardFunction


class Env(abc.ABC):

    @abc.abstractmethod
    def reset(self, seed):
        """Start an episode whose randomness derives from `seed`; returns the tick-0 Observation."""

    @abc.abstractmethod
    def step(self, action):
        """Apply action index `action` for one control tick; returns (obs, reward, done, info)."""

    def start_step(self, action):
        """step() in two halves: this one sends `action`, finish_step() returns what step()
        returns. In between the caller may compute what does not depend on the outcome
        while the environment steps (an environment over ROS steps in other processes)."""
        self._started_action = action

    def finish_step(self):
        return self.step(self._started_action)


class MissionEnv(Env):
    """Env whose reward and `done` are derived from Observation.mission (MissionStatus)."""

    def __init__(self, reward_fn=None):
        self.reward_fn = reward_fn or RewardFunction()

    @abc.abstractmethod
    def reset_mission(self, seed):
        """Reset the world; returns the tick-0 Observation."""

    @abc.abstractmethod
    def advance(self, action):
        """Apply the action for one tick; returns the next tick's Observation."""

    def reset(self, seed, world_file=None):
        """`world_file`: the world the episode runs in (None: the current one)."""
        if world_file is None:
            return self.reset_mission(seed)
        return self.reset_mission(seed, world_file=world_file)

    def start_advance(self, action):
        """advance() in two halves (see Env.start_step): by default all of it happens in
        finish_advance()."""
        self._started_action = action

    def finish_advance(self):
        return self.advance(self._started_action)

    def step(self, action):
        self.start_step(action)
        return self.finish_step()

    def start_step(self, action):
        self.start_advance(action)

    def finish_step(self):
        obs = self.finish_advance()
        mission = obs.mission
        info = {
            'termination': mission.termination,
            'termination_reason': mission.termination_reason,
            'success': mission.termination == TERM_SUCCESS,
            'collision': mission.termination == TERM_COLLISION,
            'hit_person': mission.termination == TERM_PERSON,
            'timeout': mission.termination == TERM_TIMEOUT,
            'targets_reached': mission.targets_reached,
            'safety_braked': obs.safety_braked,
            'min_person_separation': mission.min_person_separation,
            'contact_speed': mission.contact_speed,
            'robot_caused_contact': mission.robot_caused_contact,
        }
        return obs, self.reward_fn(mission, obs.sonar_ranges), bool(mission.done), info
