#!/usr/bin/env python3
"""Writes how steady a sweep's validation rounds are: one row per group of the spec.

    scripts/validation_rounds.py config/experiments/multiworld_sync2000.yaml [--from N] [--out FILE]

Per seed: the mean and the largest change in successes from one round to the next, the mean
score of the rounds from N episodes done on (default 200), and the round handed on. Default
FILE: <spec results>/validation_rounds.md. Exit code 1 when no run is finished, 2 on a bad spec.
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.spec_report_cli import spec_report_main  # noqa: E402
from ekf_dqn_experiments.validation_rounds import rounds_markdown  # noqa: E402


def main(argv=None):
    return spec_report_main(argv, __doc__, ROOT, 'validation_rounds.md',
                            'How steady the validation rounds are', rounds_markdown, 200,
                            'rounds from this many episodes done on make the later rounds\' '
                            'mean (default 200)')


if __name__ == '__main__':
    sys.exit(main())
