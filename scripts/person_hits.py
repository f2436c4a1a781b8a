#!/usr/bin/env python3
"""Where the robot was hit: for every evaluation episode of RUN_DIR that ended on a person,
the nearest walker at the last tick, its bearing from the robot's heading (front: within the
camera's half field of view, else side/back) and whether the robot moved over that tick.

    scripts/person_hits.py RUN_DIR [--world config/worlds/track_people.yaml] [--period 0.5]

Walkers' positions are the world file's closed-form paths, so this holds for blind people
(people_yield false) only.
"""
import argparse
import collections
import csv
import math
import os
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HALF_FOV_DEG = 28.5


def position(person, t):
    path = person['path']
    if person.get('mode', 'static') == 'static' or len(path) < 2:
        return tuple(path[0])
    pts = list(path) + ([path[0]] if person['mode'] == 'loop' else [])
    legs = [math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1)]
    total = sum(legs)
    s = person.get('phase', 0.0) + person['speed'] * t
    if person['mode'] == 'loop':
        s %= total
    else:
        s %= 2 * total
        s = 2 * total - s if s > total else s
    for i, length in enumerate(legs):
        if s <= length or i == len(legs) - 1:
            a = min(1.0, s / length) if length > 0 else 0.0
            return (pts[i][0] + a * (pts[i + 1][0] - pts[i][0]),
                    pts[i][1] + a * (pts[i + 1][1] - pts[i][1]))
        s -= length
    return tuple(pts[-1])


def breakdown(run_dir, world, period):
    """Counter of (walker, front | side/back, moving | standing) over the episodes of
    run_dir that ended on a person. Raises OSError when the run's CSVs are missing."""
    with open(world) as f:
        people = yaml.safe_load(f)['people']
    with open(os.path.join(run_dir, 'eval_episodes.csv')) as f:
        episodes = {r['episode']: r for r in csv.DictReader(f)}
    steps = collections.defaultdict(list)
    with open(os.path.join(run_dir, 'eval_trajectory.csv')) as f:
        for r in csv.DictReader(f):
            steps[r['episode']].append(r)
    counts = collections.Counter()
    for episode, rows in steps.items():
        if episodes[episode]['hit_person'] != '1' or len(rows) < 2:
            continue
        last, before = rows[-1], rows[-2]
        x, y, yaw = float(last['x']), float(last['y']), float(last['yaw'])
        t = int(last['step']) * period
        nearest = min(people, key=lambda p: math.dist((x, y), position(p, t)))
        px, py = position(nearest, t)
        bearing = (math.degrees(math.atan2(py - y, px - x) - yaw) + 180) % 360 - 180
        moved = math.dist((x, y), (float(before['x']), float(before['y']))) >= 0.01
        counts[(nearest['name'], 'front' if abs(bearing) <= HALF_FOV_DEG else 'side/back',
                'moving' if moved else 'standing')] += 1
    return counts


def table(columns):
    """Markdown table of several breakdowns: {column title: Counter}."""
    keys = sorted(set().union(*columns.values()))
    lines = ['| walker | where | robot | %s |' % ' | '.join(columns),
             '|---|---|---|' + '---|' * len(columns)]
    for key in keys:
        lines.append('| %s | %s | %s | %s |' % (key + (' | '.join(
            str(c.get(key, 0)) for c in columns.values()),)))
    return '\n'.join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('run_dir')
    ap.add_argument('--world', default=os.path.join(ROOT, 'config', 'worlds',
                                                    'track_people.yaml'))
    ap.add_argument('--period', type=float, default=0.5, help='control tick, s')
    args = ap.parse_args()
    try:
        counts = breakdown(args.run_dir, args.world, args.period)
    except OSError as e:
        sys.exit('person_hits: %s' % e)
    print(table({'episodes': counts}))


if __name__ == '__main__':
    main()
