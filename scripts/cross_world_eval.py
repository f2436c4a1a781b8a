#!/usr/bin/env python3
"""Every policy of a world sweep, greedy on every world of it and on the paper's track.

    scripts/cross_world_eval.py config/experiments/generated_worlds.yaml [--jobs N]
        [--track-policy runs/reproduce/ekf_dqn_p1_seed0] [--eval-worlds generated/room_1,...]

A policy is a group's run (named <group>_seed<N> when the group has several seeds); the
track policy is `make reproduce`'s EKF-DQN(1) run of seed 0 (skipped with a note when it
is not there).
The worlds are the track and each group's `world`, or the track and --eval-worlds (names
under config/worlds/) for policies trained on many worlds (config/experiments/multiworld.yaml).
Each (policy, world) cell is a greedy evaluation of the policy's network (its validation-
selected one when it validated, else its final one: run_io.policy_checkpoint), 20
episodes, evaluation seed 0, in <runs_root>/cross/<policy>_on_<world>/. Resumable: a
finished cell is skipped. Then <results>/cross_world.md: training and greedy success per
world, and the matrix of greedy success (rows: trained on, columns: evaluated on); and
<results>/worlds.png, every world drawn with its own policy's greedy success.
Exit 1 when an evaluation failed, 2 on a bad spec.
"""

import argparse
import math
import os
import sys

import yaml
from scipy import stats as scipy_stats

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))

from experiments import DONE, evaluation_command, run_pool  # noqa: E402

from ekf_dqn_experiments import safety_suite as ss  # noqa: E402
from ekf_dqn_experiments import stats  # noqa: E402
from ekf_dqn_experiments.sweep import load_spec, read_json  # noqa: E402
from ekf_dqn_learning.errors import ConfigError  # noqa: E402
from ekf_dqn_learning.run_io import policy_checkpoint  # noqa: E402

FIRST_PORT = 11611
EPISODES = 20
TRACK = 'track'


class CrossEval:
    """One (policy, world) cell: the policy's network, greedy on the world."""

    def __init__(self, root, policy, policy_dir, algo, world, world_file):
        self.algo = algo
        self.run_dir = os.path.join(root, '%s_on_%s' % (policy, world))
        self.name = os.path.basename(self.run_dir)
        self.checkpoint = policy_checkpoint(policy_dir)
        self.world_file = world_file
        self.what = self.left()

    def left(self):
        return DONE if ss.eval_complete(self.run_dir, EPISODES, self.checkpoint) else 'evaluate'

    def command(self, port):
        return evaluation_command(port, self.run_dir, self.checkpoint, 0, EPISODES, self.algo,
                                  extra=['world:=%s' % self.world_file])

    def describe(self):
        return 'greedy success %.0f%%' % greedy(self.run_dir)


def greedy(run_dir):
    """Greedy success (%) of an evaluation folder, None when it did not finish."""
    summary = read_json(os.path.join(run_dir, 'eval_summary.json')) or {}
    rate = summary.get('success_rate')
    return None if rate is None else 100.0 * rate


def world_path(name):
    return os.path.join(ROOT, 'config', 'worlds', name + '.yaml')


def policy_name(job):
    """A policy's name in the matrix: its group's, with the seed when the group has several."""
    return '%s_seed%d' % (job.group.name, job.seed) if len(job.group.seeds) > 1 else job.group.name


def policies_and_worlds(spec, track_policy, eval_worlds=()):
    """[(name, run dir, algo)], [(name, world file)] of a world sweep, the track first; the
    worlds are the groups' own unless `eval_worlds` names them. A policy is evaluated with
    its group's learner config (the state must be the one it was trained on)."""
    policies, worlds = [], [(TRACK, world_path(TRACK))]
    worlds += [(os.path.basename(name), world_path(name)) for name in eval_worlds]
    if os.path.isfile(os.path.join(track_policy, 'checkpoints', 'final.pt')):
        policies.append((TRACK, track_policy, 'ekf_dqn_p1'))
    else:
        print('cross_world_eval: no track policy at %s (make reproduce writes it): its row '
              'is left out' % track_policy, flush=True)
    for job in spec.jobs():
        policies.append((policy_name(job), job.run_dir, job.group.algo))
        if not eval_worlds and job.seed == job.group.seeds[0]:
            worlds.append((job.group.name, world_path(job.group.world)))
    return policies, worlds


