"""EKF-DQN(p) stores what Algorithm 1 says: (s_hat_{k+p|k}, a_k, r, s_hat_{k+1+p|k+1}, done)."""

import pytest

from ekf_dqn_learning.agents import EkfDQNAgent
from ekf_dqn_learning.config import resolve
from ekf_dqn_learning.env import MissionEnv
from ekf_dqn_learning.observation import (TERM_NONE, TERM_TIMEOUT, MissionState, Observation,
                                          PredictedState)
from ekf_dqn_learning.trainer import Trainer

EPISODE_TICKS = 6


class TaggedPredictionEnv(MissionEnv):
    """Every number says which tick and horizon it belongs to: x = 100 k + p, y = -x."""

    def __init__(self):
        super().__init__()
        self.actions_taken = []

    def reset_mission(self, seed):
        self.tick = 0
        return self._observe()

    def advance(self, action):
        self.actions_taken.append(action)
        self.tick += 1
        return self._observe()

    def _observe(self):
        k = self.tick
        done = k == EPISODE_TICKS
        mission = MissionState(tick=k, progress=0.01 * k, done=done,
                               termination=TERM_TIMEOUT if done else TERM_NONE)
        predictions = [PredictedState(horizon=p, x=100.0 * k + p, y=-(100.0 * k + p), yaw=0.0,
                                      v=0.1 * p, omega=0.01 * k) for p in (1, 2, 3)]
        # The measured state is different on purpose: EKF-DQN must not store it.
        return Observation(stamp=0.1 * k, gps_x=-7.0, gps_y=-7.0, odom_v=9.0, imu_omega=9.0,
                           mission=mission, predictions=predictions)


def run_one_episode(tmp_path, algorithm, source, horizon):
    config = resolve({'algorithm': algorithm, 'run': {'episodes': 1, 'plot': False},
                      'features': {'source': source, 'prediction_horizon': horizon,
                                   'normalise': False},
                      'dqn': {'learning_starts': 1000}})
    env = TaggedPredictionEnv()
    trainer = Trainer(config, env, runs_root=str(tmp_path), handle_signals=False)
    trainer.train()
    return trainer.agent, env


@pytest.mark.parametrize('horizon', [1, 2])
def test_replay_holds_consecutive_p_step_predictions(tmp_path, horizon):
    agent, env = run_one_episode(tmp_path, 'ekf_dqn', 'ekf_prediction', horizon)
    assert isinstance(agent, EkfDQNAgent)
    assert len(agent.replay) == EPISODE_TICKS
    for k in range(EPISODE_TICKS):
        state, action, reward, next_state, done = agent.replay.transition(k)
        # s_hat_{k+p|k}: made at tick k for tick k + p
        assert state.tolist() == pytest.approx([100 * k + horizon, -(100 * k + horizon),
                                                0.1 * horizon, 0.01 * k])
        # s_hat_{k+1+p|k+1}: the prediction of the next tick, same horizon (Eq. 12)
        assert next_state.tolist() == pytest.approx(
            [100 * (k + 1) + horizon, -(100 * (k + 1) + horizon), 0.1 * horizon,
             0.01 * (k + 1)])
        assert action == env.actions_taken[k]
        assert reward == pytest.approx(0.01 * (k + 1))  # Eq. 10 progress of tick k+1
        assert done == (k == EPISODE_TICKS - 1)


def test_dqn_stores_the_measured_state(tmp_path):
    agent, _ = run_one_episode(tmp_path, 'dqn', 'measured', 1)
    state, _, _, next_state, _ = agent.replay.transition(0)
    assert state.tolist() == [-7.0, -7.0, 9.0, 9.0] and next_state.tolist() == state.tolist()


def test_timeout_can_bootstrap(tmp_path):
    config = resolve({'algorithm': 'ekf_dqn', 'run': {'episodes': 1, 'plot': False},
                      'features': {'source': 'ekf_prediction'},
                      'learning': {'terminal_on_timeout': False}})
    trainer = Trainer(config, TaggedPredictionEnv(), runs_root=str(tmp_path),
                      handle_signals=False)
    trainer.train()
    assert not any(trainer.agent.replay.transition(k)[4] for k in range(EPISODE_TICKS))
