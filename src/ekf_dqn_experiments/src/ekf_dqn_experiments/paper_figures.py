"""Draws the paper's Figures 9-12 from a sweep's finished runs (write_figures).
Figure 9 is the score of the EKF-DQN s_{k+1} run with the median reward average
(representative_run), Figure 10 the MA20 bands over the seeds of DQN and EKF-DQN, Figure 11
Q-learning's mean score, Figure 12 the first successful greedy episode of a run
(successful_greedy_episode) over its world file (load_world); each figure comes back with its
caption, or with the reason it is missing. ROS-free.
"""

import math
import os

import yaml

from ekf_dqn_learning.plots import plot_scores

from .paper_plots import plot_mean_scores, plot_seed_bands, plot_trajectory
from .run_results import (MA20_THRESHOLD, TABLE2_GROUPS, float_or_nan, load_results,
                          read_csv_rows)
from .stats import PAPER_QLEARNING_PLATEAU

DEFAULT_WORLD = 'track'   # launch/navigation.launch's default world


def representative_run(results):
    """The run with the median reward average (the lower one of the middle two), or None."""
    if results is None or not results.runs:
        return None
    ordered = sorted(results.runs, key=lambda r: (r.reward_average, r.seed))
    return ordered[(len(ordered) - 1) // 2]


def successful_greedy_episode(run_dir):
    """(episode, [(x, y)], [(gps_x, gps_y)]) of the first successful greedy episode, or None."""
    episodes = read_csv_rows(os.path.join(run_dir, 'eval_episodes.csv'))
    wins = [int(row['episode']) for row in episodes if float_or_nan(row['success']) == 1.0]
    if not wins:
        return None
    rows = [row for row in read_csv_rows(os.path.join(run_dir, 'eval_trajectory.csv'))
            if int(row['episode']) == wins[0]]
    if not rows:
        return None
    rows.sort(key=lambda row: int(row['step']))
    xy = [(float_or_nan(r['x']), float_or_nan(r['y'])) for r in rows]
    gps = [(float_or_nan(r['gps_x']), float_or_nan(r['gps_y'])) for r in rows]
    gps = [p for p in gps if all(math.isfinite(c) for c in p)]
    return wins[0], xy, gps


def load_world(path):
    """The world file's dict, or None when it is missing or unreadable."""
    try:
        with open(path) as stream:
            world = yaml.safe_load(stream)
    except (OSError, yaml.YAMLError):
        return None
    return world if isinstance(world, dict) else None


FIGURES = ('fig9_ekf_dqn_p1.png', 'fig10_ma20.png', 'fig11_qlearning.png',
           'fig12_trajectory.png')


def write_figures(spec, out_dir, worlds_dir, threshold=MA20_THRESHOLD):
    """Figures 9-12 into out_dir; {file name: {'path', 'caption'} or {'missing': reason}}."""
    os.makedirs(out_dir, exist_ok=True)
    results = load_results(spec, ('qlearning',) + TABLE2_GROUPS, threshold)
    figures = {}

    run = representative_run(results['ekf_dqn_p1'])
    name = FIGURES[0]
    if run is None:
        figures[name] = {'missing': 'no finished ekf_dqn_p1 run'}
    else:
        plot_scores(run.returns, os.path.join(out_dir, name),
                    title='%s, seed %d: score per episode'
                    % (results['ekf_dqn_p1'].label, run.seed))
        figures[name] = {'caption': 'Figure 9: score per episode and MA20 of %s seed %d (the '
                         'run with the median reward average, %.2f).'
                         % (results['ekf_dqn_p1'].label, run.seed, run.reward_average)}

    name = FIGURES[1]
    curves = {results[n].label: [r.returns for r in results[n].runs]
              for n in TABLE2_GROUPS if results[n] is not None and results[n].runs}
    if not curves:
        figures[name] = {'missing': 'no finished DQN / EKF-DQN run'}
    else:
        plot_seed_bands(curves, os.path.join(out_dir, name),
                        title='Moving average (MA20) of the score')
        absent = [n for n in TABLE2_GROUPS if results[n] is None or not results[n].runs]
        figures[name] = {'caption': 'Figure 10: MA20 of the score, mean over seeds, band = '
                         'min-max over seeds (%s).' % ', '.join(
                             '%s: %d seeds' % (label, len(c)) for label, c in curves.items())
                         + (' Missing: %s.' % ', '.join(absent) if absent else '')}

    name = FIGURES[2]
    q = results['qlearning']
    if q is None or not q.runs:
        figures[name] = {'missing': 'no finished qlearning run'}
    else:
        plot_mean_scores([r.returns for r in q.runs], os.path.join(out_dir, name),
                         title='%s: score per episode' % q.label,
                         reference=(PAPER_QLEARNING_PLATEAU,
                                    "the paper's Figure 11 plateau (about %g)"
                                    % PAPER_QLEARNING_PLATEAU))
        figures[name] = {'caption': 'Figure 11: %s score per episode, mean over %d seeds, '
                         'and its MA20; dashed: the level the paper\'s Figure 11 levels off '
                         'at (about %g, read off the figure).'
                         % (q.label, len(q.runs), PAPER_QLEARNING_PLATEAU)}

    name = FIGURES[3]
    figures[name] = {'missing': 'no successful greedy episode in any finished run'}
    for group_name in ('ekf_dqn_p1', 'ekf_dqn_p2', 'dqn', 'qlearning'):
        res = results[group_name]
        found = None
        for run in (res.runs if res is not None else []):
            found = successful_greedy_episode(run.run_dir)
            if found is not None:
                break
        if found is None:
            continue
        episode, xy, gps = found
        world_name = res.group.world or DEFAULT_WORLD
        world = load_world(os.path.join(worlds_dir, world_name + '.yaml'))
        plot_trajectory(world or {}, xy, gps, os.path.join(out_dir, name),
                        title='%s seed %d, greedy episode %d' % (res.label, run.seed, episode + 1))
        figures[name] = {'caption': 'Figure 12: greedy episode %d (successful) of %s seed %d '
                         'over the world %s: state-source path (line) and GPS fixes (dots).'
                         % (episode + 1, res.label, run.seed, world_name)
                         + ('' if world else ' World file missing: map not drawn.')}
        break
    for name, entry in figures.items():
        if 'caption' in entry:
            entry['path'] = os.path.join(out_dir, name)
    return figures
