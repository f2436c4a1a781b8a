"""The statistics of a sweep's groups compared: Student's and Welch's t-tests and bootstrap
intervals of each (treatment, baseline) pair, EKF-DQN vs DQN and EKF-DQN(p) vs EKF-DQN(0)
(compare, comparison_data for table2.json, comparison_markdown), episodes until MA20 >= the
threshold, greedy success, and the paper's own t-test recomputed (paper_test_sentence).
Success rates in % (0..100), returns in the reward's units, episodes 1-based. ROS-free.
"""

import math

from .report_format import (DASH, fmt, fmt_interval, fmt_mean_ci, fmt_p, group_label,
                            markdown_table, missing_lines)
from .run_results import BASELINE, COMPARISONS, MA20_THRESHOLD, load_results
from .stats import (PAPER_P, PAPER_T, PAPER_T_TEST_DESCRIPTION, bootstrap_ci, bootstrap_diff_ci,
                    mean_ci95, paper_t_test, paper_t_test_candidates, student_t_test,
                    welch_t_test)

METRICS = (('success_rate', 'success rate (%)'), ('reward_average', 'reward average'))


def _summary_stats(values, n_resamples, seed):
    if not values:
        return {'n': 0, 'mean': None, 't_ci95_half': None, 'bootstrap_ci95': None}
    mean, half = mean_ci95(values)
    boot = bootstrap_ci(values, n_resamples=n_resamples, seed=seed) if len(values) >= 2 else None
    return {'n': len(values), 'mean': mean, 't_ci95_half': half if math.isfinite(half) else None,
            'bootstrap_ci95': None if boot is None else [boot.low, boot.high],
            'values': list(values)}


def _test_dict(result):
    return {'t': result.t, 'p': result.p, 'dof': result.dof}


def compare(treatment, baseline, n_resamples=10000, seed=0):
    """Student's and Welch's t (two-sided and one-sided 'treatment > baseline'), the
    difference of means and its bootstrap 95 % interval; t > 0 when treatment is higher."""
    treatment, baseline = list(treatment), list(baseline)
    out = {'n_treatment': len(treatment), 'n_baseline': len(baseline)}
    if len(treatment) < 2 or len(baseline) < 2:
        out['skipped'] = 'needs >= 2 finished runs per group (have %d and %d)' % (
            len(treatment), len(baseline))
        return out
    diff = bootstrap_diff_ci(treatment, baseline, n_resamples=n_resamples, seed=seed)
    out['difference'] = diff.estimate
    out['difference_bootstrap_ci95'] = [diff.low, diff.high]
    for name, test in (('student', student_t_test), ('welch', welch_t_test)):
        two = test(treatment, baseline, alternative='two-sided')
        one = test(treatment, baseline, alternative='greater')
        out[name] = {'t': two.t, 'dof': two.dof, 'p_two_sided': two.p,
                     'p_one_sided': one.p}
    return out


def comparison_data(spec, pairs=COMPARISONS, n_resamples=10000, seed=0,
                    threshold=MA20_THRESHOLD):
    """Each (treatment, baseline) pair from our runs, as a JSON-ready dict (see
    comparison_markdown); groups in the order they first appear in the pairs."""
    names = tuple(dict.fromkeys(n for pair in pairs for n in (pair[1], pair[0])))
    results = load_results(spec, names, threshold)
    groups = {}
    for name in names:
        res = results[name]
        if res is None:
            groups[name] = {'label': group_label(name, None), 'in_spec': False}
            continue
        groups[name] = {
            'label': res.label, 'in_spec': True, 'finished': len(res.runs),
            'planned': len(res.group.seeds),
            'success_rate': _summary_stats(res.values('success_rate'), n_resamples, seed),
            'reward_average': _summary_stats(res.values('reward_average'), n_resamples, seed),
            'greedy_success_rate': _summary_stats(res.values('greedy_success_rate'),
                                                  n_resamples, seed),
            'first_ma20_episode': {str(r.seed): r.first_ma20_episode for r in res.runs},
            'greedy_success_per_seed': {str(r.seed): r.greedy_success_rate for r in res.runs},
            'missing': [m.to_dict() for m in res.missing]}
    tests = []
    for name, baseline in pairs:
        res, base = results[name], results[baseline]
        for metric, _ in METRICS:
            entry = {'treatment': name, 'baseline': baseline, 'metric': metric}
            if res is None or base is None:
                entry['skipped'] = 'group missing from the spec'
            else:
                entry.update(compare(res.values(metric), base.values(metric), n_resamples,
                                     seed))
            tests.append(entry)
    paper = paper_t_test()
    ours = None
    base = results.get(BASELINE)
    if base is not None and results.get('ekf_dqn_p1') is not None:
        a, b = base.values('reward_average'), results['ekf_dqn_p1'].values('reward_average')
        if len(a) >= 2 and len(b) >= 2:
            ours = _test_dict(student_t_test(a, b))
    return {'threshold_ma20': threshold, 'n_resamples': n_resamples, 'bootstrap_seed': seed,
            'groups': groups, 'tests': tests,
            'paper_t_test': {'description': PAPER_T_TEST_DESCRIPTION, 'paper_t': PAPER_T,
                             'paper_p': PAPER_P, 'recomputed': _test_dict(paper),
                             'same_test_on_our_runs': ours,
                             'candidates': paper_t_test_candidates()[:5]}}


