#!/usr/bin/env python3
"""How a sweep's wall time scales with the runs in parallel: `make bench` runs it.

Runs the same small spec (--runs DQN runs of --episodes episodes on the default task) with
1 and with N runs at a time (N = core count by default), each pass in a fresh folder, and
prints a table: wall time, speed-up, runs per minute. It also reprints the last
`make reproduce` wall time from runs/reproduce/sweep.json when there is one.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

SPEC = """runs_root: {runs}
results: {runs}/results
eval_episodes: 5
groups:
  - {{name: dqn, algo: dqn, task: default, seeds: [{seeds}], episodes: {episodes}}}
"""


def timed_sweep(tmp, jobs, runs, episodes):
    folder = os.path.join(tmp, 'jobs%d' % jobs)
    os.makedirs(folder)
    spec = os.path.join(folder, 'spec.yaml')
    with open(spec, 'w') as stream:
        stream.write(SPEC.format(runs=folder, episodes=episodes,
                                 seeds=', '.join(str(300 + i) for i in range(runs))))
    start = time.monotonic()
    with open(os.path.join(folder, 'sweep.log'), 'w') as log:
        code = subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'experiments.py'),
                               '--first-port', '11711',
                               spec, '--jobs', str(jobs)], stdout=log, stderr=subprocess.STDOUT,
                              cwd=ROOT).returncode
    return code, time.monotonic() - start, os.path.join(folder, 'sweep.log')


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--runs', type=int, default=4)
    parser.add_argument('--episodes', type=int, default=30)
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    tmp = tempfile.mkdtemp(prefix='bench_sweep_')
    print('| sweep of %d DQN runs x %d episodes (+5 greedy) | wall | speed-up | runs/min |'
          % (args.runs, args.episodes))
    print('|---|---|---|---|')
    status, serial = 0, None
    for jobs in sorted({1, args.jobs}):
        code, wall, log = timed_sweep(tmp, jobs, args.runs, args.episodes)
        if code != 0:
            print('| %d at a time | failed (exit %d), see %s | | |' % (jobs, code, log))
            status = 1
            continue
        serial = wall if jobs == 1 else serial
        speedup = serial / wall if serial else float('nan')
        rate = 60.0 * args.runs / wall
        print('| %d at a time | %.1f s | %.2f | %.1f |' % (jobs, wall, speedup, rate))
    if status == 0:
        shutil.rmtree(tmp, ignore_errors=True)   # a failed pass keeps its logs
    record = os.path.join(ROOT, 'runs', 'reproduce', 'sweep.json')
    if os.path.isfile(record):
        with open(record) as stream:
            last = json.load(stream)
        print('| last make reproduce (%d runs, %d at a time, %d cores, %s) | %.0f s | | |'
              % (last['runs'], last['jobs'], last['cores'], last['finished'], last['wall_s']))
    return status


if __name__ == '__main__':
    sys.exit(main())
