"""The run report: a run folder's run.bag and CSVs -> report/ with PNGs, report.json and a
static index.html (scripts/run_report_bag.py, `make report RUN=name`).

What cannot be drawn (a topic missing from the bag, a bag cut short, a world file that
changed) is said in the report's notes and on stderr; everything else is still drawn.
"""

import json
import os

import numpy as np

from ekf_dqn_learning.metrics import json_safe

from . import episodes as episode_split
from . import estimation_error, records
from .bag_reader import read_bag
from .figure_errors import plot_errors, plot_nees
from .figure_map import plot_episode_map
from .figure_scores import plot_score_curve
from .html_page import termination, write_index
from .run_folder import RunFolder


def _slice(table, start, end):
    if table is None:
        return None
    keep = (table['t'] >= start) & (table['t'] <= end)
    return {k: v[keep] for k, v in table.items()}


class BagTopics:
    """The bag's topics as records, and the notes about the ones that are missing."""

    def __init__(self, reading, enu):
        self.notes = []
        present = set(reading.messages)
        no_safety_node = not present & set(records.SAFETY_TOPICS)
        for topic, draws in records.TOPICS.items():
            if topic in present:
                continue
            if topic in records.SAFETY_TOPICS and no_safety_node:
                continue
            self.notes.append('topic %s is not in the bag: not drawn: %s' % (topic, draws))
        if no_safety_node:
            self.notes.append('neither safety/status nor cmd_vel is in the bag: the run had no '
                              'safety node (or they were not recorded), so no intervention is '
                              'drawn')

        def get(topic, convert, *args):
            return convert(reading.topic(topic), *args) if topic in present else None

        self.mission = get('mission/status', records.mission) or []
        self.truth = get('ground_truth/odom', records.poses)
        self.ekf = get('ekf/odom', records.poses)
        self.gps = get('gps/fix', records.gps_fixes, enu)
        self.predictions = get('ekf/prediction', records.predictions)
        self.nav = get('nav/cmd_vel', records.commands) or {}
        self.cmd = get('cmd_vel', records.commands) or {}
        self.safety = get('safety/status', records.safety) or {}
        self.summaries = get('learner/episode', records.summaries) or []


def build_report(bag_path, run_dir, out_dir, worlds_dir, episodes_text=None, world_file=None,
                 log=None):
    """Writes the report into out_dir and returns its dict (also saved as report.json).

    Raises RunFolderError / BagError (nothing can be reported) and ValueError (a bad
    --episodes); `log(sentence)` receives every note as it is found.
    """
    folder = RunFolder(run_dir)
    enu = folder.enu()
    world, world_path = folder.world(worlds_dir, world_file)
    reading = read_bag(bag_path, topics=list(records.TOPICS))
    topics = BagTopics(reading, enu)
    notes = folder.warnings + reading.warnings + topics.notes
    walkers = [p for p in (world or {}).get('people') or []
               if isinstance(p, dict) and p.get('mode', 'static') != 'static']
    if walkers:
        notes.append('people positions are not recorded in the bag: the maps show the path '
                     'of each walking person (%s) from the world file (dotted) and its first '
                     'waypoint' % ', '.join(str(p.get('name', '?')) for p in walkers))
    bag_episodes = episode_split.split(topics.mission)
    notes += episode_split.match(bag_episodes, topics.summaries, folder.rows)
    by_csv = {e.csv_episode: e for e in bag_episodes if e.csv_episode is not None}
    if episodes_text:
        chosen = episode_split.parse_choice(episodes_text, folder.rows, set(by_csv))
        why = {n: 'chosen' for n in chosen}
    else:
        chosen = episode_split.default_choice(folder.rows, set(by_csv))
        why = _default_reasons(folder.rows, chosen)
        if not chosen:
            notes.append('no episode of episodes.csv is in the bag: no episode is drawn')
    for note in notes:
        if log:
            log(note)
    os.makedirs(out_dir, exist_ok=True)
    row_of = {int(r['episode']): r for r in folder.rows}
    sections = [_episode(out_dir, n, why[n], row_of[n], by_csv[n], topics, world)
                for n in chosen]
    plot_score_curve(os.path.join(out_dir, 'scores.png'), 'Score per episode: %s' % folder.name,
                     folder.rows, chosen)
    report = {'run': {'name': folder.name, 'facts': _run_facts(folder, bag_path, world_path,
                                                               reading, bag_episodes)},
              'rows': folder.rows, 'totals': _totals(folder.rows), 'notes': notes,
              'score_figure': 'scores.png', 'episodes': sections}
    write_index(os.path.join(out_dir, 'index.html'), report)
    with open(os.path.join(out_dir, 'report.json'), 'w') as stream:
        json.dump(json_safe({k: v for k, v in report.items() if k != 'rows'}), stream, indent=2)
        stream.write('\n')
    return report


