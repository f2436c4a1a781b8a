#!/usr/bin/env python3
"""The safety node's parameter study in one table: for every variant (a suite of
config/experiments/safety_study/, run by scripts/safety_suite.py), per scenario, all contacts
with people and robot-caused contacts off -> on, and the change of mission success, against
issue 20's goal (all contacts >= 50 % fewer, robot-caused >= 90 % fewer, success down
<= 10 points). Writes docs/results/safety_study/study.md.

    scripts/safety_study_report.py [--study NAME] [VARIANT ...]
        (default study: safety_study; default variants: every one with results)

A study NAME is a folder config/experiments/NAME/ of suite specs and its results
docs/results/NAME/VARIANT/; the table goes to docs/results/NAME/study.md.
"""
import argparse
import glob
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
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
    parser.add_argument('--study', default='safety_study',
                        help='folder of config/experiments/ holding the variants')
    parser.add_argument('variants', nargs='*')
    args = parser.parse_args(argv)
    study = os.path.join(ROOT, 'config', 'experiments', args.study)
    results = os.path.join(ROOT, 'docs', 'results', args.study)
    if not os.path.isdir(study):
        print('safety_study_report: no study folder %s' % study, file=sys.stderr)
        return 2
    names = args.variants or sorted(
        os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(study, '*.yaml')))
    command = ['scripts/safety_study_report.py'] + (
        ['--study', args.study] if args.study != 'safety_study' else []) + list(args.variants)
    lines = ['# The safety node study `%s` (policies trained on the empty track)' % args.study,
             '', 'Written by `%s`, from each variant\'s ' % ' '.join(command) +
             '`docs/results/%s/VARIANT/safety_suite.json` (`scripts/safety_suite.py '
             'config/experiments/%s/VARIANT.yaml`). Each cell pools every seed of the policy '
             'x its scenario\'s episodes. Goals (all contacts >= 50 %% fewer, robot-caused '
             '>= 90 %% fewer, success down <= 10 points): y / n in that order.'
             % (args.study, args.study), '']
    summary = []
    lines += ['| variant | scenario | contacts off → on | robot-caused off → on | success off → on '
              '| timeouts on | mean episode on (s) | goals |', '|---|---|---|---|---|---|---|---|']
    for name in names:
        path = os.path.join(results, name, 'safety_suite.json')
        if not os.path.isfile(path):
            print('safety_study_report: %s has no results yet (%s)' % (name, path),
                  file=sys.stderr)
            continue
        with open(path) as stream:
            data = json.load(stream)
        what = load_suite(os.path.join(study, name + '.yaml'), ROOT).description or name
        rows, met, total = variant_rows(name, data)
        lines += rows
        summary.append('- `%s` (%s): every goal met in %d of %d scenarios.'
                       % (name, what, met, total))
    text = '\n'.join(lines + [''] + summary) + '\n'
    os.makedirs(results, exist_ok=True)
    with open(os.path.join(results, 'study.md'), 'w') as stream:
        stream.write(text)
    print(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
