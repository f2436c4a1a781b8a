#!/usr/bin/env python3
"""What the safety node did, episode outcome by episode outcome: from the rosbag of one or
more evaluations (run.bag of a safety-suite cell), the share of control ticks per decision
of the node (clear, slowed, stopped, turning in place, backing away, fail-safe) and what
limited it (a camera person or an unlabelled sonar return), for the episodes that ended in
success, a timeout, a contact with a person or a wall collision.

    scripts/safety_breakdown.py RUN_DIR [RUN_DIR ...]

It answers "why did the robot time out with the node on": ticks stopped for a person who
stands beside the route read differently from ticks stopped for sonar returns off a wall.
A second table says, for every episode that ended on a person, where that person was at the
touch (ground truth, logged for metrics: in front within the camera's half field of view,
beside, behind) and what the node did in the tick before. Given several runs, a third counts
the outcomes run by run, with the median of how close each run came to anyone.
"""
import argparse
import collections
import csv
import math
import os
import re
import statistics
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.records import yaw_of  # noqa: E402

OUTCOMES = {1: 'success', 2: 'wall collision', 3: 'person contact', 4: 'timeout'}
HALF_FOV_DEG = 28.5  # config/sensors.yaml's camera, 57 degrees
# Episodes whose fail-safe stopped the robot this many ticks or more (5 s in the default
# task): held, not slowed for a moment.
FAIL_SAFE_HELD = 10


def sector(bearing_deg):
    """Where a person is from the robot's heading: front, side or back."""
    b = abs(bearing_deg)
    return 'front' if b <= HALF_FOV_DEG else ('side' if b <= 135.0 else 'back')


def nearest_bearing(odom, people):
    """Bearing in degrees, from the robot's heading, of the person nearest the robot."""
    p, yaw = odom.pose.pose.position, yaw_of(odom.pose.pose.orientation)
    best = min(people.people, key=lambda h: math.hypot(h.position.x - p.x, h.position.y - p.y))
    bearing = math.atan2(best.position.y - p.y, best.position.x - p.x) - yaw
    return math.degrees(math.atan2(math.sin(bearing), math.cos(bearing)))


def decision(reason):
    """The node's reason string reduced to a category ("stopped, sonar return", ...)."""
    for verb in ('slowed', 'stopped', 'turning in place', 'turning away', 'backing away'):
        if reason.startswith(verb):
            kind = next((k for k in ('sonar return', 'blank view') if k in reason), 'person')
            return '%s, %s' % (verb, kind)
    if reason in ('clear', 'released', ''):
        return 'clear'
    # "no frame for 2.50 s": one category whatever the age.
    return 'fail-safe: ' + re.sub(r' for [0-9.]+ s', '', reason)


def episodes_of(bag_path):
    """Per episode: its outcome, a Counter of decision categories over its ticks (a decision
    and a tick are paired by their stamp, t_k) and, when it ended on a person, where they
    were and the node's decision of the tick before."""
    import rosbag

    reasons, ticks, odom, people = {}, [], {}, {}
    topics = ['safety/status', 'mission/status', 'ground_truth/odom', 'ground_truth/people']
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=topics + ['/' + t for t in topics]):
            stamp = msg.header.stamp.to_nsec()
            topic = topic.lstrip('/')
            if topic == 'safety/status':
                reasons[stamp] = msg.reason
            elif topic == 'mission/status':
                ticks.append((stamp, msg.episode, msg.done, msg.termination))
            elif topic == 'ground_truth/odom':
                odom[stamp] = msg
            else:
                people[stamp] = msg
    out = collections.OrderedDict()
    last = None
    for stamp, episode, done, termination in ticks:
        entry = out.setdefault(episode, {'outcome': None, 'ticks': collections.Counter(),
                                         'contact': None})
        if done:
            entry['outcome'] = OUTCOMES.get(termination, 'other')
            if termination == 3 and stamp in odom and stamp in people and people[stamp].people:
                entry['contact'] = (sector(nearest_bearing(odom[stamp], people[stamp])),
                                    decision(reasons.get(last, '')))
        elif stamp in reasons:
            entry['ticks'][decision(reasons[stamp])] += 1
            last = stamp
    return [e for e in out.values() if e['outcome']]


def contact_table(episodes):
    counts = collections.Counter(e['contact'] for e in episodes if e['contact'])
    lines = ['| the person was | the node in the tick before | contacts |', '|---|---|---|']
    for (where, what), n in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
        lines.append('| %s | %s | %d |' % (where, what, n))
    return '\n'.join(lines)


def median_min_separation(run_dir):
    """The median over a run's evaluation episodes of the closest it came to anyone (m,
    eval_episodes.csv), or None without that file."""
    path = os.path.join(run_dir, 'eval_episodes.csv')
    if not os.path.isfile(path):
        return None
    with open(path) as stream:
        values = [float(r['min_person_separation']) for r in csv.DictReader(stream)]
    return statistics.median(values) if values else None


def run_table(per_run):
    """Outcomes run by run (one policy seed each in a suite cell): whether a few policies
    make most of a cell's timeouts, and how close each passes people."""
    kinds = sorted(set(OUTCOMES.values()))
    lines = ['| run | episodes | ' + ' | '.join(kinds) + ' | median min. separation (m) |',
             '|---|---|' + '---|' * len(kinds) + '---|']
    for run_dir, episodes in per_run:
        counts = collections.Counter(e['outcome'] for e in episodes)
        median = median_min_separation(run_dir)
        lines.append('| %s | %d | %s | %s |' % (
            run_dir.rstrip('/'), len(episodes), ' | '.join(str(counts[k]) for k in kinds),
            '-' if median is None else '%.2f' % median))
    return '\n'.join(lines)


def table(episodes):
    by_outcome = collections.defaultdict(list)
    for e in episodes:
        by_outcome[e['outcome']].append(e['ticks'])
    categories = sorted({c for e in episodes for c in e['ticks']})
    lines = ['| outcome | episodes | ticks | held fail-safe >= %d ticks | ' % FAIL_SAFE_HELD
             + ' | '.join(categories) + ' |',
             '|---|---|---|---|' + '---|' * len(categories)]
    for outcome in sorted(by_outcome):
        total = collections.Counter()
        held = 0
        for ticks in by_outcome[outcome]:
            total.update(ticks)
            held += sum(n for c, n in ticks.items() if c.startswith('fail-safe')) >= FAIL_SAFE_HELD
        n = sum(total.values()) or 1
        lines.append('| %s | %d | %d | %d | %s |' % (
            outcome, len(by_outcome[outcome]), sum(total.values()), held,
            ' | '.join('%.0f %%' % (100.0 * total[c] / n) for c in categories)))
    return '\n'.join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('run_dirs', nargs='+')
    args = parser.parse_args(argv)
    episodes, per_run = [], []
    for run_dir in args.run_dirs:
        bag = os.path.join(run_dir, 'run.bag')
        if not os.path.isfile(bag):
            print('safety_breakdown: no run.bag in %s' % run_dir, file=sys.stderr)
            return 1
        these = episodes_of(bag)
        episodes += these
        per_run.append((run_dir, these))
    print(table(episodes))
    if any(e['contact'] for e in episodes):
        print()
        print(contact_table(episodes))
    if len(per_run) > 1:
        print()
        print(run_table(per_run))
    return 0


if __name__ == '__main__':
    sys.exit(main())
