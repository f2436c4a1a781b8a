"""Writes the paper's Table 2, the EKF-DQN vs DQN statistics and the study table as text.
From the runs read by run_results it builds markdown and JSON-ready dicts: Table 2 in the
paper's layout next to the paper's numbers (table2_*), Student's and Welch's t-tests and
bootstrap intervals of EKF-DQN vs DQN with the paper's own t-test recomputed (comparison_*),
one row per spec group for a learning study (study_*), and the whole reproduce.md and its
table2.json (reproduce_markdown, report_data). Units: success rates in % (0..100), returns in
the reward's units, episodes 1-based. ROS-free.
"""

import math
import os

import numpy as np

from .run_results import (BASELINE, COMPARISONS, MA20_THRESHOLD, TABLE2_GROUPS,
                          load_group_results, load_results)
from .stats import (PAPER_P, PAPER_T, PAPER_T_TEST_DESCRIPTION, PAPER_TABLE2, bootstrap_ci,
                    bootstrap_diff_ci, mean_ci95, paper_t_test, paper_t_test_candidates,
                    student_t_test, welch_t_test)

METRICS = (('success_rate', 'success rate (%)'), ('reward_average', 'reward average'))
DASH = '—'


# --------------------------------------------------------------------------- formatting

def _fmt(value, digits=2, suffix=''):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return DASH
    return '%.*f%s' % (digits, value, suffix)


def _fmt_mean_ci(values, digits=2):
    if not values:
        return DASH
    mean, half = mean_ci95(values)
    if not math.isfinite(half):
        return '%.*f (n=1)' % (digits, mean)
    return '%.*f ± %.*f' % (digits, mean, digits, half)


def _fmt_interval(interval, digits=2):
    if interval is None:
        return DASH
    return '[%.*f, %.*f]' % (digits, interval[0], digits, interval[1])


def _fmt_p(p):
    if p is None or not math.isfinite(p):
        return DASH
    return '%.4f' % p if p >= 1e-4 else '%.1e' % p


def _table(header, rows):
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    lines += ['| ' + ' | '.join(str(c) for c in row) + ' |' for row in rows]
    return '\n'.join(lines)


def _label(name, results):
    if results is not None:
        return results.label
    return PAPER_TABLE2.get(name, {}).get('label', name)


def missing_lines(name, missing):
    """'- group: seeds 1, 2 missing (reason)' per reason, from MissingRun dicts."""
    reasons = {}
    for run in missing:
        reasons.setdefault(run['reason'], []).append(str(run['seed']))
    return ['- %s: seed%s %s missing (%s)'
            % (name, 's' if len(seeds) > 1 else '', ', '.join(seeds), reason)
            for reason, seeds in reasons.items()]


def _missing_lines(results_by_name):
    lines = []
    for name, results in results_by_name.items():
        if results is None:
            lines.append('- %s: missing (no such group in the spec)' % name)
        else:
            lines += missing_lines(name, [m.to_dict() for m in results.missing])
    return lines


# --------------------------------------------------------------------------- Table 2

def table2_data(spec, groups=TABLE2_GROUPS, threshold=MA20_THRESHOLD):
    """Our Table 2 (per seed and final averages) with the paper's, as a JSON-ready dict."""
    results = load_results(spec, groups, threshold)
    out = {}
    for name in groups:
        res = results[name]
        entry = {'label': _label(name, res), 'in_spec': res is not None,
                 'paper': PAPER_TABLE2.get(name)}
        if res is not None:
            rewards, rates = res.values('reward_average'), res.values('success_rate')
            entry.update(
                seeds=list(res.group.seeds), runs=[r.to_dict() for r in res.runs],
                missing=[m.to_dict() for m in res.missing],
                final={'n': len(res.runs),
                       'reward_average': float(np.mean(rewards)) if rewards else None,
                       'success_rate': float(np.mean(rates)) if rates else None})
        out[name] = entry
    return out


