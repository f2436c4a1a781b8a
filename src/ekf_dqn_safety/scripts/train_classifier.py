#!/usr/bin/env python3
"""Makes the safety module's classifier: datasets, fine-tuning, ONNX export, evaluation.

  src/ekf_dqn_safety/scripts/train_classifier.py [--config config/safety/training.yaml]
      [--work runs/safety_training] [--out src/ekf_dqn_safety/models] [--arch A] [--resume]

Writes person_near.onnx, person_near.yaml (what the node reads), parity samples and
MODEL_CARD.md into --out. Interrupted runs continue with --resume (per-epoch checkpoints).
"""
import argparse
import os
import sys

import torch
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_safety', 'src'))

from ekf_dqn_safety_training import model, pipeline  # noqa: E402


def log(text):
    print(text, flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--config', default=os.path.join(ROOT, 'config', 'safety', 'training.yaml'))
    ap.add_argument('--work', default=os.path.join(ROOT, 'runs', 'safety_training'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'src', 'ekf_dqn_safety', 'models'))
    ap.add_argument('--arch', help='overrides the config (%s)' % ', '.join(model.ARCHS))
    ap.add_argument('--make-dataset', default=os.path.join(
        ROOT, 'catkin_ws', 'devel', 'lib', 'ekf_dqn_safety', 'make_dataset'))
    ap.add_argument('--resume', action='store_true')
    ap.add_argument('--evaluate-only', action='store_true',
                    help='re-evaluate the model in --out on the held-out sets, rewrite its card')
    args = ap.parse_args()
    torch.set_num_threads(os.cpu_count() or 1)
    try:
        with open(args.config) as f:
            cfg = yaml.safe_load(f)
        if args.arch:
            cfg['arch'] = args.arch
            cfg['pretrained'] = cfg['pretrained'] and args.arch in model.PRETRAINED_ARCHS
        command = ' '.join(['src/ekf_dqn_safety/scripts/train_classifier.py'] + sys.argv[1:])
        if args.evaluate_only:
            pipeline.evaluate_only(cfg, ROOT, args.work, args.out, args.make_dataset, log,
                                   command)
        else:
            pipeline.run(cfg, ROOT, args.work, args.out, args.make_dataset, args.resume,
                         log=log, command=command)
    except (pipeline.PipelineError, OSError, yaml.YAMLError) as e:
        sys.exit('train_classifier: %s' % e)


if __name__ == '__main__':
    main()
