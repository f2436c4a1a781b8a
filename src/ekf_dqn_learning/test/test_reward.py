import pytest

from ekf_dqn_learning.config import resolve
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
