#!/usr/bin/env python3
"""The safety scenario suite through the real stack (make safety-scenario).

    scripts/safety_suite.py [config/experiments/safety_suite.yaml] [--jobs N] [--report-only]

1. composes every scenario's world into <runs_root>/worlds/ and checks it with check_world;
2. trains every (policy, seed) in <runs_root>/policies/ (EKF-DQN(1) on the empty track, or
   on a scenario with the safety node in the loop), each run also evaluated greedily on its
   own world;
3. drives every scenario greedily with every (policy, seed), safety node off and on, on the
   same evaluation episodes, recording a rosbag of each evaluation;
4. writes docs/results/safety_suite.{md,json} and a figure per scenario.
N ROS graphs at a time (default: the core count), each on its own master port with its
output in <run folder>/launch.log. Resumable: what is finished is skipped, an interrupted
training resumes from its checkpoint, an unfinished evaluation reruns. Exit 1 when a run
failed, 130 on Ctrl-C.
"""

import argparse
import json
import os
import subprocess
import sys
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))

from experiments import DONE, SweepTask, evaluation_command, run_pool  # noqa: E402

from ekf_dqn_experiments import safety_suite as ss  # noqa: E402
from ekf_dqn_experiments.sweep import Group, Job, Spec, format_duration, read_json  # noqa: E402
from ekf_dqn_learning.errors import ConfigError  # noqa: E402
from ekf_dqn_learning.metrics import json_safe  # noqa: E402
from ekf_dqn_learning.run_io import policy_checkpoint  # noqa: E402

DEFAULT_SUITE = os.path.join(ROOT, 'config', 'experiments', 'safety_suite.yaml')
FIRST_PORT = 11511
POLICY_EVAL_EPISODES = 20
CHECK_WORLD = os.path.join(ROOT, 'catkin_ws', 'devel', 'lib', 'ekf_dqn_sim', 'check_world')


def scenario_args(suite, scenario):
    args = ['world:=%s' % suite.world_path(scenario)]
    if scenario.people_yield is not None:
        args.append('people_yield:=%s' % str(scenario.people_yield).lower())
    return args


def node_args(suite):
    """The safety node as the suite configures it, for every run with the node in the loop
    (a policy trained with it too): the node's defaults move on, a suite's numbers should not."""
    args = []
    if suite.safety_params_path():
        args.append('safety_params:=%s' % suite.safety_params_path())
    if suite.locator:
        locator, model = ss.network_backends(ROOT)[suite.locator]
        args += ['safety_locator:=%s' % locator, 'safety_model:=%s' % model]
    return args


class TrainTask(SweepTask):
    """One (policy, seed): trained, then greedily evaluated on the world it trained on."""

    def __init__(self, suite, policy, seed):
        group = Group(name=policy.name, label=policy.label, algo=policy.algo, task='default',
                      seeds=policy.seeds, episodes=policy.episodes)
        spec = Spec(path=suite.path, runs_root=os.path.dirname(suite.policy_dir(policy, seed)),
                    results=suite.results, eval_episodes=POLICY_EVAL_EPISODES)
        super().__init__(Job(group, seed, suite.policy_dir(policy, seed)), spec)
        self.extra = ['safety:=%s' % str(policy.safety).lower()]
        if policy.safety:
            self.extra += node_args(suite)
        if policy.scenario:
            self.extra += scenario_args(suite, suite.scenario(policy.scenario))

    def command(self, port):
        return super().command(port) + self.extra


class EvalTask:
    """One (scenario, policy, seed, setting): the policy's network (validation-selected
    when the run validated, else final), greedy."""

    def __init__(self, suite, scenario, policy, seed, setting):
        self.scenario, self.setting = scenario, setting
        self.run_dir = suite.eval_dir(scenario, policy, seed, setting)
        self.name = '%s/%s_seed%d/%s' % (scenario.name, policy.name, seed, setting)
        self.checkpoint = policy_checkpoint(suite.policy_dir(policy, seed))
        self.seed = scenario.eval_seed + seed
        self.episodes = policy.episodes_on(scenario)
        self.args = scenario_args(suite, scenario)
        if setting == 'safety_on':
            self.args += node_args(suite)
        self.what = self.left()

    def left(self):
        return DONE if ss.eval_complete(self.run_dir, self.episodes, self.checkpoint) \
            else 'evaluate'

    def command(self, port):
        return evaluation_command(port, self.run_dir, self.checkpoint, self.seed, self.episodes,
                                  extra=['record:=true', 'safety:=%s' % str(
                                      self.setting == 'safety_on').lower()] + self.args)

    def describe(self):
        rows = ss.read_episodes(os.path.join(self.run_dir, 'eval_episodes.csv'))
        m = ss.cell_metrics(rows)
        return 'success %.0f%%, person contacts %d (robot-caused %d)' % (
            m['success_rate'], m['person_contacts'], m['robot_caused_contacts'])


