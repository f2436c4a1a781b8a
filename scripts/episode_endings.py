#!/usr/bin/env python3
"""Writes how a sweep's training episodes end: one row per group of the spec.

    scripts/episode_endings.py config/experiments/obstacle_study.yaml [--from N] [--out FILE]

Counts, over training episodes N onwards (default 50) of every finished run: successes,
contacts with a person, wall or obstacle collisions, step limits, and the rest. Default
FILE: <spec results>/episode_endings.md. Exit code 1 when no run is finished, 2 on a bad spec.
"""

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.episode_endings import endings_markdown  # noqa: E402
from ekf_dqn_experiments.report_format import write_spec_markdown  # noqa: E402
from ekf_dqn_experiments.run_results import finished_run_count  # noqa: E402
from ekf_dqn_experiments.sweep import load_spec  # noqa: E402
from ekf_dqn_learning.errors import ConfigError  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('spec', help='config/experiments/*.yaml')
    parser.add_argument('--from', dest='first', type=int, default=50,
                        help='first training episode counted (0-based, default 50)')
    parser.add_argument('--out', default='',
                        help='output file (default: <results>/episode_endings.md)')
    parser.add_argument('--root', default=ROOT, help='repository root the spec is relative to')
    args = parser.parse_args(argv)
    if args.first < 0:
        parser.error('--from must be >= 0')
    try:
        spec = load_spec(args.spec, args.root)
    except ConfigError as exc:
        print('episode_endings: %s' % exc, file=sys.stderr)
        return 2
    if finished_run_count(spec) == 0:
        print('episode_endings: no finished run under %s' % spec.runs_root, file=sys.stderr)
        return 1
    out = args.out or os.path.join(spec.results, 'episode_endings.md')
    write_spec_markdown(out, 'How training episodes end', spec,
                        endings_markdown(spec, args.first))
    print('wrote %s' % out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
