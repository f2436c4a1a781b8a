#!/usr/bin/env python3
"""What the safety node did, episode outcome by episode outcome: from the rosbag of one or
more evaluations (run.bag of a safety-suite cell), the share of control ticks per decision
of the node (clear, slowed, stopped, turning in place, backing away, fail-safe) and what
limited it (a camera person or an unlabelled sonar return), for the episodes that ended in
success, a timeout, a contact with a person or a wall collision.

    scripts/safety_breakdown.py RUN_DIR [RUN_DIR ...]

It answers "why did the robot time out with the node on": ticks stopped for a person who
stands beside the route read differently from ticks stopped for sonar returns off a wall.
"""
import argparse
import collections
import os
import sys

OUTCOMES = {1: 'success', 2: 'wall collision', 3: 'person contact', 4: 'timeout'}


def decision(reason):
    """The node's reason string reduced to a category ("stopped, sonar return", ...)."""
    for verb in ('slowed', 'stopped', 'turning in place', 'backing away'):
        if reason.startswith(verb):
            kind = 'sonar return' if 'sonar return' in reason else 'person'
            return '%s, %s' % (verb, kind)
    return 'clear' if reason in ('clear', 'released', '') else 'fail-safe: ' + reason


def episodes_of(bag_path):
    """Per episode: its outcome and a Counter of decision categories over its ticks (a
    decision and a tick are paired by their stamp, t_k)."""
    import rosbag

    reasons, ticks = {}, []
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=['safety/status', 'mission/status',
                                                       '/safety/status', '/mission/status']):
            stamp = msg.header.stamp.to_nsec()
            if topic.endswith('safety/status'):
                reasons[stamp] = msg.reason
            else:
                ticks.append((stamp, msg.episode, msg.done, msg.termination))
    out = collections.OrderedDict()
    for stamp, episode, done, termination in ticks:
        entry = out.setdefault(episode, {'outcome': None, 'ticks': collections.Counter()})
        if done:
            entry['outcome'] = OUTCOMES.get(termination, 'other')
        elif stamp in reasons:
            entry['ticks'][decision(reasons[stamp])] += 1
    return [e for e in out.values() if e['outcome']]


def table(episodes):
    by_outcome = collections.defaultdict(list)
    for e in episodes:
        by_outcome[e['outcome']].append(e['ticks'])
    categories = sorted({c for e in episodes for c in e['ticks']})
    lines = ['| outcome | episodes | ticks | ' + ' | '.join(categories) + ' |',
             '|---|---|---|' + '---|' * len(categories)]
    for outcome in sorted(by_outcome):
        total = collections.Counter()
        for ticks in by_outcome[outcome]:
            total.update(ticks)
        n = sum(total.values()) or 1
        lines.append('| %s | %d | %d | %s |' % (
            outcome, len(by_outcome[outcome]), sum(total.values()),
            ' | '.join('%.0f %%' % (100.0 * total[c] / n) for c in categories)))
    return '\n'.join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('run_dirs', nargs='+')
    args = parser.parse_args(argv)
    episodes = []
    for run_dir in args.run_dirs:
        bag = os.path.join(run_dir, 'run.bag')
        if not os.path.isfile(bag):
            print('safety_breakdown: no run.bag in %s' % run_dir, file=sys.stderr)
            return 1
        episodes += episodes_of(bag)
    print(table(episodes))
    return 0


if __name__ == '__main__':
    sys.exit(main())
