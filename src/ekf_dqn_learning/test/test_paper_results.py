"""Table 2 / comparison / study reports and Figures 9-12 from synthetic run folders."""

import csv
import importlib.util
import json
import math
import os

import numpy as np
import pytest
import yaml
from scipy import stats as scipy_stats

from ekf_dqn_learning.experiments import load_spec
from ekf_dqn_learning.paper_results import (comparison_data, comparison_markdown,
                                            first_episode_at_or_above, load_group_results,
                                            study_markdown, table2_data, table2_markdown)
from ekf_dqn_learning.plots import plot_seed_bands, plot_trajectory, seed_band
from ekf_dqn_learning.stats import (PAPER_P, PAPER_T, PAPER_TABLE2, bootstrap_ci,
                                    bootstrap_diff_ci, paper_t_test, paper_t_test_candidates)

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
COLUMNS = ('episode', 'steps', 'return', 'success', 'targets_reached', 'collision',
           'hit_person', 'timeout', 'epsilon', 'mean_loss', 'mean_q', 'sim_s', 'wall_s',
           'steps_per_s')
PNG_MAGIC = b'\x89PNG\r\n\x1a\n'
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


@pytest.fixture
def sweep(tmp_path):
    """A repo-like root with configs, a world, a spec and its run folders; returns the spec."""
    root = tmp_path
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


def success_pct(name):
    return [100.0 * SUCCESSES[name][s] / 40.0 for s in sorted(RETURNS[name])
            if (name, s) != ('ekf_dqn_p2', 2)]


def reward_avg(name):
    return [float(np.mean(RETURNS[name][s])) for s in sorted(RETURNS[name])
            if (name, s) != ('ekf_dqn_p2', 2)]


# ------------------------------------------------------------------ the paper's t-test

def test_paper_t_test_is_student_two_sided_on_reward_dqn_vs_p1():
    result = paper_t_test()
    # The printed table (two decimals) gives -3.3395; the paper's -3.345 is within the
    # table's rounding (next test). p = 0.0102 is reproduced to the printed digits.
    assert result.t == pytest.approx(-3.3395, abs=1e-4)
    assert abs(result.t - PAPER_T) < 0.006
    assert result.p == pytest.approx(PAPER_P, abs=1e-4)
    assert result.dof == 8 and result.equal_var and result.alternative == 'two-sided'
    reference = scipy_stats.ttest_ind(PAPER_TABLE2['dqn']['reward'],
                                      PAPER_TABLE2['ekf_dqn_p1']['reward'], equal_var=True)
    assert result.t == pytest.approx(reference.statistic) and result.p == pytest.approx(
        reference.pvalue)


def test_paper_t_within_table_rounding():
    dqn = list(PAPER_TABLE2['dqn']['reward'])
    p1 = list(PAPER_TABLE2['ekf_dqn_p1']['reward'])
    dqn[4], p1[1] = 4.767, 6.586     # print as 4.77 and 6.59, like Table 2
    assert ['%.2f' % v for v in dqn] == ['%.2f' % v for v in PAPER_TABLE2['dqn']['reward']]
    assert ['%.2f' % v for v in p1] == ['%.2f' % v for v in PAPER_TABLE2['ekf_dqn_p1']['reward']]
    result = scipy_stats.ttest_ind(dqn, p1, equal_var=True)
    assert result.statistic == pytest.approx(-3.345, abs=1e-3)
    assert result.pvalue == pytest.approx(0.0102, abs=1e-4)


def test_paper_t_test_is_the_closest_candidate_and_not_on_success():
    candidates = paper_t_test_candidates()
    assert len(candidates) == 3 * 2 * 3 * 3
    best = candidates[0]
    assert (best['a'], best['b'], best['metric'], best['test'], best['alternative']) == (
        'dqn', 'ekf_dqn_p1', 'reward', 'student', 'two-sided')
    assert candidates[1]['distance'] > 2 * best['distance']
    on_success = [c for c in candidates if (c['a'], c['b'], c['metric'], c['test'],
                                            c['alternative']) == ('dqn', 'ekf_dqn_p1',
                                                                  'success', 'student',
                                                                  'two-sided')][0]
    assert on_success['t'] == pytest.approx(-4.2371, abs=1e-4)


def test_paper_table2_finals():
    for name, entry in PAPER_TABLE2.items():
        assert len(entry['reward']) == len(entry['success']) == 5
        assert np.mean(entry['reward']) == pytest.approx(entry['reward_final'], abs=0.005)
    assert np.mean(PAPER_TABLE2['dqn']['success']) == pytest.approx(8.40, abs=0.005)