def table2_markdown(spec, groups=TABLE2_GROUPS, threshold=MA20_THRESHOLD):
    """Table 2's layout (per test: reward average, success rate; final averages) for our runs,
    each algorithm's paper numbers in the column next to ours. Test i = the group's i-th seed.
    """
    results = load_results(spec, groups, threshold)
    header = ['Test', 'Metric']
    for name in groups:
        label = _label(name, results[name])
        header += ['%s (ours)' % label, '%s (paper)' % PAPER_TABLE2.get(name, {}).get(
            'label', label)]
    n_tests = max([len(PAPER_TABLE2.get(n, {}).get('reward', ())) for n in groups]
                  + [len(r.group.seeds) for r in results.values() if r is not None] + [0])
    rows = []
    for i in range(n_tests):
        for metric, title, suffix in (('reward_average', 'Reward average', ''),
                                      ('success_rate', 'Success rate', ' %')):
            row = [str(i + 1), title]
            for name in groups:
                row.append(_our_cell(results[name], i, metric, suffix))
                paper = PAPER_TABLE2.get(name, {}).get(metric.split('_')[0], ())
                row.append(_fmt(paper[i], 2, suffix) if i < len(paper) else DASH)
            rows.append(row)
    for metric, title, suffix in (('reward_average', 'Reward average', ''),
                                  ('success_rate', 'Success rate', ' %')):
        row = ['Final', title]
        for name in groups:
            res = results[name]
            values = res.values(metric) if res is not None else []
            cell = _fmt(float(np.mean(values)), 2, suffix) if values else 'missing'
            if values and len(values) < len(res.group.seeds):
                cell += ' (n=%d of %d)' % (len(values), len(res.group.seeds))
            row.append(cell)
            paper = PAPER_TABLE2.get(name, {}).get(metric.split('_')[0] + '_final')
            row.append(_fmt(paper, 2, suffix) if paper is not None else DASH)
        rows.append(row)
    lines = [_table(header, rows), '']
    seeds = ['%s: %s' % (name, ', '.join(str(s) for s in results[name].group.seeds))
             for name in groups if results[name] is not None]
    if seeds:
        lines.append('Test i is the i-th seed of each group (%s). Reward average: mean '
                     'return over all training episodes; success rate: %% of training '
                     'episodes that reached the last target.' % '; '.join(seeds))
    lines.append('The paper prints final success rates of 22.66 %% (s_{k+1}) and 15.26 %% '
                 '(s_{k+2}); the means of its five tests are %.2f %% and %.2f %%.'
                 % (np.mean(PAPER_TABLE2['ekf_dqn_p1']['success']),
                    np.mean(PAPER_TABLE2['ekf_dqn_p2']['success'])))
    missing = _missing_lines(results)
    if missing:
        lines += ['', 'Missing runs (not in the averages):'] + missing
    return '\n'.join(lines) + '\n'


def _our_cell(res, i, metric, suffix):
    if res is None:
        return 'missing'
    if i >= len(res.group.seeds):
        return DASH
    run = res.run_for_seed(res.group.seeds[i])
    return 'missing' if run is None else _fmt(getattr(run, metric), 2, suffix)