def cell(value):
    return '—' if value is None else '%.0f' % value


def markdown(spec, policies, worlds, root, command_tail=''):
    """The page: per world the run's training and greedy success, then the matrix."""
    lines = ['# %s' % (spec.description or 'Policies across worlds'), '',
             'Written by `scripts/cross_world_eval.py %s%s` from the runs of '
             '`scripts/experiments.py %s`.' % (os.path.relpath(spec.path, ROOT), command_tail,
                                               os.path.relpath(spec.path, ROOT)), '',
             '| world | training success % | greedy success % (its own run) |', '|---|---|---|']
    for name, run_dir, _ in policies:
        train = read_json(os.path.join(run_dir, 'summary.json')) or {}
        rate = train.get('success_rate')
        lines.append('| %s | %s | %s |' % (name, cell(None if rate is None else 100 * rate),
                                           cell(greedy(run_dir))))
    lines += ['', 'Greedy success % of each policy (row: the world it was trained on) on every '
              'world (column), 20 episodes each, evaluation seed 0:', '',
              '| trained on \\ evaluated on | ' + ' | '.join(w for w, _ in worlds) + ' | others |',
              '|---|' + '---|' * (len(worlds) + 1)]
    for name, _, _ in policies:
        values = [greedy(os.path.join(root, '%s_on_%s' % (name, w))) for w, _ in worlds]
        others = [v for (w, _), v in zip(worlds, values) if w != name and v is not None]
        mean = sum(others) / len(others) if others else None
        lines.append('| %s | ' % name + ' | '.join(
            ('**%s**' % cell(v)) if w == name else cell(v)
            for (w, _), v in zip(worlds, values)) + ' | %s |' % cell(mean))
    lines += ['', '"others": the mean over the worlds the policy was not trained on; bold: '
              'the world it was trained on.', '', '![every world](worlds.png)', '']
    return '\n'.join(lines)


def held_out_means(spec, root, eval_worlds):
    """{group: {seed: mean greedy success % over `eval_worlds`}}, for the runs whose every
    evaluation there finished."""
    means = {}
    for job in spec.jobs():
        values = [greedy(os.path.join(root, '%s_on_%s' % (policy_name(job), os.path.basename(w))))
                  for w in eval_worlds]
        if values and None not in values:
            means.setdefault(job.group.name, {})[job.seed] = sum(values) / len(values)
    return means


def held_out_lines(means, comparisons):
    """The held-out table and, per (a, b) of `comparisons`, b against a: the paired t-test
    over their common seeds, Welch's t-test and a bootstrap interval of the difference."""
    lines = ['## Held-out worlds', '', 'Mean greedy success % over the `--eval-worlds`, per '
             'seed, and the mean over seeds with its 95 % t interval:', '',
             '| group | per seed | mean |', '|---|---|---|']
    for group, seeds in means.items():
        values = [seeds[s] for s in sorted(seeds)]
        lines.append('| %s | %s | %s |' % (
            group, ', '.join('%d: %.1f' % (s, seeds[s]) for s in sorted(seeds)),
            stats.format_mean_ci(values, 1) if len(values) > 1 else '%.1f' % values[0]))
    for a, b in comparisons:
        common = sorted(set(means.get(a, {})) & set(means.get(b, {})))
        if len(common) < 2:
            lines += ['', '- %s against %s: fewer than two common seeds, no test.' % (b, a)]
            continue
        before = [means[a][s] for s in common]
        after = [means[b][s] for s in common]
        paired = scipy_stats.ttest_rel(after, before)
        welch = stats.welch_t_test(after, before)
        boot = stats.bootstrap_diff_ci(after, before)
        lines += ['', '- %s against %s, seeds %s: %+.1f points (paired t = %.2f, p = %.3f; '
                  'Welch t = %.2f, p = %.3f; bootstrap 95 %% interval of the difference of '
                  'means, seeds resampled independently: [%+.1f, %+.1f]).'
                  % (b, a, ', '.join(map(str, common)), boot.estimate, paired.statistic,
                     paired.pvalue, welch.t, welch.p, boot.low, boot.high)]
    return lines + ['']


