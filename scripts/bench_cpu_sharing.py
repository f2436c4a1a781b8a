#!/usr/bin/env python3
"""Does a busy second CPU slow the first? The learner step (ekf_dqn_learning.bench) pinned to
one CPU, with the other CPU idle and then spinning, alternated: `make bench` runs it.

Why: the training stack overlaps the learner's update with the simulator and the EKF on
the other CPU. On a virtual machine whose two CPUs are one physical core's hyperthreads (or
share one otherwise) that overlap costs the update time, so steps/s cannot reach what the
learner alone allows; this measures how much.
"""

import argparse
import multiprocessing
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))

from ekf_dqn_learning.bench import measure  # noqa: E402
from ekf_dqn_learning.config import load_config  # noqa: E402


def spin(cpu, stop):
    os.sched_setaffinity(0, {cpu})
    while not stop.is_set():
        pass


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--config', default=os.path.join(ROOT, 'config', 'learner',
                                                         'ekf_dqn_p1.yaml'))
    parser.add_argument('--rounds', type=int, default=3)
    parser.add_argument('--steps', type=int, default=1000)
    args = parser.parse_args(argv)
    cpus = sorted(os.sched_getaffinity(0))
    if len(cpus) < 2:
        print('needs two CPUs, has %d' % len(cpus))
        return 1
    learner_cpu, busy_cpu = cpus[0], cpus[1]
    os.sched_setaffinity(0, {learner_cpu})
    config = load_config(args.config)
    times = {'idle': [], 'busy': []}
    for _ in range(args.rounds):
        times['idle'].append(measure(config, steps=args.steps)[0])
        stop = multiprocessing.Event()
        spinner = multiprocessing.Process(target=spin, args=(busy_cpu, stop), daemon=True)
        spinner.start()
        time.sleep(0.2)
        try:
            times['busy'].append(measure(config, steps=args.steps)[0])
        finally:
            stop.set()
            spinner.join()
    idle, busy = np.median(times['idle']), np.median(times['busy'])
    print('| learner step (%s) on CPU %d, CPU %d ... | ms per step, median of %d rounds '
          '(each round) |' % (os.path.basename(args.config), learner_cpu, busy_cpu,
                              args.rounds))
    print('|---|---|')
    for name in ('idle', 'busy'):
        print('| %s | %.3f (%s) |' % ('... idle' if name == 'idle' else '... spinning',
                                      np.median(times[name]),
                                      ', '.join('%.3f' % t for t in times[name])))
    print('| slowdown | %+.0f %% |' % (100.0 * (busy / idle - 1.0)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
