"""Figures 9-12 and the two report scripts (reproduce_report.py, study_report.py) end to end."""

import importlib.util
import json
import os

import numpy as np
import pytest
import yaml

from ekf_dqn_experiments.paper_plots import (plot_comparison, plot_seed_bands, plot_trajectory,
                                             seed_band)
from test_run_results import WORLD, make_sweep, reward_avg

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
PNG_MAGIC = b'\x89PNG\r\n\x1a\n'


@pytest.fixture
def sweep(tmp_path):
    """A repo-like root with configs, a world, a spec and its run folders; returns the spec."""
    return make_sweep(tmp_path)


# ------------------------------------------------------------------ figures and the CLIs

def _load_script(name):
    path = os.path.join(REPO, 'scripts', name)
    if not os.path.isfile(path):
        pytest.skip('scripts/%s not in this tree' % name)
    spec = importlib.util.spec_from_file_location(name[:-3], path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _is_png(path):
    with open(path, 'rb') as stream:
        data = stream.read()
    return data[:8] == PNG_MAGIC and len(data) > 1000


def test_reproduce_report_writes_everything(sweep, capsys):
    script = _load_script('reproduce_report.py')
    root = os.path.dirname(sweep.path)
    assert script.main([sweep.path, '--root', root, '--resamples', '500']) == 0
    out = sweep.results
    for name in ('fig9_ekf_dqn_p1.png', 'fig10_ma20.png', 'fig11_qlearning.png',
                 'fig12_trajectory.png'):
        assert _is_png(os.path.join(out, name)), name
    text = open(os.path.join(out, 'reproduce.md')).read()
    assert text.startswith('# ')
    assert '`scripts/experiments.py spec.yaml`' in text and '7200 s' in text
    assert '| Cores | 8 |' in text
    assert '![fig10_ma20.png](fig10_ma20.png)' in text
    assert "dashed: the level the paper's Figure 11 levels off at (about 4.5" in text
    assert 'seed 0 (the run with the median reward average, 5.00)' in text
    assert 'greedy episode 1 (successful) of EKF-DQN s_{k+1} seed 0' in text
    assert 'missing' in text   # ekf_dqn_p2 seed 2
    data = json.load(open(os.path.join(out, 'table2.json')))
    assert data['table2']['dqn']['final']['reward_average'] == pytest.approx(
        np.mean(reward_avg('dqn')))
    assert data['comparison']['paper_t_test']['recomputed']['p'] == pytest.approx(0.01024,
                                                                                  abs=1e-5)
    assert data['sweep']['cores'] == 8


def test_reproduce_report_with_missing_groups_and_no_runs(sweep, tmp_path, capsys):
    script = _load_script('reproduce_report.py')
    root = os.path.dirname(sweep.path)
    spec = yaml.safe_load(open(sweep.path))
    spec['groups'] = [g for g in spec['groups'] if g['name'] == 'dqn']
    partial = os.path.join(root, 'partial.yaml')
    with open(partial, 'w') as stream:
        yaml.safe_dump(spec, stream)
    out = str(tmp_path / 'partial_out')
    assert script.main([partial, '--root', root, '--out', out, '--resamples', '200']) == 0
    text = open(os.path.join(out, 'reproduce.md')).read()
    assert 'fig11_qlearning.png: missing (no finished qlearning run)' in text
    assert 'fig9_ekf_dqn_p1.png: missing' in text
    assert 'ekf_dqn_p1: missing (no such group in the spec)' in text
    assert _is_png(os.path.join(out, 'fig10_ma20.png'))
    assert _is_png(os.path.join(out, 'fig12_trajectory.png'))   # falls back to DQN's
    assert not os.path.exists(os.path.join(out, 'fig11_qlearning.png'))
    for folder in os.listdir(sweep.runs_root):
        summary = os.path.join(sweep.runs_root, folder, 'summary.json')
        if os.path.exists(summary):
            os.remove(summary)
    capsys.readouterr()
    assert script.main([sweep.path, '--root', root, '--out', out]) == 1
    assert 'no finished run' in capsys.readouterr().err


def test_study_report_cli(sweep, capsys):
    script = _load_script('study_report.py')
    root = os.path.dirname(sweep.path)
    assert script.main([sweep.path, '--root', root]) == 0
    text = open(os.path.join(sweep.results, 'learning_study_table.md')).read()
    assert text.startswith('# Learning study: spec.yaml') and '| Q-learning |' in text
    # A subset of the groups, e.g. the rows rerun after a change of default.
    out = os.path.join(sweep.results, 'subset.md')
    assert script.main([sweep.path, '--root', root, '--groups', 'dqn', '--out', out]) == 0
    subset = open(out).read()
    assert '| DQN |' in subset and '| Q-learning |' not in subset
    assert script.main([sweep.path, '--root', root, '--groups', 'dqn,nope', '--out', out]) == 2


def test_seed_band_and_trajectory_plot(tmp_path):
    mean, low, high = seed_band([[0.0] * 5, [2.0] * 5, [4.0] * 3], window=2)
    assert list(mean) == [2.0, 2.0, 2.0, 1.0, 1.0]
    assert list(low) == [0.0] * 5 and list(high) == [4.0, 4.0, 4.0, 2.0, 2.0]
    _, low, high = seed_band([[0.0] * 4, [2.0] * 4], window=2, band='std')
    assert list(low) == [0.0] * 4 and list(high) == [2.0] * 4
    bands = tmp_path / 'bands.png'
    plot_seed_bands({'A': [[1.0, 2.0, 3.0], [2.0, 3.0, 4.0]], 'B': []}, str(bands))
    track = yaml.safe_load(open(os.path.join(REPO, 'config', 'worlds', 'track.yaml'))) \
        if os.path.isfile(os.path.join(REPO, 'config', 'worlds', 'track.yaml')) else WORLD
    trajectory = tmp_path / 'trajectory.png'
    plot_trajectory(track, [(-0.5, 0.0), (1.0, 0.5), (3.0, 0.0)], [(-0.4, 0.1)],
                    str(trajectory))
    assert _is_png(str(bands)) and _is_png(str(trajectory))
    assert sorted(p.name for p in tmp_path.iterdir()) == ['bands.png', 'trajectory.png']


def test_comparison_plot_writes_a_png(tmp_path):
    returns = list(np.sin(np.arange(60) / 5.0) * 3 + np.arange(60) / 10.0)
    comparison = tmp_path / 'comparison.png'
    plot_comparison({'DQN': returns, 'EKF-DQN': [r + 1 for r in returns]}, str(comparison))
    assert _is_png(str(comparison))
    assert [p.name for p in tmp_path.iterdir()] == ['comparison.png']
