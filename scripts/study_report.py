#!/usr/bin/env python3
"""Writes the learning-study table of a sweep: one row per group of the spec.

    scripts/study_report.py config/experiments/study.yaml [--out FILE] [--groups a,b]
        [--against GROUP]

Columns: change, config, seeds finished, training and greedy success, reward average, first
episode with MA20 >= 7 per seed, mean wall time per run. Default FILE:
<spec results>/learning_study_table.md. With --against GROUP, a second table compares every
group with that one seed by seed (study_against.py: the seeds meeting each of issue 16's bars,
the training-success difference with a paired t-test). Exit code 1 when no run is finished,
2 on a bad spec.
"""

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.report_format import write_spec_markdown  # noqa: E402
from ekf_dqn_experiments.run_results import finished_run_count  # noqa: E402
from ekf_dqn_experiments.study_against import against_markdown  # noqa: E402
from ekf_dqn_experiments.study_table import study_markdown  # noqa: E402
from ekf_dqn_experiments.sweep import load_spec  # noqa: E402
from ekf_dqn_learning.errors import ConfigError  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('spec', help='config/experiments/*.yaml')
    parser.add_argument('--out', default='',
                        help='output file (default: <results>/learning_study_table.md)')
    parser.add_argument('--root', default=ROOT, help='repository root the spec is relative to')
    parser.add_argument('--last', type=int, default=0,
                        help='also the mean return of the last N training episodes per run')
    parser.add_argument('--groups', default='',
                        help='comma-separated groups of the spec (default: all)')
    parser.add_argument('--against', default='',
                        help='a group of the spec to compare every group with, seed by seed')
    args = parser.parse_args(argv)
    try:
        spec = load_spec(args.spec, args.root)
    except ConfigError as exc:
        print('study_report: %s' % exc, file=sys.stderr)
        return 2
    if args.groups:
        wanted = args.groups.split(',')
        unknown = sorted(set(wanted) - {g.name for g in spec.groups})
        if unknown:
            print('study_report: no group %s in %s' % (', '.join(unknown), args.spec),
                  file=sys.stderr)
            return 2
        spec.groups = [g for g in spec.groups if g.name in wanted]
    if args.against and args.against not in {g.name for g in spec.groups}:
        print('study_report: --against %s is not a group of %s' % (args.against, args.spec),
              file=sys.stderr)
        return 2
    if finished_run_count(spec) == 0:
        print('study_report: no finished run under %s' % spec.runs_root, file=sys.stderr)
        return 1
    out = args.out or os.path.join(spec.results, 'learning_study_table.md')
    body = study_markdown(spec, last=args.last)
    if args.against:
        body += '\n' + against_markdown(spec, args.against)
    write_spec_markdown(out, 'Learning study', spec, body)
    print('wrote %s' % out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
