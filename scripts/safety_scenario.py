#!/usr/bin/env python3
"""The paper's people scenario (Section 6.4): one EKF-DQN(1) policy, trained on the track,
drives `track_people.yaml` for the same greedy episodes with the safety node on and off.

    scripts/safety_scenario.py [--seed 0] [--episodes 150] [--eval-episodes 50] [--jobs 2]

1. trains runs/safety_scenario/policy (skipped when it has a final checkpoint);
2. evaluates its policy (run_io.policy_checkpoint) on track_people.yaml, safety node on and
   off (same seed, so the same starts and the same walkers), twice: with the world's people
   walking blind (through a robot in their way) and with people who wait for it (`people_yield`);
3. writes docs/results/safety_scenario.{md,json}.
Each ROS graph has its own master port; its output is in <run folder>/launch.log.
"""
import argparse
import json
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))

from experiments import claim_port  # noqa: E402
from person_hits import breakdown, table  # noqa: E402

from ekf_dqn_experiments import safety_report  # noqa: E402
from ekf_dqn_experiments.launch_outcome import explain_log  # noqa: E402
from ekf_dqn_learning.run_io import policy_checkpoint  # noqa: E402

WORLD = os.path.join(ROOT, 'config', 'worlds', 'track_people.yaml')
# The policy's task (navigation.launch's default): its control tick dates the trajectories.
with open(os.path.join(ROOT, 'config', 'tasks', 'default', 'simulator.yaml')) as _task:
    TICK = float(yaml.safe_load(_task)['control_period'])
# How the world's walkers treat a robot in their way (sim.yaml people_yield).
PEOPLE = {'blind': 'false', 'yielding': 'true'}
PEOPLE_TITLES = {
    'blind': 'People walk blind (people_yield false): they walk into a robot in their way',
    'yielding': 'People wait for a robot in their way (people_yield true)'}


def launch(run_dir, args, first_port):
    """Starts one navigation.launch graph on a free port; returns (process, port lock)."""
    os.makedirs(run_dir, exist_ok=True)
    port, lock = claim_port(first_port)
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               PATH='/usr/bin:' + os.environ.get('PATH', ''),
               ROS_LOG_DIR=os.path.join(run_dir, 'ros_log'))
    cmd = ['roslaunch', '-p', str(port), '--skip-log-check',
           os.path.join(ROOT, 'launch', 'navigation.launch'), 'algo:=ekf_dqn_p1',
           'run_name:=%s' % os.path.basename(run_dir),
           'runs_root:=%s' % os.path.dirname(run_dir)] + args
    log = open(os.path.join(run_dir, 'launch.log'), 'a')
    return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL), lock


def wait_all(procs, names):
    failed = []
    for (proc, lock), name in zip(procs, names):
        if proc.wait() != 0:
            failed.append(name)
        lock.close()
    return failed


