#!/usr/bin/env python3
"""Writes how a sweep's training episodes end: one row per group of the spec.

    scripts/episode_endings.py config/experiments/obstacle_study.yaml [--from N] [--out FILE]

Counts, over training episodes N onwards (default 50) of every finished run: successes,
contacts with a person, wall or obstacle collisions, step limits, and the rest. Default
FILE: <spec results>/episode_endings.md. Exit code 1 when no run is finished, 2 on a bad spec.
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.episode_endings import endings_markdown  # noqa: E402
from ekf_dqn_experiments.spec_report_cli import spec_report_main  # noqa: E402


def main(argv=None):
    return spec_report_main(argv, __doc__, ROOT, 'episode_endings.md',
                            'How training episodes end', endings_markdown, 50,
                            'first training episode counted (0-based, default 50)')


if __name__ == '__main__':
    sys.exit(main())
