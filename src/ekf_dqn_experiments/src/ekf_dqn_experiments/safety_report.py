"""The people scenario (paper Section 6.4): the same greedy episodes with and without the
safety node, compared. Reads each condition's eval_episodes.csv. ROS-free."""

import csv
import math

from scipy import stats

CONDITIONS = ('safety_off', 'safety_on')


def read_episodes(path):
    with open(path, newline='') as stream:
        return list(csv.DictReader(stream))


def standing_hits(episode_rows, trajectory_rows, still=0.01):
    """Episodes that ended on a person while the robot stood (it moved less than `still`
    metres over its last tick): the person walked into it."""
    last = {}
    for r in trajectory_rows:
        last.setdefault(r['episode'], []).append((float(r['x']), float(r['y'])))
    count = 0
    for r in episode_rows:
        path = last.get(r['episode'], [])
        if int(r['hit_person']) and len(path) >= 2 and math.dist(path[-1], path[-2]) < still:
            count += 1
    return count


def condition_metrics(rows, trajectory_rows=()):
    n = len(rows)

    def count(col):
        return sum(int(r[col]) for r in rows)
    steps = [int(r['steps']) for r in rows]
    return {
        'episodes': n,
        'person_collisions': count('hit_person'),
        'wall_collisions': count('collision'),
        'successes': count('success'),
        'timeouts': count('timeout'),
        'success_rate': 100.0 * count('success') / n if n else math.nan,
        'mean_episode_s': sum(float(r['sim_s']) for r in rows) / n if n else math.nan,
        'mean_steps': sum(steps) / n if n else math.nan,
        'braked_episodes': count('safety_braked'),
        'braked_ticks': count('safety_braked_ticks'),
        'person_collisions_standing': standing_hits(rows, trajectory_rows),
    }


def fisher_p(a_events, a_n, b_events, b_n):
    """Two-sided Fisher exact test of two event rates."""
    return float(stats.fisher_exact([[a_events, a_n - a_events], [b_events, b_n - b_events]])[1])


def compare(off, on):
    """Relative change of person collisions and the success-rate change, with p-values."""
    reduction = (100.0 * (off['person_collisions'] - on['person_collisions'])
                 / off['person_collisions']) if off['person_collisions'] else math.nan
    return {
        'person_collision_reduction_pct': reduction,
        'person_collision_p': fisher_p(off['person_collisions'], off['episodes'],
                                       on['person_collisions'], on['episodes']),
        'success_change_points': on['success_rate'] - off['success_rate'],
        'success_p': fisher_p(off['successes'], off['episodes'], on['successes'],
                              on['episodes']),
        'goal_met': (reduction >= 90.0 and on['success_rate'] - off['success_rate'] >= -10.0)
        if not math.isnan(reduction) else None,
    }


def markdown(metrics, comparison):
    off, on = metrics['safety_off'], metrics['safety_on']
    rows = [('episodes', 'episodes', '%d'), ('collisions with people', 'person_collisions', '%d'),
            ('… of them with the robot standing', 'person_collisions_standing', '%d'),
            ('wall / obstacle collisions', 'wall_collisions', '%d'),
            ('timeouts', 'timeouts', '%d'), ('mission success', 'success_rate', '%.1f %%'),
            ('mean episode time (sim s)', 'mean_episode_s', '%.1f'),
            ('episodes in which the node braked', 'braked_episodes', '%d'),
            ('ticks braked', 'braked_ticks', '%d')]
    lines = ['| | safety node off | safety node on |', '|---|---|---|']
    for label, key, fmt in rows:
        lines.append('| %s | %s | %s |' % (label, fmt % off[key], fmt % on[key]))
    c = comparison
    r = c['person_collision_reduction_pct']
    reduction = ('n/a (none without it)' if math.isnan(r) else
                 '%.0f %% fewer' % r if r >= 0 else '%.0f %% more' % -r)
    goal = {True: 'met', False: 'not met', None: 'not measurable'}[c['goal_met']]
    lines += ['',
              '- Collisions with people: %s with the safety node (Fisher exact p = %.2g);'
              ' the paper reports about 50 %% fewer.' % (reduction, c['person_collision_p']),
              '- Mission success: %+.1f points (p = %.2g).'
              % (c['success_change_points'], c['success_p']),
              '- Goal (>= 90 %% fewer collisions with people, success down <= 10 points): %s.'
              % goal]
    return '\n'.join(lines)