def write_safety_params(suite):
    """The suite's safety node overrides into the file its evaluations load."""
    path = suite.safety_params_path()
    if path:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w') as stream:
            yaml.safe_dump(suite.safety_params, stream, sort_keys=True)


def compose_worlds(suite):
    """Writes and checks every scenario's world; exits naming the scenario on a bad one."""
    paths = [ss.write_world(s, suite.world_path(s)) for s in suite.scenarios]
    check = subprocess.run([CHECK_WORLD] + paths, capture_output=True, text=True)
    if check.returncode != 0:
        sys.exit('safety_suite: a scenario world is refused by check_world:\n' + check.stderr)
    return paths


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('suite', nargs='?', default=DEFAULT_SUITE)
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    parser.add_argument('--first-port', type=int, default=FIRST_PORT)
    parser.add_argument('--report-only', action='store_true',
                        help='only write the report from the finished runs')
    parser.add_argument('--worlds-only', action='store_true',
                        help='only compose and check the scenario worlds (<runs_root>/worlds/)')
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error('--jobs must be >= 1')
    try:
        suite = ss.load_suite(args.suite, ROOT)
    except ConfigError as exc:
        print('safety_suite: %s' % exc, file=sys.stderr)
        return 2
    start = time.monotonic()
    if args.worlds_only:
        print('\n'.join(compose_worlds(suite)))
        return 0
    if not args.report_only:
        compose_worlds(suite)
        write_safety_params(suite)
        # Policy by policy, so the first policy's table is complete before the next trains.
        for p in suite.policies:
            train = [TrainTask(suite, p, seed) for seed in p.seeds]
            code, _, _ = run_pool(train, args.jobs, 'safety suite: policy %s' % p.name,
                                  args.first_port)
            if code:
                return code
            evals = [EvalTask(suite, s, p, seed, setting) for s in suite.scenarios
                     for seed in p.seeds for setting in ss.SETTINGS]
            code, _, _ = run_pool(evals, args.jobs, 'safety suite: %s on every scenario'
                                  % p.name, args.first_port)
            if code:
                return code
        print('safety suite ran in %s' % format_duration(time.monotonic() - start), flush=True)
    write_report(suite, argv)
    return 0


def policy_training(suite):
    """Per policy: training success and greedy success on its own world, per seed."""
    out = {}
    for p in suite.policies:
        train, greedy = [], []
        for seed in p.seeds:
            folder = suite.policy_dir(p, seed)
            summary = read_json(os.path.join(folder, 'summary.json')) or {}
            if summary.get('status') != 'completed':  # an interrupted training says nothing yet
                train.append(float('nan'))
                greedy.append(float('nan'))
                continue
            train.append(100.0 * summary.get('success_rate', float('nan')))
            greedy.append(100.0 * (read_json(os.path.join(folder, 'eval_summary.json')) or {})
                          .get('success_rate', float('nan')))
        out[p.name] = {'training_success_pct': train, 'greedy_success_own_world_pct': greedy}
    return out


def write_report(suite, argv):
    from safety_suite_report import markdown
    from safety_suite_figures import scenario_figure

    results = ss.suite_results(suite)
    if suite.policies[0].name not in results:
        sys.exit('safety_suite: the evaluations of policy %r are not finished; run '
                 'make safety-scenario first' % suite.policies[0].name)
    training = policy_training(suite)
    command = ' '.join(['scripts/safety_suite.py'] + list(sys.argv[1:] if argv is None else argv))
    figures = os.path.join(suite.results, 'safety_suite')
    os.makedirs(figures if not suite.shared_root else suite.results, exist_ok=True)
    # A study variant (it shares a root) keeps its numbers, not a figure per scenario.
    figure_paths = {} if suite.shared_root else {s.name: scenario_figure(
        suite, s, results, os.path.join(figures, s.name + '.png')) for s in suite.scenarios}
    data = ss.summary_json(suite, results, suite.policies[0].name, command, ROOT)
    data['training'] = training
    with open(os.path.join(suite.results, 'safety_suite.json'), 'w') as stream:
        json.dump(json_safe(data), stream, indent=2, sort_keys=True)
        stream.write('\n')
    text = markdown(suite, results, training, figure_paths, command)
    with open(os.path.join(suite.results, 'safety_suite.md'), 'w') as stream:
        stream.write(text)
    print(text)


if __name__ == '__main__':
    sys.exit(main())
