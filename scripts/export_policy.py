#!/usr/bin/env python3
"""Writes the policy file of a run's checkpoint: the weights and the config, no replay.

    scripts/export_policy.py runs/NAME/checkpoints/final.pt OUT.pt [--note TEXT]

A policy file is what `make demo POLICY=...` and learner_node's mode demo drive with
(ekf_dqn_learning.policy: loads with torch.load(weights_only=True)). Exit 0 when written,
2 when the checkpoint is missing or not one (named on stderr).
"""

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))

from ekf_dqn_learning.errors import LearnerError  # noqa: E402
from ekf_dqn_learning.policy import export_policy  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('checkpoint', help="a run's checkpoint (checkpoints/final.pt)")
    parser.add_argument('out', help='the policy file to write')
    parser.add_argument('--note', default='', help='stored in the file (how it was made)')
    args = parser.parse_args()
    try:
        policy = export_policy(args.checkpoint, args.out, note=args.note)
    except LearnerError as exc:
        print('export_policy: %s' % exc, file=sys.stderr)
        return 2
    print('policy: %s (%s, %d bytes, state %s)'
          % (args.out, policy.algorithm, os.path.getsize(args.out),
             ', '.join(policy.feature_names)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