# --------------------------------------------------------------------------- comparison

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
            groups[name] = {'label': _label(name, None), 'in_spec': False}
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
            row += [_fmt_mean_ci(stats.get('values', [])), _fmt_interval(stats['bootstrap_ci95'])]
        row.append(_fmt_mean_ci(g['greedy_success_rate'].get('values', [])))
        rows.append(row)
    lines.append(_table(['Group', 'Runs', 'Success rate % (mean ± 95 % t-CI)',
                         'bootstrap 95 % CI', 'Reward average (mean ± 95 % t-CI)',
                         'bootstrap 95 % CI', 'Greedy success % (mean ± 95 % t-CI)'], rows))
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
        rows.append([label, metric, _fmt(test['difference']),
                     _fmt_interval(test['difference_bootstrap_ci95']),
                     _fmt(s['t'], 3), _fmt_p(s['p_two_sided']), _fmt_p(s['p_one_sided']),
                     _fmt(w['t'], 3), _fmt(w['dof'], 1), _fmt_p(w['p_two_sided']),
                     _fmt_p(w['p_one_sided'])])
    lines.append(_table(['Comparison', 'Metric', 'Δ mean', 'bootstrap 95 % CI of Δ',
                         'Student t', 'p (two-sided)', 'p (one-sided)', 'Welch t', 'Welch df',
                         'p (two-sided)', 'p (one-sided)'], rows))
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
    lines.append(_table(['Group', 'First episode with MA20 >= %g' % threshold, 'Reached'],
                        rows))
    lines += ['', '### Greedy success of each final model (epsilon = 0)', '']
    rows = []
    for name, g in groups.items():
        if not g['in_spec']:
            rows.append([g['label'], 'missing', DASH])
            continue
        per_seed = g['greedy_success_per_seed']
        rows.append([g['label'],
                     ', '.join('seed %s: %s' % (s, 'not evaluated' if v is None
                                                else _fmt(v, 1, ' %'))
                               for s, v in per_seed.items()) or 'missing',
                     _fmt_mean_ci(g['greedy_success_rate'].get('values', []), 1)])
    lines.append(_table(['Group', 'Greedy success per seed', 'mean ± 95 % t-CI'], rows))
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
                 'two-sided) on our runs: t = %.3f, p = %s.' % (ours['t'], _fmt_p(ours['p'])))
    return text


# --------------------------------------------------------------------------- study table

def study_data(spec, threshold=MA20_THRESHOLD):
    rows = []
    for group in spec.groups:
        res = load_group_results(spec, group, threshold)
        walls = res.values('wall_s')
        rows.append({
            'name': group.name, 'label': group.label, 'change': group.change,
            'config': config_text(group), 'seeds': list(group.seeds), 'finished': len(res.runs),
            'success_rate': {str(r.seed): r.success_rate for r in res.runs},
            'greedy_success_rate': {str(r.seed): r.greedy_success_rate for r in res.runs},
            'reward_average': {str(r.seed): r.reward_average for r in res.runs},
            'first_ma20_episode': {str(r.seed): r.first_ma20_episode for r in res.runs},
            'mean_wall_s': float(np.mean(walls)) if walls else None,
            'missing': [m.to_dict() for m in res.missing]})
    return rows


def config_text(group):
    text = 'config/learner/%s.yaml + task %s' % (group.algo, group.task)
    return text + (' + world %s' % group.world if group.world else '')


def _mean_and_seeds(per_seed, digits=1, suffix=''):
    values = [v for v in per_seed.values() if v is not None]
    if not per_seed:
        return 'missing'
    mean = _fmt(float(np.mean(values)), digits, suffix) if values else DASH
    return '%s (%s)' % (mean, ', '.join(_fmt(v, digits) if v is not None else DASH
                                        for v in per_seed.values()))


def study_markdown(spec, threshold=MA20_THRESHOLD):
    """One row per group of the spec: change, config, seeds, training and greedy success,
    reward average, first episode with MA20 >= threshold per seed, mean wall time per run."""
    rows = []
    missing = []
    for g in study_data(spec, threshold):
        rows.append([g['label'], g['change'] or DASH, g['config'],
                     '%d of %d' % (g['finished'], len(g['seeds'])),
                     _mean_and_seeds(g['success_rate'], 1, ' %'),
                     _mean_and_seeds(g['greedy_success_rate'], 1, ' %'),
                     _mean_and_seeds(g['reward_average'], 2),
                     ', '.join(DASH if e is None else str(e)
                               for e in g['first_ma20_episode'].values()) or 'missing',
                     _fmt(g['mean_wall_s'], 0)])
        missing += missing_lines(g['name'], g['missing'])
    lines = [_table(['Group', 'Change', 'Config', 'Seeds finished',
                     'Training success % (mean; per seed)', 'Greedy success % (mean; per seed)',
                     'Reward average (mean; per seed)', 'Episode MA20 first >= %g (per seed)'
                     % threshold, 'Wall time per run (mean s)'], rows), '',
             'Per-seed values are in the spec\'s seed order, finished runs only; %s: the '
             'moving average never reached %g, or no greedy evaluation.' % (DASH, threshold)]
    if missing:
        lines += ['', 'Missing runs:'] + missing
    return '\n'.join(lines) + '\n'


