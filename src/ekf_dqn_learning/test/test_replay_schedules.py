import numpy as np
import pytest

from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.replay import ReplayBuffer
from ekf_dqn_learning.schedules import (ExponentialSchedule, LinearSchedule,
                                        epsilon_schedule_from_config)


def fill(buffer, n, start=0):
    for i in range(start, start + n):
        buffer.add(np.full(2, i, np.float32), i % 3, float(i), np.full(2, i + 1, np.float32),
                   i % 5 == 0)


def test_ring_buffer_keeps_the_newest_capacity_transitions():
    buffer = ReplayBuffer(capacity=5, state_dim=2)
    fill(buffer, 3)
    assert len(buffer) == 3 and buffer.transition(0)[2] == 0.0
    fill(buffer, 6, start=3)
    assert len(buffer) == 5
    rewards = [buffer.transition(i)[2] for i in range(5)]
    assert rewards == [4.0, 5.0, 6.0, 7.0, 8.0]
    state, action, reward, next_state, done = buffer.transition(1)
    assert state.tolist() == [5, 5] and action == 2 and next_state.tolist() == [6, 6] and done
    with pytest.raises(IndexError):
        buffer.transition(5)


def test_sampling_is_seeded_unique_and_only_from_stored_slots():
    buffer = ReplayBuffer(capacity=100, state_dim=2)
    fill(buffer, 30)
    a = buffer.sample_indices(16, np.random.default_rng(3))
    b = buffer.sample_indices(16, np.random.default_rng(3))
    np.testing.assert_array_equal(a, b)
    assert len(set(a.tolist())) == 16 and a.max() < 30
    with_replacement = buffer.sample_indices(64, np.random.default_rng(0), replace=True)
    assert with_replacement.max() < 30 and len(with_replacement) == 64
    # More than stored: falls back to drawing with replacement rather than failing.
    assert len(buffer.sample_indices(50, np.random.default_rng(0))) == 50


def test_gather_fills_caller_arrays():
    buffer = ReplayBuffer(capacity=10, state_dim=2)
    fill(buffer, 10)
    out = (np.zeros((3, 2), np.float32), np.zeros(3, np.int64), np.zeros(3, np.float32),
           np.zeros((3, 2), np.float32), np.zeros(3, np.float32))
    buffer.gather(np.array([0, 5, 9]), *out)
    assert out[0][:, 0].tolist() == [0, 5, 9] and out[1].tolist() == [0, 2, 0]
    assert out[2].tolist() == [0, 5, 9] and out[3][:, 0].tolist() == [1, 6, 10]
    assert out[4].tolist() == [1, 1, 0]


def test_state_dict_round_trip_continues_identically():
    buffer = ReplayBuffer(capacity=8, state_dim=2)
    fill(buffer, 11)
    copy = ReplayBuffer(capacity=8, state_dim=2)
    copy.load_state_dict(buffer.state_dict())
    fill(buffer, 3, start=20)
    fill(copy, 3, start=20)
    for i in range(8):
        assert buffer.transition(i)[2] == copy.transition(i)[2]
    with pytest.raises(ValueError, match='does not match'):
        ReplayBuffer(capacity=9, state_dim=2).load_state_dict(buffer.state_dict())


def test_empty_buffer_cannot_be_sampled():
    with pytest.raises(ValueError):
        ReplayBuffer(4, 2).sample_indices(1, np.random.default_rng(0))


def test_exponential_epsilon_decays_per_episode_to_the_floor():
    schedule = ExponentialSchedule(start=1.0, decay=0.995, minimum=0.01)
    assert schedule.value(0) == 1.0
    assert schedule.value(1) == pytest.approx(0.995)
    assert schedule.value(150) == pytest.approx(0.995 ** 150)
    assert schedule.value(10000) == 0.01


def test_linear_epsilon_and_config_choice():
    schedule = LinearSchedule(start=1.0, minimum=0.1, episodes=10)
    assert [round(schedule.value(e), 6) for e in (0, 5, 10, 20)] == [1.0, 0.55, 0.1, 0.1]
    config = resolve({'epsilon': {'kind': 'linear', 'linear_episodes': 10, 'minimum': 0.1}})
    assert epsilon_schedule_from_config(config).value(5) == pytest.approx(0.55)
    assert isinstance(epsilon_schedule_from_config(resolve({})), ExponentialSchedule)