def comparison_markdown(spec, pairs=COMPARISONS, n_resamples=10000, seed=0,
                        threshold=MA20_THRESHOLD):
    """Each (treatment, baseline) pair on our runs (EKF-DQN(1), (2) vs DQN, EKF-DQN(p) vs
    EKF-DQN(0)): t-tests, bootstrap intervals, episodes to MA20 >= threshold, greedy
    success; then the paper's own test recomputed."""
    data = comparison_data(spec, pairs, n_resamples, seed, threshold)
    groups = data['groups']
    lines = ['### Per group (finished runs)', '']
    rows = []
    for name, g in groups.items():
        if not g['in_spec']:
            rows.append([g['label'], 'missing'] + [DASH] * 5)
            continue
        row = [g['label'], '%d of %d' % (g['finished'], g['planned'])]
        for metric in ('success_rate', 'reward_average'):
            stats = g[metric]
            row += [fmt_mean_ci(stats.get('values', [])), fmt_interval(stats['bootstrap_ci95'])]
        row.append(fmt_mean_ci(g['greedy_success_rate'].get('values', [])))
        rows.append(row)
    lines.append(markdown_table(['Group', 'Runs', 'Success rate % (mean ± 95 % t-CI)',
                                 'bootstrap 95 % CI', 'Reward average (mean ± 95 % t-CI)',
                                 'bootstrap 95 % CI', 'Greedy success % (mean ± 95 % t-CI)'],
                                rows))
    lines += ['', '### t-tests and the difference of means', '',
              't > 0 when the first group of a comparison is higher (the paper puts DQN first, '
              'so its t is negative). One-sided p: alternative "first > second". Δ: the first '
              'group\'s mean minus the second\'s, with '
              'a %d-resample percentile bootstrap 95 %% interval (seed %d). With 5 runs a '
              'group, percentile bootstrap intervals are narrower than their nominal 95 %% '
              '(they ignore the small-sample t correction): read them as approximate, the '
              't-intervals and t-tests as the reference.' % (n_resamples, seed), '']
    rows = []
    for test in data['tests']:
        label = '%s vs %s' % (groups[test['treatment']]['label'],
                              groups[test['baseline']]['label'])
        metric = dict(METRICS)[test['metric']]
        if 'skipped' in test:
            rows.append([label, metric, 'missing: %s' % test['skipped']] + [DASH] * 8)
            continue
        s, w = test['student'], test['welch']
        rows.append([label, metric, fmt(test['difference']),
                     fmt_interval(test['difference_bootstrap_ci95']),
                     fmt(s['t'], 3), fmt_p(s['p_two_sided']), fmt_p(s['p_one_sided']),
                     fmt(w['t'], 3), fmt(w['dof'], 1), fmt_p(w['p_two_sided']),
                     fmt_p(w['p_one_sided'])])
    lines.append(markdown_table(['Comparison', 'Metric', 'Δ mean', 'bootstrap 95 % CI of Δ',
                                 'Student t', 'p (two-sided)', 'p (one-sided)', 'Welch t',
                                 'Welch df', 'p (two-sided)', 'p (one-sided)'], rows))
    lines += ['', '### Episodes until MA20 >= %g' % threshold, '']
    rows = []
    for name, g in groups.items():
        if not g['in_spec']:
            rows.append([g['label'], 'missing', DASH])
            continue
        per_seed = g['first_ma20_episode']
        reached = [e for e in per_seed.values() if e is not None]
        rows.append([g['label'], ', '.join('seed %s: %s' % (s, DASH if e is None else e)
                                           for s, e in per_seed.items()) or 'missing',
                     '%d of %d runs' % (len(reached), len(per_seed))])
    lines.append(markdown_table(['Group', 'First episode with MA20 >= %g' % threshold,
                                 'Reached'], rows))
    lines += ['', '### Greedy success of each run\'s policy (epsilon = 0)', '',
              'The policy is the network of the run\'s best greedy validation round when it '
              'validated (validation.every > 0, the DQN family\'s default since 2026-12-22), '
              'else its final network.', '']
    rows = []
    for name, g in groups.items():
        if not g['in_spec']:
            rows.append([g['label'], 'missing', DASH])
            continue
        per_seed = g['greedy_success_per_seed']
        rows.append([g['label'],
                     ', '.join('seed %s: %s' % (s, 'not evaluated' if v is None
                                                else fmt(v, 1, ' %'))
                               for s, v in per_seed.items()) or 'missing',
                     fmt_mean_ci(g['greedy_success_rate'].get('values', []), 1)])
    lines.append(markdown_table(['Group', 'Greedy success per seed', 'mean ± 95 % t-CI'], rows))
    lines += ['', "### The paper's t-test", '', paper_test_sentence(data['paper_t_test'])]
    missing = []
    for name, g in groups.items():
        if not g['in_spec']:
            missing.append('- %s: missing (no such group in the spec)' % name)
        missing += missing_lines(name, g.get('missing', []))
    if missing:
        lines += ['', 'Missing runs (left out above):'] + missing
    return '\n'.join(lines) + '\n'


def paper_test_sentence(paper):
    """A paragraph naming the paper's test, its recomputed values and the same test on ours."""
    rec = paper['recomputed']
    text = ('The paper reports t = %.3f, p = %.4f. It is reproduced by %s Recomputed from '
            'Table 2: t = %.4f, p = %.5f (df = %d).'
            % (paper['paper_t'], paper['paper_p'], PAPER_T_TEST_DESCRIPTION, rec['t'],
               rec['p'], rec['dof']))
    ours = paper['same_test_on_our_runs']
    if ours is None:
        text += ' The same test on our runs: missing (needs >= 2 finished runs of each).'
    else:
        text += (' The same test (DQN vs EKF-DQN s_{k+1}, reward average, Student, '
                 'two-sided) on our runs: t = %.3f, p = %s.' % (ours['t'], fmt_p(ours['p'])))
    return text