def complete_eval(run_dir, episodes):
    path = os.path.join(run_dir, 'eval_episodes.csv')
    return os.path.isfile(os.path.join(run_dir, 'eval_summary.json')) and \
        os.path.isfile(path) and len(safety_report.read_episodes(path)) == episodes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--episodes', type=int, default=150, help='training episodes')
    ap.add_argument('--eval-episodes', type=int, default=50)
    ap.add_argument('--runs-root', default=os.path.join(ROOT, 'runs', 'safety_scenario'))
    ap.add_argument('--results', default=os.path.join(ROOT, 'docs', 'results'))
    ap.add_argument('--first-port', type=int, default=11511)
    ap.add_argument('--eval-seed', type=int, help='seed of the evaluation episodes '
                    '(default: --seed); study seeds keep the report seed\'s episodes unseen')
    ap.add_argument('--clear-frames', type=int, help='safety node ~clear_frames '
                    '(default: config/safety/safety_node.yaml)')
    ap.add_argument('--name', default='safety_scenario',
                    help='runs_root/NAME/ and docs/results/NAME.{md,json}')
    args = ap.parse_args()
    if args.episodes < 1 or args.eval_episodes < 1:
        sys.exit('safety_scenario: --episodes and --eval-episodes must be >= 1')

    policy = os.path.join(args.runs_root, 'policy')
    final = os.path.join(policy, 'checkpoints', 'final.pt')
    if not os.path.isfile(final):
        print('training the policy (%d episodes, seed %d) in %s' % (args.episodes, args.seed,
                                                                    policy), flush=True)
        resume = os.path.isdir(os.path.join(policy, 'checkpoints')) and \
            bool(os.listdir(os.path.join(policy, 'checkpoints')))
        proc = launch(policy, ['seed:=%d' % args.seed, 'episodes:=%d' % args.episodes,
                               'evaluate:=false', 'resume:=%s' % str(resume).lower()],
                      args.first_port)
        if wait_all([proc], ['policy']) or not os.path.isfile(final):
            sys.exit('safety_scenario: training failed (%s/launch.log): %s' % (policy, ' | '.join(
                explain_log(os.path.join(policy, 'launch.log'))[-2:]) or 'see the log'))

    eval_seed = args.seed if args.eval_seed is None else args.eval_seed
    extra = [] if args.clear_frames is None else ['safety_clear_frames:=%d' % args.clear_frames]
    results = {}
    for people, yield_arg in PEOPLE.items():
        runs = {c: os.path.join(args.runs_root, args.name, people, c)
                for c in safety_report.CONDITIONS}
        todo = [c for c in safety_report.CONDITIONS
                if not complete_eval(runs[c], args.eval_episodes)]
        procs = []
        for c in todo:
            print('evaluating on track_people, %s people, %s (%d episodes)'
                  % (people, c, args.eval_episodes), flush=True)
            procs.append(launch(runs[c], [
                'mode:=evaluate', 'checkpoint:=%s' % policy_checkpoint(policy),
                'seed:=%d' % eval_seed,
                'eval_episodes:=%d' % args.eval_episodes, 'world:=%s' % WORLD,
                'people_yield:=%s' % yield_arg,
                'safety:=%s' % str(c == 'safety_on').lower()] + extra, args.first_port))
        # roslaunch exits 0 when the learner fails: the run folders say whether it worked.
        exited_badly = wait_all(procs, todo)
        failed = [c for c in todo
                  if c in exited_badly or not complete_eval(runs[c], args.eval_episodes)]
        if failed:
            sys.exit('safety_scenario: %s failed:\n%s' % (', '.join(failed), '\n'.join(
                '%s (%s/launch.log): %s' % (c, runs[c], ' | '.join(
                    explain_log(os.path.join(runs[c], 'launch.log'))[-2:]) or 'see the log')
                for c in failed)))
        metrics = {c: safety_report.condition_metrics(
            safety_report.read_episodes(os.path.join(runs[c], 'eval_episodes.csv')),
            safety_report.read_episodes(os.path.join(runs[c], 'eval_trajectory.csv')))
            for c in safety_report.CONDITIONS}
        results[people] = {'metrics': metrics, 'comparison': safety_report.compare(
            metrics['safety_off'], metrics['safety_on'])}

    command = ('scripts/safety_scenario.py ' + ' '.join(sys.argv[1:])).strip()
    os.makedirs(args.results, exist_ok=True)
    with open(os.path.join(args.results, args.name + '.json'), 'w') as f:
        json.dump({'command': command, 'seed': args.seed, 'eval_seed': eval_seed,
                   'clear_frames': args.clear_frames, 'episodes': args.episodes,
                   'eval_episodes': args.eval_episodes, 'results': results}, f, indent=2,
                  sort_keys=True)
        f.write('\n')
    text = ('# People scenario: the safety node on and off\n\n'
            'Written by `%s`. One EKF-DQN(1) policy (default config, seed %d, %d training '
            'episodes on `track.yaml`) drives `track_people.yaml` greedily for the same %d '
            'episodes (evaluation seed %d: same starts, same walkers) with the safety node on '
            'and off (`clear_frames` %s).\n'
            % (command, args.seed, args.episodes, args.eval_episodes, eval_seed,
               'of config/safety/safety_node.yaml' if args.clear_frames is None
               else args.clear_frames))
    for people, title in PEOPLE_TITLES.items():
        r = results[people]
        summary = safety_report.markdown(r['metrics'], r['comparison'])
        text += '\n## %s\n\n%s\n' % (title, summary)
        if people == 'blind':
            hits = {c: breakdown(os.path.join(args.runs_root, args.name, people, c), WORLD,
                                 TICK) for c in safety_report.CONDITIONS}
            text += ('\nWhere the robot met the walker that ended the episode (nearest walker '
                     'at the last tick; "front" = within the camera\'s half field of view, '
                     '`scripts/person_hits.py`):\n\n%s\n' % table(hits))

    with open(os.path.join(args.results, args.name + '.md'), 'w') as f:
        f.write(text)
    print(text)


if __name__ == '__main__':
    main()
