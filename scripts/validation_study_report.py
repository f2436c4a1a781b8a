#!/usr/bin/env python3
"""Writes the validation study: the final network against the validation-selected one.

    scripts/validation_study_report.py config/experiments/validation_study.yaml [--out FILE]

Also writes the spec's usual study table (learning_study_table.md) beside it. Default FILE:
<spec results>/validation_study.md. Exit code 1 when no seed is finished in both groups, 2 on
a bad spec.
"""

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))

import study_report  # noqa: E402

from ekf_dqn_experiments.sweep import load_spec  # noqa: E402
from ekf_dqn_experiments.validation_study import paired_seeds, validation_study_markdown  # noqa: E402,E501
from ekf_dqn_learning.errors import ConfigError  # noqa: E402

INTRO = """Written by `scripts/validation_study_report.py %s` from the runs of
`scripts/experiments.py %s --jobs 2`. Both groups are EKF-DQN(1) with the default recipe on
the same study seeds; the selected group also drives greedy validation rounds (config
`study/select_by_validation.yaml`: after episode 50, every 10 episodes and after the last, 10
greedy episodes a round, the same ones every round) and is evaluated with the best round's
network (most successes, then the higher mean return, then the later round; the rule was fixed
before the runs). Both are evaluated on the same 20 greedy evaluation episodes per seed, which
no validation round drives.

"""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('spec', help='config/experiments/validation_study.yaml')
    parser.add_argument('--out', default='', help='default: <results>/validation_study.md')
    parser.add_argument('--root', default=ROOT, help='repository root the spec is relative to')
    args = parser.parse_args(argv)
    try:
        spec = load_spec(args.spec, args.root)
    except ConfigError as exc:
        print('validation_study_report: %s' % exc, file=sys.stderr)
        return 2
    if not paired_seeds(spec, 'final', 'selected'):
        print('validation_study_report: no seed finished in both groups under %s'
              % spec.runs_root, file=sys.stderr)
        return 1
    out = args.out or os.path.join(spec.results, 'validation_study.md')
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    spec_name = os.path.relpath(spec.path, args.root)
    text = ('# Validation study: the final network or the best validated one\n\n'
            + INTRO % (spec_name, spec_name) + validation_study_markdown(spec))
    tmp = out + '.tmp'
    with open(tmp, 'w') as stream:
        stream.write(text)
    os.replace(tmp, out)
    return study_report.main([args.spec, '--root', args.root])


if __name__ == '__main__':
    sys.exit(main())
