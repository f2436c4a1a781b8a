#!/usr/bin/env python3
"""The safety node's parameter study in one table: for every variant (a suite of
config/experiments/safety_study/, run by scripts/safety_suite.py), per scenario, all contacts
with people and robot-caused contacts off -> on, and the change of mission success, against
issue 20's goal (all contacts >= 50 % fewer, robot-caused >= 90 % fewer, success down
<= 10 points). Writes docs/results/safety_study/study.md.

    scripts/safety_study_report.py [VARIANT ...]     (default: every variant with results)
"""
import argparse
import glob
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STUDY = os.path.join(ROOT, 'config', 'experiments', 'safety_study')
RESULTS = os.path.join(ROOT, 'docs', 'results', 'safety_study')
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.safety_suite import load_suite  # noqa: E402


def goal_met(cell):
    """(all contacts, robot-caused, success) goals met for one scenario, from the suite's own
    comparison (a reduction is None where there was nothing to reduce: met if none is left)."""
    c, on = cell['comparison'], cell['safety_on']

    def fewer(key, count, pct):
        return on[count] == 0 if c[key] is None else c[key] >= pct
    return (fewer('person_contact_reduction_pct', 'person_contacts', 50.0),
            fewer('robot_caused_reduction_pct', 'robot_caused_contacts', 90.0),
            c['success_change_points'] >= -10.0)


def variant_rows(name, data):
    rows, met = [], 0
    for scenario, cell in data['scenarios'].items():
        off, on = cell['safety_off'], cell['safety_on']
        goals = goal_met(cell)
        met += all(goals)
        mark = ''.join('y' if g else 'n' for g in goals)
        rows.append('| %s | %s | %d → %d | %d → %d | %.0f → %.0f %% | %d | %.1f | %s |' % (
            name, scenario, off['person_contacts'], on['person_contacts'],
            off['robot_caused_contacts'], on['robot_caused_contacts'], off['success_rate'],
            on['success_rate'], on['timeouts'], on['mean_episode_s'], mark))
    return rows, met, len(data['scenarios'])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('variants', nargs='*')
    args = parser.parse_args(argv)
    names = args.variants or sorted(
        os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(STUDY, '*.yaml')))
    lines = ['# The safety node study (study seeds 100-102, policy trained on the empty track)',
             '', 'Written by `%s`, from each variant\'s ' % ' '.join(
                 ['scripts/safety_study_report.py'] + list(args.variants)) +
             '`docs/results/safety_study/VARIANT/safety_suite.json` (`scripts/safety_suite.py '
             'config/experiments/safety_study/VARIANT.yaml`). Each cell pools 3 seeds x 10 '
             'episodes. Goals (all contacts >= 50 % fewer, robot-caused >= 90 % fewer, '
             'success down <= 10 points): y / n in that order.', '']
    summary = []
    lines += ['| variant | scenario | contacts off → on | robot-caused off → on | success off → on '
              '| timeouts on | mean episode on (s) | goals |', '|---|---|---|---|---|---|---|---|']
    for name in names:
        path = os.path.join(RESULTS, name, 'safety_suite.json')
        if not os.path.isfile(path):
            print('safety_study_report: %s has no results yet (%s)' % (name, path),
                  file=sys.stderr)
            continue
        with open(path) as stream:
            data = json.load(stream)
        what = load_suite(os.path.join(STUDY, name + '.yaml'), ROOT).description or name
        rows, met, total = variant_rows(name, data)
        lines += rows
        summary.append('- `%s` (%s): every goal met in %d of %d scenarios.'
                       % (name, what, met, total))
    text = '\n'.join(lines + [''] + summary) + '\n'
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, 'study.md'), 'w') as stream:
        stream.write(text)
    print(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
