"""The final network against the validation-selected one, seed by seed (validation_study.yaml).

The two groups train with the same recipe and seeds; validation neither learns nor draws, so
their training is the same episode for episode (checked here, not assumed) and they differ
only in the network the greedy evaluation drives. The comparison is therefore paired by seed.
"""

import os

import numpy as np
from scipy import stats as scipy_stats

from ekf_dqn_learning.run_io import deterministic_rows

from .run_results import load_group_results
from .stats import bootstrap_ci, format_mean_ci
from .validation_rounds import read_rounds

RELIABLE_GREEDY = 95.0  # % greedy success the goal asks of every seed


def paired_seeds(spec, final_group, selected_group):
    """One dict per seed finished in both groups, in the selected group's seed order."""
    final = load_group_results(spec, final_group)
    selected = load_group_results(spec, selected_group)
    rows = []
    for run in selected.runs:
        base = final.run_for_seed(run.seed)
        if base is None or base.greedy_success_rate is None or run.greedy_success_rate is None:
            continue
        rounds = read_rounds(run.run_dir)
        chosen = [done for done, _, _, selected in rounds if selected]
        rows.append({
            'seed': run.seed,
            'training_success': run.success_rate,
            'first_ma20': run.first_ma20_episode,
            'same_training': _same_training(base.run_dir, run.run_dir),
            'final_greedy': base.greedy_success_rate,
            'selected_greedy': run.greedy_success_rate,
            'selected_round': chosen[0] if chosen else None,
            'rounds': [(done, successes, episodes) for done, successes, episodes, _ in rounds],
        })
    return rows


def _same_training(a, b):
    return deterministic_rows(os.path.join(a, 'episodes.csv')) == \
        deterministic_rows(os.path.join(b, 'episodes.csv'))


def paired_summary(rows):
    final = np.array([r['final_greedy'] for r in rows], dtype=float)
    selected = np.array([r['selected_greedy'] for r in rows], dtype=float)
    diff = selected - final
    summary = {
        'seeds': len(rows),
        'same_training': sum(bool(r['same_training']) for r in rows),
        'final_reliable': int(np.sum(final >= RELIABLE_GREEDY)),
        'selected_reliable': int(np.sum(selected >= RELIABLE_GREEDY)),
        'final_text': format_mean_ci(final, digits=1),
        'selected_text': format_mean_ci(selected, digits=1),
        'diff_mean': float(diff.mean()) if len(rows) else float('nan'),
    }
    if len(rows) >= 2 and np.any(diff != diff[0]):
        test = scipy_stats.ttest_rel(selected, final)
        boot = bootstrap_ci(diff)
        summary.update(t=float(test.statistic), p=float(test.pvalue), low=boot.low,
                       high=boot.high)
    return summary


def validation_study_markdown(spec, final_group='final', selected_group='selected',
                              others=('selected_20',)):
    """The paired table of `selected_group` against `final_group`, then one section per group
    of `others` that the spec holds, against the final network and against selected_group."""
    names = {g.name: g for g in spec.groups}
    lines = _pair_section(spec, final_group, selected_group, 'final network', 'selected network')
    for other in others:
        if other not in names:
            continue
        lines += ['', '## %s' % (names[other].label or other), '']
        lines += _pair_section(spec, final_group, other, 'final network', other)
        rows = paired_seeds(spec, selected_group, other)
        if rows:
            s = paired_summary(rows)
            lines.append('- %s minus %s: %+.1f points%s' % (
                other, selected_group, s['diff_mean'],
                (' (paired t = %.2f, p = %.3f; bootstrap 95 %% CI [%.1f, %.1f])'
                 % (s['t'], s['p'], s['low'], s['high'])) if 't' in s else ''))
    return '\n'.join(lines) + '\n'


def _pair_section(spec, base, group, base_text, group_text):
    rows = paired_seeds(spec, base, group)
    if not rows:
        return ['No seed is finished in both %s and %s yet.' % (base, group)]
    s = paired_summary(rows)
    lines = [
        '| seed | training success %% | first MA20 >= 7 | same training | greedy, %s %% '
        '| greedy, %s %% | selected round (episodes done) | validation successes '
        'per round (episodes done: successes) |' % (base_text, group_text),
        '|---|---|---|---|---|---|---|---|',
    ]
    for r in rows:
        rounds = ', '.join('%d: %d' % (done, ok) for done, ok, _ in r['rounds'])
        lines.append('| %d | %.1f | %s | %s | %.0f | %.0f | %s | %s |' % (
            r['seed'], r['training_success'], r['first_ma20'] or '—',
            'yes' if r['same_training'] else '**no**', r['final_greedy'],
            r['selected_greedy'], r['selected_round'] or '—', rounds))
    lines += ['', '- training identical (episodes.csv without wall-clock columns) in %d of %d '
              'seeds' % (s['same_training'], s['seeds']),
              '- greedy success, %s: %s %%; greedy >= %.0f %% in %d of %d seeds'
              % (base_text, s['final_text'], RELIABLE_GREEDY, s['final_reliable'], s['seeds']),
              '- greedy success, %s: %s %%; greedy >= %.0f %% in %d of %d seeds'
              % (group_text, s['selected_text'], RELIABLE_GREEDY, s['selected_reliable'],
                 s['seeds'])]
    if 't' in s:
        lines.append('- %s minus %s: %+.1f points (paired t = %.2f, p = %.3f; '
                     'bootstrap 95 %% CI of the mean difference [%.1f, %.1f])'
                     % (group_text, base_text, s['diff_mean'], s['t'], s['p'], s['low'],
                        s['high']))
    return lines