# ------------------------------------------------------------------ bootstrap

def test_bootstrap_ci_deterministic_and_brackets_mean():
    values = [4.18, 3.89, 4.35, 3.88, 4.77]
    first = bootstrap_ci(values, n_resamples=5000, seed=3)
    assert first == bootstrap_ci(values, n_resamples=5000, seed=3)
    spread = list(np.random.default_rng(1).normal(0.0, 1.0, size=30))
    assert bootstrap_ci(spread, n_resamples=500, seed=3) != bootstrap_ci(spread, n_resamples=500,
                                                                         seed=4)
    assert first.estimate == pytest.approx(np.mean(values))
    assert min(values) <= first.low < first.estimate < first.high <= max(values)
    assert bootstrap_ci([2.0, 2.0, 2.0]) == (2.0, 2.0, 2.0, 0.95)
    median = bootstrap_ci(values, stat=np.median, n_resamples=500)
    assert median.estimate == 4.18 and median.low <= 4.18 <= median.high
    with pytest.raises(ValueError):
        bootstrap_ci([])


def test_bootstrap_ci_of_a_large_sample_matches_the_normal_interval():
    values = np.random.default_rng(7).normal(10.0, 2.0, size=400)
    ci = bootstrap_ci(values, n_resamples=4000)
    sem = values.std(ddof=1) / math.sqrt(values.size)
    assert (ci.high - ci.low) == pytest.approx(2 * 1.96 * sem, rel=0.1)
    assert (ci.low + ci.high) / 2 == pytest.approx(values.mean(), abs=0.3 * sem)
    narrow = bootstrap_ci(values, n_resamples=4000, confidence=0.5)
    assert ci.low < narrow.low < narrow.high < ci.high


def test_bootstrap_diff_ci():
    a = PAPER_TABLE2['ekf_dqn_p1']['success']
    b = PAPER_TABLE2['dqn']['success']
    diff = bootstrap_diff_ci(a, b, n_resamples=5000)
    assert diff == bootstrap_diff_ci(a, b, n_resamples=5000)
    assert diff.estimate == pytest.approx(np.mean(a) - np.mean(b))
    assert 0.0 < diff.low < diff.estimate < diff.high
    same = bootstrap_diff_ci([1.0, 1.0], [3.0, 3.0])
    assert (same.estimate, same.low, same.high) == (-2.0, -2.0, -2.0)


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


# ------------------------------------------------------------------ Table 2

def _row(text, test, metric):
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip('|').split('|')]
        if len(cells) > 2 and cells[0] == test and cells[1] == metric:
            return cells
    raise AssertionError('no row %s / %s in\n%s' % (test, metric, text))


def test_table2_markdown_values(sweep):
    text = table2_markdown(sweep)
    header = [c.strip() for c in text.splitlines()[0].strip('|').split('|')]
    assert header[:4] == ['Test', 'Metric', 'DQN (ours)', 'DQN (paper)']
    assert header[4:6] == ['EKF-DQN s_{k+1} (ours)', 'EKF-DQN s_{k+1} (paper)']
    reward1 = _row(text, '1', 'Reward average')
    assert reward1[2:] == ['%.2f' % np.mean(RETURNS['dqn'][0]), '4.18', '5.00', '5.51',
                           '3.00', '5.66']
    success2 = _row(text, '2', 'Success rate')
    assert success2[2:] == ['10.00 %', '5.33 %', '30.00 %', '32.66 %', '22.50 %', '9.33 %']
    reward3 = _row(text, '3', 'Reward average')
    assert reward3[6] == 'missing' and reward3[7] == '6.26'
    assert _row(text, '4', 'Reward average')[2::2] == ['—', '—', '—']
    final_success = _row(text, 'Final', 'Success rate')
    assert final_success[2] == '%.2f %%' % np.mean(success_pct('dqn'))
    assert final_success[3] == '8.40 %'
    assert final_success[6] == '%.2f %% (n=2 of 3)' % np.mean(success_pct('ekf_dqn_p2'))
    final_reward = _row(text, 'Final', 'Reward average')
    assert final_reward[4] == '%.2f' % np.mean(reward_avg('ekf_dqn_p1'))
    assert 'ekf_dqn_p2: seed 2 missing (not finished (status running))' in text
    data = table2_data(sweep)
    assert data['ekf_dqn_p1']['final']['success_rate'] == pytest.approx(
        np.mean(success_pct('ekf_dqn_p1')))
    assert data['ekf_dqn_p2']['final']['n'] == 2
    assert data['dqn']['paper']['reward'][0] == 4.18


