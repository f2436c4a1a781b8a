#!/usr/bin/env python3
"""Writes the run report of a recorded run (`make report RUN=name` calls this).

    scripts/run_report_bag.py runs/NAME/run.bag [--run DIR] [--out DIR] [--episodes LIST]
                              [--world FILE]

From the bag and its run folder (default: the bag's folder) into DIR (default:
<run folder>/report/): index.html, scores.png, per chosen episode map_episode_N.png,
errors_episode_N.png and nees_episode_N.png, and report.json. --episodes takes episode
numbers of episodes.csv and the words first, best, last (default: first,best,last).
Exit code 0 when the report was written (what it could not show is in its notes and on
stderr), 2 when there is nothing to report from (no bag, no run folder, a bad argument).
"""

import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments.bag_reader import BagError  # noqa: E402
from ekf_dqn_experiments.bag_report import build_report  # noqa: E402
from ekf_dqn_experiments.run_folder import RunFolderError  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('bag', help='the run.bag of a run (make run RECORD=1)')
    parser.add_argument('--run', help='run folder (default: the folder of the bag)')
    parser.add_argument('--out', help='report folder (default: <run folder>/report)')
    parser.add_argument('--episodes', help='e.g. "0,7,last" (default: first,best,last)')
    parser.add_argument('--world', help='world file (default: config/worlds/ + the name in '
                        "the run's environment.json)")
    args = parser.parse_args(argv)
    run_dir = args.run or os.path.dirname(os.path.abspath(args.bag))
    out_dir = args.out or os.path.join(run_dir, 'report')
    if not os.path.isfile(args.bag):
        print('run_report_bag: no bag file %s' % args.bag, file=sys.stderr)
        return 2
    if not os.path.isdir(run_dir):
        print('run_report_bag: no run folder %s' % run_dir, file=sys.stderr)
        return 2
    try:
        report = build_report(args.bag, run_dir, out_dir, os.path.join(ROOT, 'config', 'worlds'),
                              episodes_text=args.episodes, world_file=args.world,
                              log=lambda note: print('run_report_bag: note: %s' % note,
                                                     file=sys.stderr))
    except (RunFolderError, BagError, ValueError) as exc:
        print('run_report_bag: %s' % exc, file=sys.stderr)
        return 2
    print('report: %s (%d episodes drawn: %s)' % (
        os.path.abspath(os.path.join(out_dir, 'index.html')), len(report['episodes']),
        ', '.join(str(e['episode']) for e in report['episodes']) or 'none'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
