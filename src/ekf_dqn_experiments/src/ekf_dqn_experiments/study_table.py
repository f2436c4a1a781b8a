"""The learning study's table: one row per group of a sweep's spec with its change, config,
seeds finished, training and greedy success, reward average, first episode with MA20 >= the
threshold and mean wall time per run (study_data, study_markdown). ROS-free.
"""

import numpy as np

from .report_format import DASH, fmt, markdown_table, mean_and_seeds, missing_lines
from .run_results import MA20_THRESHOLD, load_group_results


def study_data(spec, threshold=MA20_THRESHOLD, last=0):
    """Per group; with `last` > 0 also the mean return of each run's last `last` training
    episodes (where a long run has plateaued: the Q-learning study's measure)."""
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
            'last_return': {str(r.seed): float(np.mean(r.returns[-last:])) for r in res.runs}
            if last > 0 else {},
            'mean_wall_s': float(np.mean(walls)) if walls else None,
            'missing': [m.to_dict() for m in res.missing]})
    return rows


def config_text(group):
    text = 'config/learner/%s.yaml + task %s' % (group.algo, group.task)
    return text + (' + world %s' % group.world if group.world else '')


def study_markdown(spec, threshold=MA20_THRESHOLD, last=0):
    """One row per group of the spec: change, config, seeds, training and greedy success,
    reward average (and, with `last`, the mean return of the last `last` episodes), first
    episode with MA20 >= threshold per seed, mean wall time per run."""
    rows = []
    missing = []
    for g in study_data(spec, threshold, last):
        plateau = [mean_and_seeds(g['last_return'], 2)] if last > 0 else []
        first = ', '.join(DASH if e is None else str(e)
                          for e in g['first_ma20_episode'].values()) or 'missing'
        rows.append([g['label'], g['change'] or DASH, g['config'],
                     '%d of %d' % (g['finished'], len(g['seeds'])),
                     mean_and_seeds(g['success_rate'], 1, ' %'),
                     mean_and_seeds(g['greedy_success_rate'], 1, ' %'),
                     mean_and_seeds(g['reward_average'], 2)] + plateau
                    + [first, fmt(g['mean_wall_s'], 0)])
        missing += missing_lines(g['name'], g['missing'])
    plateau = ['Return, last %d episodes (mean; per seed)' % last] if last > 0 else []
    header = ['Group', 'Change', 'Config', 'Seeds finished', 'Training success % (mean; per seed)',
              'Greedy success % (mean; per seed)', 'Reward average (mean; per seed)'] + plateau \
        + ['Episode MA20 first >= %g (per seed)' % threshold, 'Wall time per run (mean s)']
    lines = [markdown_table(header, rows), '',
             'Per-seed values are in the spec\'s seed order, finished runs only; %s: the '
             'moving average never reached %g, or no greedy evaluation.' % (DASH, threshold)]
    if missing:
        lines += ['', 'Missing runs:'] + missing
    return '\n'.join(lines) + '\n'
