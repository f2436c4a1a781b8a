#!/usr/bin/env python3
"""Runs an experiment spec: every (group, seed) trained and evaluated through the real stack.

    scripts/experiments.py config/experiments/reproduce.yaml [--jobs N] [--groups a,b]

N runs at a time (default: the core count), each a whole ROS graph (simulator + EKF +
learner, navigation.launch) on its own master port, with its output in
<run folder>/launch.log. Resumable: a finished run is skipped, an interrupted one resumes
from its checkpoint, a trained but unevaluated one is only evaluated. Exit code 1 when a
run failed (its log's last lines are printed), 130 on Ctrl-C.
"""

import argparse
import datetime
import json
import os
import signal
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))

from ekf_dqn_learning.errors import ConfigError  # noqa: E402
from ekf_dqn_learning.experiments import (DONE, TODO_EVALUATE, TODO_RESUME, Progress,  # noqa: E402
                                          format_duration, job_todo, load_spec, read_json)

FIRST_PORT = 11411


def port_is_free(port):
    """Nothing listens on `port`: a master there would merge two runs into one graph."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(('', port))
        except OSError:
            return False
    return True


def free_port(start, taken):
    port = start
    while port in taken or not port_is_free(port):
        port += 1
    return port


def _default_sigint():
    # A sweep started in the background inherits SIGINT ignored; its graphs must still stop
    # on the SIGINT that Slot.stop sends, the way roslaunch stops on Ctrl-C.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _sigterm_as_interrupt(signum, frame):
    raise KeyboardInterrupt()


def launch_command(job, todo, spec, port):
    group = job.group
    args = ['roslaunch', '-p', str(port), '--skip-log-check',
            os.path.join(ROOT, 'launch', 'navigation.launch'),
            'algo:=%s' % group.algo, 'task:=%s' % group.task, 'seed:=%d' % job.seed,
            'episodes:=%d' % group.episodes, 'run_name:=%s' % job.name,
            'runs_root:=%s' % os.path.dirname(job.run_dir),
            'eval_episodes:=%d' % spec.eval_episodes,
            'evaluate:=%s' % ('true' if spec.eval_episodes > 0 else 'false'),
            'resume:=%s' % ('true' if todo == TODO_RESUME else 'false'),
            'mode:=%s' % ('evaluate' if todo == TODO_EVALUATE else 'train'),
            # A half-started folder (no checkpoint yet) is started afresh.
            'overwrite:=%s' % ('true' if todo not in (TODO_RESUME, TODO_EVALUATE) else 'false')]
    if group.world:
        args.append('world:=%s' % os.path.join(ROOT, 'config', 'worlds', group.world + '.yaml'))
    return args


class Slot:
    """One running ROS graph."""

    def __init__(self, job, todo, spec, port):
        self.job, self.todo, self.port = job, todo, port
        os.makedirs(job.run_dir, exist_ok=True)
        self.log_path = os.path.join(job.run_dir, 'launch.log')
        env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
                   PATH='/usr/bin:' + os.environ.get('PATH', ''),
                   ROS_LOG_DIR=os.path.join(job.run_dir, 'ros_log'))
        self.log = open(self.log_path, 'a')
        self.start = time.monotonic()
        # Own process group: Ctrl-C of the sweep stops each graph through its roslaunch.
        self.proc = subprocess.Popen(launch_command(job, todo, spec, port), cwd=ROOT, env=env,
                                     stdout=self.log, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, start_new_session=True,
                                     preexec_fn=_default_sigint)

    def poll(self):
        return self.proc.poll()

    def stop(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        self.log.close()


def tail(path, lines=15):
    try:
        with open(path, errors='replace') as stream:
            return ''.join(stream.readlines()[-lines:])
    except FileNotFoundError:
        return ''


def describe(job):
    train = read_json(os.path.join(job.run_dir, 'summary.json')) or {}
    greedy = read_json(os.path.join(job.run_dir, 'eval_summary.json')) or {}
    parts = []
    if train.get('success_rate') is not None:
        parts.append('train success %.1f%% reward avg %.2f'
                     % (100 * train['success_rate'], train['mean_return']))
    if greedy.get('success_rate') is not None:
        parts.append('greedy success %.0f%%' % (100 * greedy['success_rate']))
    return ', '.join(parts)


def run_sweep(spec, jobs, workers, first_port=FIRST_PORT):
    todo = [(job, job_todo(job, spec.eval_episodes)) for job in jobs]
    pending = [(job, what) for job, what in todo if what != DONE]
    progress = Progress(len(todo), len(todo) - len(pending), workers)
    print('%s: %d runs, %d finished before, %d to do, %d at a time'
          % (os.path.relpath(spec.path, ROOT), len(todo), len(todo) - len(pending),
             len(pending), workers), flush=True)
    running, failed = {}, []
    previous = signal.signal(signal.SIGTERM, _sigterm_as_interrupt)
    try:
        while pending or running:
            while pending and len(running) < workers:
                job, what = pending.pop(0)
                slot = Slot(job, what, spec, free_port(first_port, set(running)))
                running[slot.port] = slot
                print('  start %s (%s) on port %d' % (job.name, what, slot.port), flush=True)
            time.sleep(0.5)
            for port, slot in list(running.items()):
                code = slot.poll()
                if code is None:
                    continue
                slot.stop()
                del running[port]
                left = job_todo(slot.job, spec.eval_episodes)
                if code == 0 and left == DONE:
                    progress.finished(time.monotonic() - slot.start)
                    print('  done  %s in %s: %s [%s]' % (
                        slot.job.name, format_duration(time.monotonic() - slot.start),
                        describe(slot.job), progress.line()), flush=True)
                else:
                    failed.append(slot.job)
                    print('  FAILED %s (exit %s, still to %s); last lines of %s:\n%s'
                          % (slot.job.name, code, left, slot.log_path, tail(slot.log_path)),
                          flush=True)
    except KeyboardInterrupt:
        print('interrupted: stopping %d runs (each keeps its checkpoint; rerun to resume)'
              % len(running), flush=True)
        for slot in running.values():
            slot.stop()
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
    return 1 if failed else 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('spec', help='config/experiments/*.yaml')
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1,
                        help='runs at a time (default: core count)')
    parser.add_argument('--groups', default='', help='comma-separated group names (default: all)')
    parser.add_argument('--first-port', type=int, default=FIRST_PORT,
                        help='ROS master ports are the first free ones from here')
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error('--jobs must be >= 1')
    try:
        spec = load_spec(args.spec, ROOT)
    except ConfigError as exc:
        print('experiments: %s' % exc, file=sys.stderr)
        return 2
    groups = [g for g in args.groups.split(',') if g]
    unknown = [g for g in groups if g not in {x.name for x in spec.groups}]
    if unknown:
        print('experiments: no group %s in %s' % (', '.join(unknown), args.spec), file=sys.stderr)
        return 2
    start, started = time.monotonic(), _now()
    code = run_sweep(spec, spec.jobs(groups), args.jobs, args.first_port)
    wall = time.monotonic() - start
    print('sweep %s in %s' % ('finished' if code == 0 else 'stopped (exit %d)' % code,
                              format_duration(wall)), flush=True)
    if code == 0 and not groups:
        write_sweep_record(spec, argv, started, wall, args.jobs)
    return code


def _now():
    return datetime.datetime.now().astimezone().isoformat(timespec='seconds')


def write_sweep_record(spec, argv, started, wall, jobs):
    """<runs_root>/sweep.json: how the last complete pass over the spec was run."""
    command = ' '.join(['scripts/experiments.py'] + list(sys.argv[1:] if argv is None else argv))
    record = {'command': command, 'spec': os.path.relpath(spec.path, ROOT), 'started': started,
              'finished': _now(), 'wall_s': round(wall, 1), 'jobs': jobs,
              'cores': os.cpu_count(), 'runs': len(spec.jobs())}
    os.makedirs(spec.runs_root, exist_ok=True)
    tmp = os.path.join(spec.runs_root, 'sweep.json.tmp')
    with open(tmp, 'w') as stream:
        json.dump(record, stream, indent=2)
    os.replace(tmp, os.path.join(spec.runs_root, 'sweep.json'))


if __name__ == '__main__':
    sys.exit(main())
