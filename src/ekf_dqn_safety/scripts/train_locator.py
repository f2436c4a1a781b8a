#!/usr/bin/env python3
"""Makes the column model ColumnLocator runs: datasets, fine-tuning, ONNX export, metrics.

  src/ekf_dqn_safety/scripts/train_locator.py [--config config/safety/locator_training.yaml]
      [--work runs/locator_training] [--out src/ekf_dqn_safety/models] [--resume]

Writes person_columns.onnx, person_columns.yaml, person_columns_samples* and the
person_columns section of MODEL_CARD.md into --out.
"""
import argparse
import os
import sys

import torch
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_safety', 'src'))

from ekf_dqn_safety_training import column_pipeline, pipeline  # noqa: E402


def log(text):
    print(text, flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--config', default=os.path.join(ROOT, 'config', 'safety',
                                                     'locator_training.yaml'))
    ap.add_argument('--work', default=os.path.join(ROOT, 'runs', 'locator_training'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'src', 'ekf_dqn_safety', 'models'))
    ap.add_argument('--make-dataset', default=os.path.join(
        ROOT, 'catkin_ws', 'devel', 'lib', 'ekf_dqn_safety', 'make_dataset'))
    ap.add_argument('--threads', type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument('--resume', action='store_true')
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    try:
        with open(args.config) as f:
            cfg = yaml.safe_load(f)
        command = ' '.join(['src/ekf_dqn_safety/scripts/train_locator.py'] + sys.argv[1:])
        column_pipeline.run(cfg, ROOT, args.work, args.out, args.make_dataset, args.resume,
                            log=log, command=command)
    except (pipeline.PipelineError, OSError, yaml.YAMLError) as e:
        sys.exit('train_locator: %s' % e)


if __name__ == '__main__':
    main()
