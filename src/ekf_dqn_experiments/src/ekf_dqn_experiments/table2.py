"""The paper's Table 2 for a sweep's runs, each algorithm's paper numbers beside ours
(table2_data for table2.json, table2_markdown), and the table of tabular Q-learning's runs,
which the paper's Table 2 leaves out (qlearning_markdown). Success rates in % (0..100),
returns in the reward's units. ROS-free.
"""

import numpy as np

from .report_format import DASH, fmt, group_label, markdown_table, missing_group_lines
from .run_results import MA20_THRESHOLD, TABLE2_GROUPS, load_results
from .stats import PAPER_TABLE2


def table2_data(spec, groups=TABLE2_GROUPS, threshold=MA20_THRESHOLD):
    """Our Table 2 (per seed and final averages) with the paper's, as a JSON-ready dict."""
    results = load_results(spec, groups, threshold)
    out = {}
    for name in groups:
        res = results[name]
        entry = {'label': group_label(name, res), 'in_spec': res is not None,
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
        label = group_label(name, results[name])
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
                row.append(fmt(paper[i], 2, suffix) if i < len(paper) else DASH)
            rows.append(row)
    for metric, title, suffix in (('reward_average', 'Reward average', ''),
                                  ('success_rate', 'Success rate', ' %')):
        row = ['Final', title]
        for name in groups:
            res = results[name]
            values = res.values(metric) if res is not None else []
            cell = fmt(float(np.mean(values)), 2, suffix) if values else 'missing'
            if values and len(values) < len(res.group.seeds):
                cell += ' (n=%d of %d)' % (len(values), len(res.group.seeds))
            row.append(cell)
            paper = PAPER_TABLE2.get(name, {}).get(metric.split('_')[0] + '_final')
            row.append(fmt(paper, 2, suffix) if paper is not None else DASH)
        rows.append(row)
    lines = [markdown_table(header, rows), '']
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
    missing = missing_group_lines(results)
    if missing:
        lines += ['', 'Missing runs (not in the averages):'] + missing
    return '\n'.join(lines) + '\n'


def _our_cell(res, i, metric, suffix):
    if res is None:
        return 'missing'
    if i >= len(res.group.seeds):
        return DASH
    run = res.run_for_seed(res.group.seeds[i])
    return 'missing' if run is None else fmt(getattr(run, metric), 2, suffix)


def qlearning_markdown(spec, threshold=MA20_THRESHOLD):
    """Tabular Q-learning's runs (not in the paper's Table 2; its Figure 11 shows them)."""
    res = load_results(spec, ('qlearning',), threshold)['qlearning']
    if res is None or not res.runs:
        return 'Q-learning: missing (no finished qlearning run in the spec).'
    rows = [[str(r.seed), str(r.episodes), fmt(r.reward_average), fmt(r.final_ma20),
             fmt(r.best_return), fmt(r.success_rate, 2, ' %'),
             fmt(r.greedy_success_rate, 0, ' %')] for r in res.runs]
    rows.append(['mean', '', fmt(float(np.mean(res.values('reward_average')))),
                 fmt(float(np.mean(res.values('final_ma20')))),
                 fmt(float(np.mean(res.values('best_return')))),
                 fmt(float(np.mean(res.values('success_rate'))), 2, ' %'),
                 fmt(float(np.mean(res.values('greedy_success_rate'))), 0, ' %')
                 if res.values('greedy_success_rate') else DASH])
    text = markdown_table(['Seed', 'Episodes', 'Reward average', 'Final MA20', 'Best return',
                           'Training success', 'Greedy success'], rows)
    missing = missing_group_lines({'qlearning': res})
    return text + ('\n\nMissing runs:\n' + '\n'.join(missing) if missing else '')
