#!/usr/bin/env python3
"""Writes the paper-reproduction report of a finished (or partly finished) sweep.

    scripts/reproduce_report.py config/experiments/reproduce.yaml [--out DIR]

Into DIR (default: the spec's results folder): reproduce.md (sweep record, Table 2 next to
the paper's, EKF-DQN vs DQN statistics, the paper's t-test recomputed, figure links),
table2.json (every number), fig9_ekf_dqn_p1.png, fig10_ma20.png, fig11_qlearning.png and
fig12_trajectory.png. Unfinished runs and absent groups are reported as missing. Exit code
1 when no run of the spec is finished, 2 on a bad spec.
"""

import argparse
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.paper_figures import write_figures  # noqa: E402
from ekf_dqn_experiments.reproduce_page import report_data, reproduce_markdown  # noqa: E402
from ekf_dqn_experiments.run_results import finished_run_count  # noqa: E402
from ekf_dqn_experiments.sweep import load_spec, read_json  # noqa: E402
from ekf_dqn_learning.errors import ConfigError  # noqa: E402
from ekf_dqn_learning.metrics import json_safe  # noqa: E402


def write_text(path, text):
    tmp = path + '.tmp'
    with open(tmp, 'w') as stream:
        stream.write(text)
    os.replace(tmp, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('spec', help='config/experiments/*.yaml')
    parser.add_argument('--out', default='', help="output folder (default: the spec's results)")
    parser.add_argument('--root', default=ROOT, help='repository root the spec is relative to')
    parser.add_argument('--resamples', type=int, default=10000, help='bootstrap resamples')
    args = parser.parse_args(argv)
    try:
        spec = load_spec(args.spec, args.root)
    except ConfigError as exc:
        print('reproduce_report: %s' % exc, file=sys.stderr)
        return 2
    if finished_run_count(spec) == 0:
        print('reproduce_report: no finished run (summary.json status completed) under %s; '
              'run scripts/experiments.py %s first' % (spec.runs_root, args.spec),
              file=sys.stderr)
        return 1
    out = args.out or spec.results
    os.makedirs(out, exist_ok=True)
    sweep = read_json(os.path.join(spec.runs_root, 'sweep.json'))
    figures = write_figures(spec, out, os.path.join(args.root, 'config', 'worlds'))
    write_text(os.path.join(out, 'reproduce.md'),
               reproduce_markdown(spec, sweep, figures, n_resamples=args.resamples))
    data = relative_to(report_data(spec, sweep, figures, n_resamples=args.resamples), args.root)
    write_text(os.path.join(out, 'table2.json'),
               json.dumps(json_safe(data), indent=2, sort_keys=True) + '\n')
    print('wrote %s' % os.path.join(out, 'reproduce.md'))
    for name, entry in sorted(figures.items()):
        print('  %s: %s' % (name, entry.get('path') or 'missing (%s)' % entry['missing']))
    return 0


def relative_to(value, root):
    """`value` with every absolute path under `root` made relative to it: a committed results
    file must not hold the paths of the machine that wrote it."""
    if isinstance(value, dict):
        return {k: relative_to(v, root) for k, v in value.items()}
    if isinstance(value, list):
        return [relative_to(v, root) for v in value]
    if isinstance(value, str) and os.path.isabs(value) and \
            os.path.commonpath([value, os.path.abspath(root)]) == os.path.abspath(root):
        return os.path.relpath(value, root)
    return value


if __name__ == '__main__':
    sys.exit(main())
