#!/usr/bin/env python3
"""One full training run through the ROS stack, timed: `make bench` runs it.

Brings up simulator + EKF + learner in lockstep (launch/navigation.launch, no camera
subscriber, so no camera rendering) on a private master port, trains --episodes episodes
of --algo, and prints a table: wall time, steps/s, and where the learner's wall time per
step went: network forward pass, updates (most made while the simulator and the EKF step)
and what is left of the wait for the environment. `--safety` runs the same on the people
track with the safety node in the loop (camera rendered every tick); `--same-as` checks
that the run's episodes.csv equals another's (e.g. the same command at another commit).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
from ekf_dqn_learning.run_io import WALL_CLOCK_COLUMNS, deterministic_rows  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--algo', default='ekf_dqn_p1')
    parser.add_argument('--episodes', type=int, default=150)
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--port', type=int, default=11311 + 700 + os.getpid() % 200)
    parser.add_argument('--keep', help='runs root to keep the run in (default: a temp dir)')
    parser.add_argument('--safety', action='store_true',
                        help='the safety node in the loop, on config/worlds/track_people.yaml')
    parser.add_argument('--safety-model', metavar='YAML',
                        help='with --safety: the classifier the node reads (default: '
                             'navigation.launch\'s, models/person_near_small/person_near.yaml)')
    parser.add_argument('--safety-params', metavar='YAML',
                        help='with --safety: safety node keys overriding '
                             'config/safety/safety_node.yaml\'s (e.g. threads: 1)')
    parser.add_argument('--same-as', metavar='RUN_DIR',
                        help='a run folder (e.g. --keep ROOT/bench of another commit) whose '
                             'episodes.csv this run must equal in every column but wall clock')
    args = parser.parse_args()
    if (args.safety_model or args.safety_params) and not args.safety:
        parser.error('--safety-model and --safety-params need --safety')

    runs_root = args.keep or tempfile.mkdtemp(prefix='bench_training_')
    os.makedirs(runs_root, exist_ok=True)
    cmd = ['roslaunch', '-p', str(args.port), os.path.join(ROOT, 'launch', 'navigation.launch'),
           'algo:=' + args.algo, 'episodes:=%d' % args.episodes, 'seed:=%d' % args.seed,
           'run_name:=bench', 'runs_root:=' + runs_root, 'overwrite:=true', 'evaluate:=false']
    if args.safety:
        cmd += ['safety:=true',
                'world:=' + os.path.join(ROOT, 'config', 'worlds', 'track_people.yaml')]
        if args.safety_model:
            cmd.append('safety_model:=' + os.path.abspath(args.safety_model))
        if args.safety_params:
            cmd.append('safety_params:=' + os.path.abspath(args.safety_params))
    start = time.monotonic()
    with open(os.path.join(runs_root, 'roslaunch.log'), 'w') as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, check=False)
    wall = time.monotonic() - start
    summary_path = os.path.join(runs_root, 'bench', 'summary.json')
    if not os.path.exists(summary_path):
        print('bench_training: the run wrote no summary; see %s/roslaunch.log' % runs_root)
        return 1
    with open(summary_path) as stream:
        summary = json.load(stream)
    split = summary['wall_time_split']
    ms = split['ms_per_step']
    print('| training run (%s, %d episodes, seed %d%s) | value |'
          % (args.algo, args.episodes, args.seed,
             ', safety node, track_people' if args.safety else ''))
    print('|---|---|')
    print('| status | %s |' % summary['status'])
    print('| wall time, launch to exit | %.1f s |' % wall)
    print('| wall time in episodes | %.1f s |' % summary['wall_s'])
    print('| steps | %d |' % summary['total_steps'])
    print('| training steps/s | %.0f |' % summary['steps_per_s'])
    print('| success rate | %.1f %% |' % (100.0 * summary['success_rate']))
    print('| reward average | %.2f |' % summary['mean_return'])
    print('| learner: network forward (act) | %.3f ms/step (%.0f %%) |'
          % (ms['act'], 100 * split['share']['act']))
    print('| learner: replay + network update | %.3f ms/step (%.0f %%) |'
          % (ms['learn'], 100 * split['share']['learn']))
    print('| learner: state features | %.3f ms/step (%.0f %%) |'
          % (ms['features'], 100 * split['share']['features']))
    print('| waiting for the environment (what the overlapped update leaves of it) | '
          '%.3f ms/step (%.0f %%) |' % (ms['env'], 100 * split['share']['env']))
    same = True
    if args.same_as:
        same = (deterministic_rows(os.path.join(runs_root, 'bench', 'episodes.csv'))
                == deterministic_rows(os.path.join(args.same_as, 'episodes.csv')))
        print('| episodes.csv equal to %s (all but %s) | %s |'
              % (args.same_as, ', '.join(WALL_CLOCK_COLUMNS), 'yes' if same else 'NO'))
    return 0 if summary['status'] == 'completed' and same else 1


if __name__ == '__main__':
    sys.exit(main())
