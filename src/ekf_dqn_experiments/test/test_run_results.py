"""Run folders read into RunResult / MissingRun / GroupResults, from synthetic run folders.

The synthetic sweep (make_sweep, RETURNS, SUCCESSES, GREEDY, WALL) and its expected values
(success_pct, reward_avg) are shared with test_paper_report.py and test_paper_figures.py.
"""

import csv
import json
import os

import numpy as np
import pytest
import yaml

from ekf_dqn_experiments.comparison import comparison_data, comparison_markdown
from ekf_dqn_experiments.run_results import first_episode_at_or_above, load_group_results
from ekf_dqn_experiments.sweep import load_spec
from ekf_dqn_experiments.table2 import table2_markdown

COLUMNS = ('episode', 'steps', 'return', 'success', 'targets_reached', 'collision',
           'hit_person', 'timeout', 'epsilon', 'mean_loss', 'mean_q', 'sim_s', 'wall_s',
           'steps_per_s')
WORLD = {
    'walls': [{'name': 'south', 'center': [3.0, -2.0], 'size': [9.0, 0.1, 1.0]},
              {'name': 'west', 'center': [-1.5, 2.0], 'size': [0.1, 8.0, 1.0]}],
    'obstacles': [{'name': 'cab', 'center': [3.4, 3.0], 'size': [0.6, 0.6, 0.9], 'yaw': 0.4,
                   'color': [90, 110, 140]}],
    'targets': [{'name': 'green', 'center': [3.0, 0.0], 'radius': 0.35, 'color': [0, 190, 0]},
                {'name': 'white', 'center': [5.5, 1.7], 'radius': 0.35,
                 'color': [250, 250, 250]}],
    'people': [{'name': 'man', 'radius': 0.2, 'path': [[5.15, 4.85]]}],
    'start': {'x': -0.5, 'y': 0.0, 'theta': 0.0},
}

# Synthetic training results: group -> seed -> (returns, successes). 40 episodes each.
RETURNS = {
    'qlearning': {0: [1.0] * 40, 1: [2.0] * 20 + [3.0] * 20},
    'dqn': {0: [0.0] * 30 + [10.0] * 10,         # MA20 ends at 5: never >= 7
            1: [2.0, 4.0] * 20,
            2: [5.0] * 40},
    'ekf_dqn_p1': {0: [0.0] * 20 + [10.0] * 20,  # MA20 = (k - 20) / 2: >= 7 at k = 34
                   1: [6.0] * 40,
                   2: [8.0] + [0.0] * 39},       # the first episode alone averages 8
    'ekf_dqn_p2': {0: [3.0] * 40, 1: [7.0] * 40, 2: [9.0] * 40},   # seed 2: unfinished
}
SUCCESSES = {  # successful training episodes out of 40
    'qlearning': {0: 0, 1: 2},
    'dqn': {0: 2, 1: 4, 2: 3},
    'ekf_dqn_p1': {0: 10, 1: 12, 2: 8},
    'ekf_dqn_p2': {0: 6, 1: 9, 2: 20},
}
GREEDY = {'dqn': {0: 0, 1: 5, 2: 10}, 'ekf_dqn_p1': {0: 10, 1: 20, 2: 15},
          'ekf_dqn_p2': {0: 5, 1: 0}}   # greedy successes out of 20; qlearning not evaluated
WALL = {'dqn': 100.0, 'ekf_dqn_p1': 120.0, 'ekf_dqn_p2': 130.0, 'qlearning': 10.0}


def write_csv(path, header, rows):
    with open(path, 'w', newline='') as stream:
        writer = csv.writer(stream)
        writer.writerow(header)
        writer.writerows(rows)


def episode_rows(returns, successes):
    return [[i, 50, repr(r), int(i < successes), 3 if i < successes else 1,
             int(i >= successes), 0, 0, 0.5, 0.1, 0.2, 25.0, 0.5, 100.0]
            for i, r in enumerate(returns)]