def _default_reasons(rows, chosen):
    if not chosen:
        return {}
    present = [r for r in rows if int(r['episode']) in chosen]
    best = max(present, key=lambda r: (float(r['return']), -int(r['episode'])))
    reasons = {}
    for n, word in ((chosen[0], 'first'), (int(best['episode']), 'best'), (chosen[-1], 'last')):
        reasons[n] = reasons[n] + ', ' + word if n in reasons else word
    return reasons


def _totals(rows):
    returns = [float(r['return']) for r in rows]
    successes = sum(int(float(r['success'])) for r in rows)
    return {'episodes': len(rows), 'successes': successes,
            'success_rate_percent': 100.0 * successes / len(rows) if rows else None,
            'mean_return': float(np.mean(returns)) if rows else None,
            'best_return': max(returns) if rows else None}


def _run_facts(folder, bag_path, world_path, reading, bag_episodes):
    config = folder.config
    learned = sum(1 for e in bag_episodes if e.csv_episode is not None)
    # A demo's (make demo) rows are greedy episodes driven by a trained policy.
    demo = (folder.summary or {}).get('mode') == 'demo'
    facts = [('run folder', os.path.abspath(folder.path)),
             ('algorithm', config.get('algorithm', 'unknown')),
             ('seed', (config.get('run') or {}).get('seed', 'unknown')),
             ('state source', (config.get('features') or {}).get('source', 'unknown')),
             ('world', world_path or 'unknown'),
             ('bag', '%s (%d bytes%s)' % (os.path.abspath(bag_path), os.path.getsize(bag_path),
                                          ', re-indexed' if reading.reindexed else '')),
             ('episodes in the bag', '%d (%d of them %s episodes of episodes.csv)'
              % (len(bag_episodes), learned, 'demo (greedy)' if demo else 'training'))]
    if demo:
        facts.append(('policy', folder.summary.get('policy') or 'unknown'))
    if folder.summary:
        facts.append(('run status', folder.summary.get('status', 'unknown')))
    return facts


def _position_at(stamps, *tables):
    """(x, y) of each stamp from the first table that has it (truth, then the estimate)."""
    out = []
    for t in stamps:
        for table in tables:
            if table is None:
                continue
            hit = np.flatnonzero(table['t'] == t)
            if hit.size:
                out.append((float(table['x'][hit[0]]), float(table['y'][hit[0]])))
                break
    return out


def _interventions(topics, start, end):
    """Stamps where the safety node stopped (its status: braking) or slowed the robot (the
    base's command smaller than the learner's without braking)."""
    stopped = sorted(t for t, (braking, _) in topics.safety.items()
                     if braking and start <= t <= end)
    slowed = []
    for t, (v, w) in topics.cmd.items():
        if not start <= t <= end or t not in topics.nav or t in stopped:
            continue
        nav_v, nav_w = topics.nav[t]
        if (abs(v), abs(w)) != (abs(nav_v), abs(nav_w)) and abs(v) <= abs(nav_v) \
                and abs(w) <= abs(nav_w):
            slowed.append(t)
    return stopped, sorted(slowed)


