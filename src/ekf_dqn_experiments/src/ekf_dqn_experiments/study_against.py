"""Each group of a study against one of them (its baseline), seed by seed: how many seeds
meet each of issue 16's bars (the counts the studies' adoption rules compare), and the
difference in training success with a paired t-test, a bootstrap interval of the paired
differences and Welch's t-test (against_data, against_markdown). ROS-free.

The groups of a study share their seeds, and a seed fixes the episodes' starts, so a seed's
runs are compared with each other; Welch's test, which ignores the pairing, is given beside.
"""

import numpy as np
from scipy import stats as scipy_stats

from .report_format import DASH, fmt, fmt_interval, fmt_p, markdown_table
from .run_results import MA20_THRESHOLD, load_group_results
from .stats import bootstrap_ci, welch_t_test

TRAINING_BAR = 50.0   # % training success, in every seed
MA20_BY = 60          # first episode with MA20 >= the threshold, at the latest
GREEDY_BAR = 95.0     # % greedy success, in every seed


def bar_counts(runs):
    """Seeds at or above each bar: training success, MA20 by MA20_BY, greedy success."""
    return {'training': sum(r.success_rate >= TRAINING_BAR for r in runs),
            'ma20': sum(r.first_ma20_episode is not None and r.first_ma20_episode <= MA20_BY
                        for r in runs),
            'greedy': sum(r.greedy_success_rate is not None
                          and r.greedy_success_rate >= GREEDY_BAR for r in runs)}


def against_data(spec, baseline, threshold=MA20_THRESHOLD):
    """One dict per group of the spec (the baseline's first), compared on the seeds it
    shares with the baseline's finished runs."""
    base = load_group_results(spec, baseline, threshold)
    rows = []
    for group in [g for g in spec.groups if g.name == baseline] + \
            [g for g in spec.groups if g.name != baseline]:
        res = load_group_results(spec, group.name, threshold)
        pairs = [(run, base.run_for_seed(run.seed)) for run in res.runs]
        pairs = [(run, other) for run, other in pairs if other is not None]
        ours = np.array([run.success_rate for run, _ in pairs], dtype=float)
        theirs = np.array([other.success_rate for _, other in pairs], dtype=float)
        row = {'name': group.name, 'label': group.label, 'seeds': len(pairs),
               'bars': bar_counts([run for run, _ in pairs])}
        diff = ours - theirs
        if group.name != baseline and len(pairs) >= 2 and np.any(diff != diff[0]):
            paired = scipy_stats.ttest_rel(ours, theirs)
            boot = bootstrap_ci(diff)
            row.update(difference=float(diff.mean()), paired_t=float(paired.statistic),
                       paired_p=float(paired.pvalue), interval=[boot.low, boot.high],
                       welch_p=welch_t_test(list(ours), list(theirs)).p)
        rows.append(row)
    return rows


def against_markdown(spec, baseline, threshold=MA20_THRESHOLD):
    """The comparison as a markdown section (empty of tests when the baseline has no run)."""
    rows = []
    label = baseline
    for r in against_data(spec, baseline, threshold):
        if r['name'] == baseline:
            label = r['label']
        bars = ['%d of %d' % (r['bars'][k], r['seeds']) for k in ('training', 'ma20', 'greedy')]
        rows.append([r['label'], str(r['seeds'])] + bars + [
            fmt(r.get('difference'), 1), fmt(r.get('paired_t'), 2), fmt_p(r.get('paired_p')),
            fmt_interval(r.get('interval'), 1), fmt_p(r.get('welch_p'))])
    header = ['Group', 'Seeds shared with %s' % label,
              'Seeds with training success >= %g %%' % TRAINING_BAR,
              'Seeds with MA20 >= %g by episode %d' % (threshold, MA20_BY),
              'Seeds with greedy success >= %g %%' % GREEDY_BAR,
              'Training success Δ (points)', 'paired t', 'p (two-sided)',
              'bootstrap 95 % CI of Δ', 'Welch p (two-sided)']
    return '\n'.join([
        '## Against %s, seed by seed' % label, '',
        markdown_table(header, rows), '',
        'Δ: the group\'s mean training success minus %s\'s over the seeds both finished; '
        'the interval is a 10000-resample percentile bootstrap of the per-seed differences '
        '(seed 0); %s: the baseline itself, or fewer than two seeds.' % (label, DASH)]) + '\n'