def write_run(run_dir, returns, successes, status='completed', greedy=None, wall_s=100.0):
    os.makedirs(run_dir)
    write_csv(os.path.join(run_dir, 'episodes.csv'), COLUMNS, episode_rows(returns, successes))
    summary = {'episodes': len(returns), 'success_rate': successes / len(returns),
               'successes': successes, 'mean_return': float(np.mean(returns)),
               'status': status, 'wall_s': wall_s, 'algorithm': 'x', 'seed': 0}
    with open(os.path.join(run_dir, 'summary.json'), 'w') as stream:
        json.dump(summary, stream)
    with open(os.path.join(run_dir, 'config.yaml'), 'w') as stream:
        stream.write('algorithm: x\n')
    if greedy is None:
        return
    eval_returns = [12.0 if i < greedy else 1.0 for i in range(20)]
    write_csv(os.path.join(run_dir, 'eval_episodes.csv'), COLUMNS,
              episode_rows(eval_returns, greedy))
    with open(os.path.join(run_dir, 'eval_summary.json'), 'w') as stream:
        json.dump({'episodes': 20, 'success_rate': greedy / 20.0,
                   'mean_return': float(np.mean(eval_returns)), 'algorithm': 'x',
                   'greedy': True}, stream)
    rows = []
    for episode in range(2):   # greedy episode 0 is a success when greedy > 0
        for step in range(12):
            x, y = -0.5 + 0.3 * step, 0.1 * step
            rows.append([episode, step, x, y, 0.0, x + 0.05, y - 0.05, 0, step % 5])
    write_csv(os.path.join(run_dir, 'eval_trajectory.csv'),
              ('episode', 'step', 'x', 'y', 'yaw', 'gps_x', 'gps_y', 'next_target', 'action'),
              rows)


def one_group_spec(root, label, seeds):
    """A spec at root/spec.yaml with one group 'a' (algo a, task default) of `seeds`, its
    runs under root/runs (a_seed<N>); returns it loaded."""
    os.makedirs(os.path.join(str(root), 'config', 'learner'))
    with open(os.path.join(str(root), 'config', 'learner', 'a.yaml'), 'w') as stream:
        stream.write('algorithm: x\n')
    os.makedirs(os.path.join(str(root), 'config', 'tasks', 'default'))
    groups = [{'name': 'a', 'label': label, 'algo': 'a', 'task': 'default', 'seeds': seeds}]
    with open(os.path.join(str(root), 'spec.yaml'), 'w') as stream:
        yaml.safe_dump({'runs_root': 'runs', 'results': 'results', 'groups': groups}, stream)
    return load_spec(os.path.join(str(root), 'spec.yaml'), str(root))


def make_sweep(root):
    """Writes a repo-like root (a pathlib.Path): configs, a world, a spec, its run folders.

    Returns the loaded spec; the `sweep` fixtures of the report and figure tests call it.
    """
    for algo in ('qlearning', 'dqn', 'ekf_dqn_p1', 'ekf_dqn_p2'):
        os.makedirs(root / 'config' / 'learner', exist_ok=True)
        (root / 'config' / 'learner' / ('%s.yaml' % algo)).write_text('algorithm: x\n')
    os.makedirs(root / 'config' / 'tasks' / 'default')
    os.makedirs(root / 'config' / 'worlds')
    (root / 'config' / 'worlds' / 'track.yaml').write_text(yaml.safe_dump(WORLD))
    labels = {'qlearning': 'Q-learning', 'dqn': 'DQN', 'ekf_dqn_p1': 'EKF-DQN s_{k+1}',
              'ekf_dqn_p2': 'EKF-DQN s_{k+2}'}
    spec = {'runs_root': 'runs', 'results': 'results', 'eval_episodes': 20,
            'description': 'synthetic', 'groups': [
                {'name': name, 'label': labels[name], 'algo': name, 'task': 'default',
                 'seeds': sorted(RETURNS[name]), 'change': 'change of %s' % name}
                for name in RETURNS]}
    (root / 'spec.yaml').write_text(yaml.safe_dump(spec))
    for name, per_seed in RETURNS.items():
        for seed, returns in per_seed.items():
            status = 'running' if (name, seed) == ('ekf_dqn_p2', 2) else 'completed'
            write_run(str(root / 'runs' / ('%s_seed%d' % (name, seed))), returns,
                      SUCCESSES[name][seed], status, GREEDY.get(name, {}).get(seed),
                      WALL[name] + seed)
    with open(root / 'runs' / 'sweep.json', 'w') as stream:
        json.dump({'command': 'scripts/experiments.py spec.yaml', 'started': '2024-01-01T00:00',
                   'finished': '2024-01-01T02:00', 'wall_s': 7200.0, 'jobs': 11,
                   'cores': 8}, stream)
    return load_spec(str(root / 'spec.yaml'), str(root))


