import pytest

from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.errors import ConfigError, ObservationError
from ekf_dqn_learning.observation import MissionState
from ekf_dqn_learning.reward import RewardFunction


def test_approach_rewards_the_distance_decrease():
    reward = RewardFunction()
    assert reward(MissionState(progress=0.12)) == pytest.approx(0.12)
    assert reward(MissionState(progress=-0.05)) == pytest.approx(-0.05)  # moving away


def test_collision_with_wall_or_person_costs_one():
    reward = RewardFunction()
    assert reward(MissionState(collided=True, progress=0.1)) == -1.0
    assert reward(MissionState(hit_person=True, progress=0.1)) == -1.0
    # A collision ends the episode, so it wins over a target touched in the same tick.
    assert reward(MissionState(collided=True, target_reached=True)) == -1.0


def test_target_reached_gives_plus_one():
    assert RewardFunction()(MissionState(target_reached=True, progress=0.08)) == 1.0
    with_progress = RewardFunction(target_includes_progress=True)
    assert with_progress(MissionState(target_reached=True, progress=0.08)) == pytest.approx(1.08)


def test_full_mission_sums_legs_and_targets():
    # Three legs of 3 m, 2.5 m and 3.5 m walked in 0.1 m steps, then each target.
    reward = RewardFunction()
    total = 0.0
    for leg in (3.0, 2.5, 3.5):
        steps = int(round(leg / 0.1))
        total += sum(reward(MissionState(progress=0.1)) for _ in range(steps - 1))
        total += reward(MissionState(progress=0.1, target_reached=True))
    assert total == pytest.approx(9.0 - 0.3 + 3.0)


def test_from_config():
    reward = RewardFunction.from_config(resolve({'reward': {'collision_penalty': 2,
                                                            'target_bonus': 0.5}}))
    assert reward(MissionState(collided=True)) == -2.0
    assert reward(MissionState(target_reached=True)) == 0.5


def test_proximity_penalty_costs_the_ticks_with_something_inside_its_range():
    reward = RewardFunction(proximity_penalty=0.05, proximity_range=0.35)
    clear, close = (1.0,) * 15 + (0.36,), (1.0,) * 15 + (0.34,)
    assert reward(MissionState(progress=0.1), clear) == pytest.approx(0.1)
    assert reward(MissionState(progress=0.1), close) == pytest.approx(0.05)
    assert reward(MissionState(target_reached=True), close) == pytest.approx(0.95)
    # A collision's penalty stands alone, as in Eq. 10.
    assert reward(MissionState(collided=True), close) == -1.0
    with pytest.raises(ObservationError, match='sonar'):
        reward(MissionState(progress=0.1), None)
    # Off (the default): the sonar is not needed and changes nothing.
    assert RewardFunction()(MissionState(progress=0.1), close) == pytest.approx(0.1)


def test_proximity_penalty_needs_the_sonar_in_the_state():
    with pytest.raises(ConfigError, match='features.sonar'):
        resolve({'reward': {'proximity_penalty': 0.05}})
    with pytest.raises(ConfigError, match='proximity_range'):
        resolve({'reward': {'proximity_range': 0.0}, 'features': {'sonar': True}})
    config = resolve({'reward': {'proximity_penalty': 0.05, 'proximity_range': 0.4},
                      'features': {'sonar': True}})
    reward = RewardFunction.from_config(config)
    assert (reward.proximity_penalty, reward.proximity_range) == (0.05, 0.4)
