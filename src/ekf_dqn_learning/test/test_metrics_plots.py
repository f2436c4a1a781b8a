"""Run metrics (moving average, totals, wall-time split) and the learner's score figure."""

import math

import numpy as np
import pytest

from ekf_dqn_learning.metrics import (EpisodeRecord, RunMetrics, WallTimeSplit, json_safe,
                                      moving_average)
from ekf_dqn_learning.plots import plot_scores


def record(i, ret, success):
    return EpisodeRecord(episode=i, steps=100, episode_return=ret, success=success,
                         targets_reached=3 if success else 1, collision=not success,
                         hit_person=False, timeout=False, epsilon=1.0, mean_loss=0.1,
                         mean_q=0.2, sim_s=10.0, wall_s=0.5)


def test_moving_average_is_trailing_over_20():
    values = np.arange(30, dtype=float)
    ma = moving_average(values)
    assert ma[0] == 0.0 and ma[1] == 0.5 and ma[19] == pytest.approx(9.5)
    assert ma[29] == pytest.approx(np.mean(values[10:30]))
    assert moving_average([]).size == 0


def test_run_metrics_summary():
    metrics = RunMetrics([record(i, float(i), i % 4 == 0) for i in range(25)])
    assert metrics.success_rate() == pytest.approx(7 / 25)
    assert metrics.ma20() == pytest.approx(np.mean(range(5, 25)))
    summary = metrics.summary()
    assert summary['episodes'] == 25 and summary['successes'] == 7
    assert summary['collisions'] == 18 and summary['steps_per_s'] == pytest.approx(200.0)
    assert metrics.records[0].steps_per_s == 200.0
    assert json_safe({'a': [float('nan'), 1.0]}) == {'a': [None, 1.0]}
    assert math.isnan(RunMetrics().success_rate())


def test_wall_time_split_shares_and_per_step_costs():
    split = WallTimeSplit()
    split.add(act=0.001, env=0.006, features=0.0, learn=0.003)
    split.add(act=0.001, env=0.002, features=0.0, learn=0.007)
    summary = split.summary()
    assert summary['steps'] == 2
    assert summary['share']['env'] == pytest.approx(0.4)
    assert summary['share']['learn'] == pytest.approx(0.5)
    assert summary['ms_per_step']['act'] == pytest.approx(1.0)
    assert math.isnan(WallTimeSplit().summary()['share']['env'])


def test_plot_scores_writes_a_png(tmp_path):
    returns = list(np.sin(np.arange(60) / 5.0) * 3 + np.arange(60) / 10.0)
    scores = tmp_path / 'scores.png'
    plot_scores(returns, str(scores), title='EKF-DQN')
    assert scores.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    assert [p.name for p in tmp_path.iterdir()] == ['scores.png']