def _episode(out_dir, n, why, row, bag_episode, topics, world):
    start, end = bag_episode.start, bag_episode.end
    truth = _slice(topics.truth, start, end)
    ekf = _slice(topics.ekf, start, end)
    gps = _slice(topics.gps, start, end)
    predictions = _slice(topics.predictions, start, end)
    stopped, slowed = _interventions(topics, start, end)
    contacts = [(xy[0], xy[1], kind) for (tick, kind) in bag_episode.contacts()
                for xy in _position_at([tick['t']], truth, ekf)]
    layers = {'truth': truth, 'gps': gps, 'ekf': ekf, 'predictions': predictions,
              'stopped': [xy + ('',) for xy in _position_at(stopped, truth, ekf)],
              'slowed': [xy + ('',) for xy in _position_at(slowed, truth, ekf)],
              'contacts': contacts}
    last = bag_episode.ticks[-1]
    title = 'Episode %d: return %.3f, %s' % (n, float(row['return']), termination(row))
    figures = [('map_episode_%d.png' % n, 'map of episode %d' % n)]
    plot_episode_map(os.path.join(out_dir, figures[0][0]), title, world, layers)
    facts = [('steps', int(row['steps'])), ('return', '%.3f' % float(row['return'])),
             ('termination', termination(row)),
             ('termination in the bag', last['reason'] or ('none: the episode did not end'
                                                           if not last['done'] else '')),
             ('targets reached', int(row['targets_reached'])),
             ('braked ticks (episodes.csv)', int(row['safety_braked_ticks'])),
             ('ticks stopped / slowed by the safety node (bag)', '%d / %d'
              % (len(stopped), len(slowed))),
             ('contacts', len(contacts)),
             ('GPS fixes', len(gps['t']) if gps is not None else 'not in the bag'),
             ('time in the bag', '%.3f s' % ((end - start) * 1e-9))]
    notes, stats = [], None
    err = estimation_error.errors(ekf, truth) if ekf is not None and truth is not None else None
    if err is not None and len(err['t']):
        figures += [('errors_episode_%d.png' % n, 'EKF error of episode %d' % n),
                    ('nees_episode_%d.png' % n, 'NEES of episode %d' % n)]
        plot_errors(os.path.join(out_dir, figures[1][0]),
                    'Episode %d: EKF error against ground truth, ±2σ' % n, err)
        plot_nees(os.path.join(out_dir, figures[2][0]), 'Episode %d: NEES' % n, err)
        stats = estimation_error.summary(err)
        low, high = estimation_error.nees_band()
        facts += [('EKF position RMSE', '%.3f m' % stats['rmse_position']),
                  ('EKF heading RMSE', '%.2f deg' % stats['rmse_yaw_deg']),
                  ('ticks within ±2σ (x / y / heading)', '%.0f %% / %.0f %% / %.0f %%'
                   % (100 * stats['within_2sigma_x'], 100 * stats['within_2sigma_y'],
                      100 * stats['within_2sigma_yaw'])),
                  ('mean NEES (ideal %d)' % estimation_error.NEES_DOF,
                   '%.2f' % stats['mean_nees']),
                  ('ticks with NEES in [%.2f, %.2f]' % (low, high),
                   '%.0f %%' % (100 * stats['nees_in_band']))]
    else:
        lacking = [topic for topic, table in (('ekf/odom', ekf), ('ground_truth/odom', truth))
                   if table is None or not len(table['t'])]
        notes.append('no EKF error figures: ' + (
            'the bag lacks %s for this episode' % ' and '.join(lacking) if lacking else
            'no EKF estimate has the stamp of a ground-truth pose'))
    return {'episode': n, 'why': why, 'facts': facts, 'figures': figures, 'notes': notes,
            'ekf': stats, 'contacts': len(contacts), 'stopped': len(stopped),
            'slowed': len(slowed)}