# --------------------------------------------------------------------------- the report

def sweep_markdown(sweep):
    if not sweep:
        return 'Sweep record (sweep.json): missing.'
    rows = [['Command', '`%s`' % sweep.get('command', DASH)],
            ['Started', sweep.get('started', DASH)], ['Finished', sweep.get('finished', DASH)],
            ['Wall time', _duration(sweep.get('wall_s'))],
            ['Passes (an interrupted sweep and its resumptions)', len(sweep.get('passes', [1]))],
            ['Runs', sweep.get('runs', DASH)], ['Runs at a time', sweep.get('jobs', DASH)],
            ['Cores', sweep.get('cores', DASH)],
            ['All runs finished', 'yes' if sweep.get('complete', True) else 'no']]
    return _table(['Sweep', ''], rows)


def _duration(seconds):
    if not isinstance(seconds, (int, float)) or not math.isfinite(seconds):
        return DASH
    return '%.0f s (%.2f h)' % (seconds, seconds / 3600.0)


def reproduce_markdown(spec, sweep=None, figures=None, n_resamples=10000, seed=0):
    """The whole reproduce.md: title, sweep record, Table 2, comparison, figure links."""
    described = ': %s.' % spec.description if spec.description else '.'
    lines = ['# Reproducing Table 2 and Figures 9-12', '',
             'Spec: `%s`%s' % (os.path.basename(spec.path), described), '',
             sweep_markdown(sweep), '', '## Table 2', '', table2_markdown(spec),
             '## Q-learning', '', qlearning_markdown(spec), '',
             '## EKF-DQN vs DQN, and prediction vs filtering (EKF-DQN(p) vs EKF-DQN(0))', '',
             comparison_markdown(spec, n_resamples=n_resamples, seed=seed), '## Figures', '']
    for name, entry in (figures or {}).items():
        if 'missing' in entry:
            lines.append('- %s: missing (%s)' % (name, entry['missing']))
        else:
            lines += ['%s' % entry['caption'], '', '![%s](%s)' % (name, name), '']
    return '\n'.join(lines).rstrip('\n') + '\n'


def qlearning_markdown(spec, threshold=MA20_THRESHOLD):
    """Tabular Q-learning's runs (not in the paper's Table 2; its Figure 11 shows them)."""
    res = load_results(spec, ('qlearning',), threshold)['qlearning']
    if res is None or not res.runs:
        return 'Q-learning: missing (no finished qlearning run in the spec).'
    rows = [[str(r.seed), str(r.episodes), _fmt(r.reward_average), _fmt(r.final_ma20),
             _fmt(r.best_return), _fmt(r.success_rate, 2, ' %'),
             _fmt(r.greedy_success_rate, 0, ' %')] for r in res.runs]
    rows.append(['mean', '', _fmt(float(np.mean(res.values('reward_average')))),
                 _fmt(float(np.mean(res.values('final_ma20')))),
                 _fmt(float(np.mean(res.values('best_return')))),
                 _fmt(float(np.mean(res.values('success_rate'))), 2, ' %'),
                 _fmt(float(np.mean(res.values('greedy_success_rate'))), 0, ' %')
                 if res.values('greedy_success_rate') else DASH])
    text = _table(['Seed', 'Episodes', 'Reward average', 'Final MA20', 'Best return',
                   'Training success', 'Greedy success'], rows)
    missing = _missing_lines({'qlearning': res})
    return text + ('\n\nMissing runs:\n' + '\n'.join(missing) if missing else '')


def report_data(spec, sweep=None, figures=None, n_resamples=10000, seed=0):
    """Every number of reproduce.md (table2.json)."""
    return {'spec': spec.path, 'sweep': sweep, 'table2': table2_data(spec),
            'comparison': comparison_data(spec, n_resamples=n_resamples, seed=seed),
            'paper': PAPER_TABLE2, 'figures': figures or {}}