def worlds_figure(policies, worlds, root, out):
    """Every world of the matrix drawn, titled with its own policy's greedy success."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from ekf_dqn_experiments.world_drawing import draw_world
    columns = 4
    rows = math.ceil(len(worlds) / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 3.0 * rows))
    trained = {name for name, _, _ in policies}
    for ax, (name, path) in zip(axes.flat, worlds):
        with open(path) as stream:
            draw_world(ax, yaml.safe_load(stream))
        own = greedy(os.path.join(root, '%s_on_%s' % (name, name))) if name in trained else None
        ax.set_title(name if own is None else '%s: greedy %s %%' % (name, cell(own)), fontsize=9)
        ax.set_aspect('equal')
        ax.autoscale_view()
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(worlds):]:
        ax.axis('off')
    figure.tight_layout()
    figure.savefig(out, dpi=90)
    plt.close(figure)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('spec')
    parser.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    parser.add_argument('--track-policy',
                        default=os.path.join(ROOT, 'runs', 'reproduce', 'ekf_dqn_p1_seed0'))
    parser.add_argument('--eval-worlds', default='',
                        help='comma-separated worlds under config/worlds/ (default: the groups\')')
    parser.add_argument('--compare', default='',
                        help='with --eval-worlds: A,B[;C,D]: group B against group A on the '
                        'held-out worlds (paired over common seeds)')
    args = parser.parse_args(argv)
    eval_worlds = [w for w in args.eval_worlds.split(',') if w]
    comparisons = [tuple(pair.split(',')) for pair in args.compare.split(';') if pair]
    if any(len(pair) != 2 for pair in comparisons) or (comparisons and not eval_worlds):
        print('cross_world_eval: --compare takes A,B[;C,D] and needs --eval-worlds',
              file=sys.stderr)
        return 2
    unknown = [w for w in eval_worlds if not os.path.isfile(world_path(w))]
    if unknown:
        print('cross_world_eval: no config/worlds/%s.yaml' % '.yaml, '.join(unknown),
              file=sys.stderr)
        return 2
    try:
        spec = load_spec(args.spec, ROOT)
    except ConfigError as exc:
        print('cross_world_eval: %s' % exc, file=sys.stderr)
        return 2
    unknown = sorted({g for pair in comparisons for g in pair} - {g.name for g in spec.groups})
    if unknown:
        print('cross_world_eval: --compare: no group %s in %s' % (', '.join(unknown), args.spec),
              file=sys.stderr)
        return 2
    policies, worlds = policies_and_worlds(spec, args.track_policy, eval_worlds)
    root = os.path.join(spec.runs_root, 'cross')
    missing = [n for n, d, _ in policies
               if not os.path.isfile(os.path.join(d, 'checkpoints', 'final.pt'))]
    if missing:
        print('cross_world_eval: not trained yet: %s (run scripts/experiments.py %s first)'
              % (', '.join(missing), args.spec), file=sys.stderr)
        return 2
    tasks = [CrossEval(root, p, d, a, w, f) for p, d, a in policies for w, f in worlds]
    code, _, _ = run_pool(tasks, args.jobs, 'cross-world evaluation', FIRST_PORT)
    os.makedirs(spec.results, exist_ok=True)
    out = os.path.join(spec.results, 'cross_world.md')
    with open(out, 'w') as stream:
        tail = ' --eval-worlds %s' % ','.join(eval_worlds) if eval_worlds else ''
        tail += " --compare '%s'" % args.compare if comparisons else ''
        stream.write(markdown(spec, policies, worlds, root, tail))
        if eval_worlds:
            means = held_out_means(spec, root, eval_worlds)
            stream.write('\n'.join(held_out_lines(means, comparisons)))
    figure = os.path.join(spec.results, 'worlds.png')
    worlds_figure(policies, worlds, root, figure)
    print('wrote %s and %s' % (os.path.relpath(out, ROOT), os.path.relpath(figure, ROOT)))
    return code


if __name__ == '__main__':
    sys.exit(main())
