"""Experiment sweeps: which runs a spec asks for, where they live, and what is left to do.

A spec (config/experiments/*.yaml) lists groups; a group is one learner config on one task
with several seeds. Every (group, seed) is one run folder `<runs_root>/<group>_seed<seed>`,
trained and then greedily evaluated. Whether a run is finished is read from its folder
alone, so an interrupted sweep reruns only what is unfinished. ROS-free: the process
launching lives in scripts/experiments.py.
"""

import math
import os
from dataclasses import dataclass, field
from typing import List

from ekf_dqn_learning.config import read_yaml_mapping
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.run_io import read_json_file as read_json

_GROUP_KEYS = {'name', 'label', 'algo', 'task', 'seeds', 'episodes', 'change', 'world'}
_SPEC_KEYS = {'runs_root', 'results', 'eval_episodes', 'groups', 'description'}

# What a run folder says about the work left: train, evaluate, or nothing.
TODO_TRAIN, TODO_RESUME, TODO_EVALUATE, DONE = 'train', 'resume', 'evaluate', 'done'


@dataclass
class Group:
    name: str
    label: str
    algo: str             # config/learner/<algo>.yaml
    task: str             # config/tasks/<task>/
    seeds: List[int]
    episodes: int         # 0: the learner config's run.episodes
    change: str = ''      # one line: what this group changes (study tables)
    world: str = ''       # config/worlds/<world>.yaml; empty: the launch file's default


@dataclass
class Job:
    group: Group
    seed: int
    run_dir: str          # absolute

    @property
    def name(self):
        return os.path.basename(self.run_dir)


@dataclass
class Spec:
    path: str
    runs_root: str        # absolute
    results: str          # absolute
    eval_episodes: int
    groups: List[Group] = field(default_factory=list)
    description: str = ''

    def jobs(self, only_groups=None):
        wanted = set(only_groups or [])
        return [Job(g, seed, os.path.join(self.runs_root, '%s_seed%d' % (g.name, seed)))
                for g in self.groups if not wanted or g.name in wanted for seed in g.seeds]

    def group(self, name):
        for g in self.groups:
            if g.name == name:
                return g
        raise KeyError(name)


def load_spec(path, root):
    """Parse and check a spec; relative paths in it are relative to `root` (the repo)."""
    data = read_yaml_mapping(path, 'experiment spec')
    unknown = set(data) - _SPEC_KEYS
    if unknown:
        raise ConfigError(path, 'unknown keys %s (known: %s)' % (sorted(unknown),
                                                                 sorted(_SPEC_KEYS)))
    groups = data.get('groups')
    if not isinstance(groups, list) or not groups:
        raise ConfigError(path, 'needs a non-empty list', key='groups')
    eval_episodes = data.get('eval_episodes', 20)
    if not _is_int(eval_episodes) or eval_episodes < 0:
        raise ConfigError(path, 'must be an integer >= 0', key='eval_episodes')
    spec = Spec(path=os.path.abspath(path),
                runs_root=os.path.join(root, str(data.get('runs_root', 'runs/experiments'))),
                results=os.path.join(root, str(data.get('results', 'docs/results'))),
                eval_episodes=eval_episodes, description=str(data.get('description', '')))
    names = set()
    for i, entry in enumerate(groups):
        group = _parse_group(entry, path, 'groups[%d]' % i)
        if group.name in names:
            raise ConfigError(path, 'duplicate group name %r' % group.name, key='groups[%d]' % i)
        names.add(group.name)
        for needed in ('config/learner/%s.yaml' % group.algo, 'config/tasks/%s' % group.task):
            if not os.path.exists(os.path.join(root, needed)):
                raise ConfigError(path, '%s does not exist' % needed, key='groups[%d]' % i)
        if group.world and not os.path.isfile(os.path.join(root, 'config/worlds',
                                                           group.world + '.yaml')):
            raise ConfigError(path, 'no config/worlds/%s.yaml' % group.world,
                              key='groups[%d].world' % i)
        spec.groups.append(group)
    return spec


def _is_int(value):
    return isinstance(value, int) and not isinstance(value, bool)


def _parse_group(entry, path, where):
    if not isinstance(entry, dict):
        raise ConfigError(path, 'must be a mapping', key=where)
    unknown = set(entry) - _GROUP_KEYS
    if unknown:
        raise ConfigError(path, 'unknown keys %s (known: %s)' % (sorted(unknown),
                                                                 sorted(_GROUP_KEYS)), key=where)
    for key in ('name', 'algo', 'seeds'):
        if key not in entry:
            raise ConfigError(path, 'missing %r' % key, key=where)
    seeds = entry['seeds']
    if not isinstance(seeds, list) or not seeds or not all(_is_int(s) and s >= 0 for s in seeds):
        raise ConfigError(path, 'must be a non-empty list of integers >= 0', key=where + '.seeds')
    if len(set(seeds)) != len(seeds):
        raise ConfigError(path, 'repeats a seed', key=where + '.seeds')
    episodes = entry.get('episodes', 0)
    if not _is_int(episodes) or episodes < 0:
        raise ConfigError(path, 'must be an integer >= 0', key=where + '.episodes')
    name = str(entry['name'])
    if not name or '/' in name or name.startswith('.'):
        raise ConfigError(path, 'must be a plain folder name', key=where + '.name')
    return Group(name=name, label=str(entry.get('label', name)), algo=str(entry['algo']),
                 task=str(entry.get('task', 'default')), seeds=list(seeds), episodes=episodes,
                 change=str(entry.get('change', '')), world=str(entry.get('world', '')))


def job_todo(job, eval_episodes):
    """What is left for `job`, read from its folder: train, resume, evaluate or done."""
    summary = read_json(os.path.join(job.run_dir, 'summary.json'))
    if summary is None or summary.get('status') != 'completed':
        checkpoints = os.path.join(job.run_dir, 'checkpoints')
        has_checkpoint = os.path.isdir(checkpoints) and any(
            f.startswith('checkpoint_') and f.endswith('.pt') for f in os.listdir(checkpoints))
        return TODO_RESUME if has_checkpoint else TODO_TRAIN
    if eval_episodes > 0:
        evaluation = read_json(os.path.join(job.run_dir, 'eval_summary.json'))
        if evaluation is None or evaluation.get('episodes') != eval_episodes:
            return TODO_EVALUATE
    return DONE


class Progress:
    """Runs done / total and an ETA from the mean wall time of the runs this sweep finished."""

    def __init__(self, total, already_done, workers):
        self.total = int(total)
        self.done = int(already_done)
        self.workers = max(1, int(workers))
        self._durations = []

    def finished(self, seconds):
        self.done += 1
        self._durations.append(float(seconds))

    def eta_seconds(self):
        left = self.total - self.done
        if left <= 0:
            return 0.0
        if not self._durations:
            return float('nan')
        mean = sum(self._durations) / len(self._durations)
        return mean * math.ceil(left / float(self.workers))

    def line(self):
        eta = self.eta_seconds()
        eta_text = '?' if math.isnan(eta) else format_duration(eta)
        return '%d/%d runs done, ETA %s' % (self.done, self.total, eta_text)


def format_duration(seconds):
    seconds = int(round(seconds))
    if seconds >= 3600:
        return '%dh%02dm' % (seconds // 3600, seconds % 3600 // 60)
    if seconds >= 60:
        return '%dm%02ds' % (seconds // 60, seconds % 60)
    return '%ds' % seconds