def test_table2_with_group_absent_from_spec(sweep):
    sweep.groups = [g for g in sweep.groups if g.name != 'ekf_dqn_p2']
    text = table2_markdown(sweep)
    assert _row(text, '1', 'Reward average')[6:] == ['missing', '5.66']
    assert 'ekf_dqn_p2: missing (no such group in the spec)' in text
    assert table2_data(sweep)['ekf_dqn_p2']['in_spec'] is False


# ------------------------------------------------------------------ comparison

def test_comparison_t_tests_match_scipy(sweep):
    data = comparison_data(sweep, n_resamples=1000)
    tests = {(t['treatment'], t['metric']): t for t in data['tests']}
    for treatment in ('ekf_dqn_p1', 'ekf_dqn_p2'):
        for metric, values in (('success_rate', success_pct), ('reward_average', reward_avg)):
            a, b = values(treatment), values('dqn')
            entry = tests[(treatment, metric)]
            assert entry['n_treatment'] == len(a) and entry['n_baseline'] == 3
            for name, equal_var in (('student', True), ('welch', False)):
                two = scipy_stats.ttest_ind(a, b, equal_var=equal_var)
                one = scipy_stats.ttest_ind(a, b, equal_var=equal_var, alternative='greater')
                assert entry[name]['t'] == pytest.approx(two.statistic)
                assert entry[name]['p_two_sided'] == pytest.approx(two.pvalue)
                assert entry[name]['p_one_sided'] == pytest.approx(one.pvalue)
            assert entry['difference'] == pytest.approx(np.mean(a) - np.mean(b))
            low, high = entry['difference_bootstrap_ci95']
            assert low <= entry['difference'] <= high
    p1 = data['groups']['ekf_dqn_p1']
    assert p1['success_rate']['mean'] == pytest.approx(np.mean(success_pct('ekf_dqn_p1')))
    low, high = p1['success_rate']['bootstrap_ci95']
    assert min(success_pct('ekf_dqn_p1')) <= low <= p1['success_rate']['mean'] <= high
    assert p1['first_ma20_episode'] == {'0': 34, '1': None, '2': None}
    assert p1['greedy_success_per_seed'] == {'0': 50.0, '1': 100.0, '2': 75.0}
    paper = data['paper_t_test']
    assert paper['recomputed']['t'] == pytest.approx(paper_t_test().t)
    ours = scipy_stats.ttest_ind(reward_avg('dqn'), reward_avg('ekf_dqn_p1'))
    assert paper['same_test_on_our_runs']['t'] == pytest.approx(ours.statistic)


def test_comparison_markdown_sections(sweep):
    text = comparison_markdown(sweep, n_resamples=1000)
    student = scipy_stats.ttest_ind(success_pct('ekf_dqn_p1'), success_pct('dqn'))
    row = [line for line in text.splitlines()
           if line.startswith('| EKF-DQN s_{k+1} vs DQN | success rate')][0]
    assert '%.3f' % student.statistic in row and '%.4f' % student.pvalue in row
    assert 'seed 0: 34, seed 1: —, seed 2: —' in text
    assert 'seed 0: 50.0 %, seed 1: 100.0 %, seed 2: 75.0 %' in text
    assert "Student's two-sample t-test" in text and 'reward average' in text
    assert 't = -3.3395, p = 0.01024' in text
    assert 'ekf_dqn_p2: seed 2 missing' in text


# ------------------------------------------------------------------ study table

def test_study_markdown(sweep):
    text = study_markdown(sweep)
    rows = {line.split('|')[1].strip(): [c.strip() for c in line.strip('|').split('|')]
            for line in text.splitlines() if line.startswith('| ')}
    p1 = rows['EKF-DQN s_{k+1}']
    assert p1[1] == 'change of ekf_dqn_p1'
    assert p1[2] == 'config/learner/ekf_dqn_p1.yaml + task default'
    assert p1[3] == '3 of 3'
    assert p1[4] == '%.1f %% (25.0, 30.0, 20.0)' % np.mean([25.0, 30.0, 20.0])
    assert p1[5] == '75.0 % (50.0, 100.0, 75.0)'
    assert p1[7] == '34, —, —'
    assert p1[8] == '121'     # wall 120, 121, 122
    assert rows['EKF-DQN s_{k+2}'][3] == '2 of 3'
    assert rows['Q-learning'][5] == '— (—, —)'
    assert 'ekf_dqn_p2: seed 2 missing (not finished (status running))' in text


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
