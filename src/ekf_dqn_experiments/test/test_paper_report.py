"""Table 2, the EKF-DQN vs DQN comparison, the paper's t-test, bootstrap and the study table."""

import dataclasses
import math
import os
import shutil

import numpy as np
import pytest
from scipy import stats as scipy_stats

from ekf_dqn_experiments.comparison import comparison_data, comparison_markdown
from ekf_dqn_experiments.stats import (PAPER_P, PAPER_T, PAPER_TABLE2, bootstrap_ci,
                                       bootstrap_diff_ci, paper_t_test, paper_t_test_candidates)
from ekf_dqn_experiments.run_results import load_group_results
from ekf_dqn_experiments.study_table import study_markdown
from ekf_dqn_experiments.table2 import qlearning_markdown, table2_data, table2_markdown
from test_run_results import RETURNS, make_sweep, reward_avg, success_pct


@pytest.fixture
def sweep(tmp_path):
    """A repo-like root with configs, a world, a spec and its run folders; returns the spec."""
    return make_sweep(tmp_path)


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
                           '3.00', '5.66', 'missing', '—']  # no EKF-DQN(0) here or in the paper
    success2 = _row(text, '2', 'Success rate')
    assert success2[2:8] == ['10.00 %', '5.33 %', '30.00 %', '32.66 %', '22.50 %', '9.33 %']
    reward3 = _row(text, '3', 'Reward average')
    assert reward3[6] == 'missing' and reward3[7] == '6.26'
    assert _row(text, '4', 'Reward average')[2::2] == ['—', '—', '—', 'missing']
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
    assert _row(text, '1', 'Reward average')[6:8] == ['missing', '5.66']
    assert 'ekf_dqn_p2: missing (no such group in the spec)' in text
    assert table2_data(sweep)['ekf_dqn_p2']['in_spec'] is False


# ------------------------------------------------------------------ comparison

def test_comparison_t_tests_match_scipy(sweep):
    data = comparison_data(sweep, n_resamples=1000)
    tests = {(t['treatment'], t['baseline'], t['metric']): t for t in data['tests']}
    # Every pair is tested, EKF-DQN(p) against the filter alone too (absent here: skipped).
    assert [(t['treatment'], t['baseline']) for t in data['tests'][::2]] == [
        ('ekf_dqn_p1', 'dqn'), ('ekf_dqn_p2', 'dqn'), ('ekf_dqn_p0', 'dqn'),
        ('ekf_dqn_p1', 'ekf_dqn_p0'), ('ekf_dqn_p2', 'ekf_dqn_p0')]
    assert tests[('ekf_dqn_p1', 'ekf_dqn_p0', 'success_rate')]['skipped']
    for treatment in ('ekf_dqn_p1', 'ekf_dqn_p2'):
        for metric, values in (('success_rate', success_pct), ('reward_average', reward_avg)):
            a, b = values(treatment), values('dqn')
            entry = tests[(treatment, 'dqn', metric)]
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


def test_comparison_against_the_filter_alone(sweep):
    # EKF-DQN(0)'s runs: copies of the DQN group's run folders under the group's name.
    dqn = [g for g in sweep.groups if g.name == 'dqn'][0]
    sweep.groups.append(dataclasses.replace(dqn, name='ekf_dqn_p0', label='EKF-DQN(0)'))
    for seed in dqn.seeds:
        shutil.copytree(os.path.join(sweep.runs_root, 'dqn_seed%d' % seed),
                        os.path.join(sweep.runs_root, 'ekf_dqn_p0_seed%d' % seed))
    data = comparison_data(sweep, pairs=(('ekf_dqn_p1', 'ekf_dqn_p0'),), n_resamples=500)
    assert list(data['groups']) == ['ekf_dqn_p0', 'ekf_dqn_p1']
    entry = data['tests'][0]
    a, b = success_pct('ekf_dqn_p1'), success_pct('dqn')
    assert entry['baseline'] == 'ekf_dqn_p0' and entry['n_baseline'] == len(b)
    assert entry['student']['t'] == pytest.approx(scipy_stats.ttest_ind(a, b).statistic)
    text = comparison_markdown(sweep, pairs=(('ekf_dqn_p1', 'ekf_dqn_p0'),), n_resamples=500)
    assert '| EKF-DQN s_{k+1} vs EKF-DQN(0) | success rate' in text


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


def test_study_markdown_can_add_the_return_of_the_last_episodes(sweep):
    plain = study_markdown(sweep)
    text = study_markdown(sweep, last=5)
    header = [line for line in text.splitlines() if line.startswith('| Group')][0]
    assert 'Return, last 5 episodes' in header and 'Return, last' not in plain
    p1 = [line for line in text.splitlines() if line.startswith('| EKF-DQN s_{k+1}')][0]
    cells = [c.strip() for c in p1.strip('|').split('|')]
    results = load_group_results(sweep, 'ekf_dqn_p1')
    per_seed = [np.mean(r.returns[-5:]) for r in results.runs]
    assert cells[7] == '%.2f (%s)' % (np.mean(per_seed), ', '.join('%.2f' % v for v in per_seed))


def test_qlearning_summary_per_seed_and_mean(sweep):
    text = qlearning_markdown(sweep)
    rows = [line for line in text.splitlines() if line.startswith('| ')][1:]
    # Seed 0: 40 episodes of 1.0, no success; seed 1: 2.5 on average, 2 of 40 = 5 %.
    assert rows[0].startswith('| 0 | 40 | 1.00 | 1.00 |') and '| 0.00 % |' in rows[0]
    assert rows[1].startswith('| 1 | 40 | 2.50 | 3.00 |') and '| 5.00 % |' in rows[1]
    assert rows[2].startswith('| mean |  | 1.75 | 2.00 |') and '2.50 %' in rows[2]
    assert rows[2].endswith('| — |')                       # never evaluated greedily