@pytest.fixture
def sweep(tmp_path):
    """A repo-like root with configs, a world, a spec and its run folders; returns the spec."""
    return make_sweep(tmp_path)


def success_pct(name):
    return [100.0 * SUCCESSES[name][s] / 40.0 for s in sorted(RETURNS[name])
            if (name, s) != ('ekf_dqn_p2', 2)]


def reward_avg(name):
    return [float(np.mean(RETURNS[name][s])) for s in sorted(RETURNS[name])
            if (name, s) != ('ekf_dqn_p2', 2)]


# ------------------------------------------------------------------ run folders

def test_first_episode_ma20_reaching_7():
    assert first_episode_at_or_above([0.0] * 20 + [10.0] * 20) == 34
    assert first_episode_at_or_above([0.0] * 30 + [10.0] * 10) is None
    # Only full 20-episode windows count: one lucky early episode does not pass the bar.
    assert first_episode_at_or_above([100.0] + [0.0] * 39) is None
    assert first_episode_at_or_above([6.9] * 50) is None
    assert first_episode_at_or_above([7.0] * 3) is None
    assert first_episode_at_or_above([7.0] * 20) == 20


def test_load_group_results_values_and_unfinished_run(sweep):
    p1 = load_group_results(sweep, 'ekf_dqn_p1')
    assert [r.seed for r in p1.runs] == [0, 1, 2] and not p1.missing
    run0 = p1.runs[0]
    assert run0.episodes == 40 and run0.success_rate == pytest.approx(25.0)
    assert run0.reward_average == pytest.approx(5.0)
    assert run0.final_ma20 == pytest.approx(10.0) and run0.best_return == 10.0
    assert run0.first_ma20_episode == 34
    assert run0.greedy_success_rate == pytest.approx(50.0)
    assert run0.greedy_mean_return == pytest.approx((10 * 12.0 + 10 * 1.0) / 20)
    assert run0.wall_s == 120.0
    assert [r.first_ma20_episode for r in p1.runs] == [34, None, None]
    p2 = load_group_results(sweep, 'ekf_dqn_p2')
    assert [r.seed for r in p2.runs] == [0, 1]
    assert [(m.seed, m.reason) for m in p2.missing] == [(2, 'not finished (status running)')]
    q = load_group_results(sweep, 'qlearning')
    assert q.runs[0].greedy_success_rate is None and q.runs[0].greedy_mean_return is None


def test_missing_folder_and_broken_summary_are_reported(sweep):
    os.remove(os.path.join(sweep.runs_root, 'dqn_seed1', 'summary.json'))
    os.rename(os.path.join(sweep.runs_root, 'dqn_seed2'),
              os.path.join(sweep.runs_root, 'moved'))
    dqn = load_group_results(sweep, 'dqn')
    assert [r.seed for r in dqn.runs] == [0]
    assert [(m.seed, m.reason) for m in dqn.missing] == [
        (1, 'not finished (no readable summary.json)'), (2, 'no run folder')]
    text = table2_markdown(sweep)
    assert 'dqn: seed 1 missing (not finished (no readable summary.json))' in text
    assert 'dqn: seed 2 missing (no run folder)' in text
    comparison = comparison_data(sweep, n_resamples=200)
    skipped = [t for t in comparison['tests'] if t['treatment'] == 'ekf_dqn_p1']
    assert all('skipped' in t for t in skipped)     # one DQN run: no t-test, no crash
    assert 'needs >= 2 finished runs' in comparison_markdown(sweep, n_resamples=200)
