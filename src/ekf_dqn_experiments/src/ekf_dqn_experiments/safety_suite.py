"""The safety scenario suite: which policies and greedy evaluations it asks for, the worlds it
composes, and the metrics and statistics of every scenario. ROS-free; the launching is in
scripts/safety_suite.py.

A suite (config/experiments/safety_suite.yaml) lists scenarios and policies. A scenario
(config/scenarios/NAME.yaml) is a base world plus, optionally, the people that replace the
base world's, with its evaluation seed and episode count. A policy is a learner config
trained on some seeds, on the empty track or on a scenario, with or without the safety node.
Every (policy, seed) drives every scenario greedily with the safety node off and on.
"""

import copy
import math
import os
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np
import yaml

from ekf_dqn_learning.config import read_yaml_mapping
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.run_io import read_json_file as read_json

from .safety_report import fisher_p, read_episodes

SETTINGS = ('safety_off', 'safety_on')
SETTING_TITLES = {'safety_off': 'safety node off', 'safety_on': 'safety node on'}
_SCENARIO_KEYS = {'description', 'world', 'people', 'people_yield', 'eval_seed', 'episodes'}
_SUITE_KEYS = {'description', 'runs_root', 'results', 'scenarios', 'policies', 'shared_root',
               'safety_params', 'locator'}
# The perception backends the suite can evaluate are the network ones (ssd and hog see real
# people; a suite of capsule people has no use for them), listed with their models here.
BACKENDS_FILE = os.path.join('src', 'ekf_dqn_safety', 'models', 'network_backends.yaml')
_POLICY_KEYS = {'name', 'label', 'algo', 'seeds', 'episodes', 'scenario', 'safety',
                'eval_episodes'}


@dataclass
class Scenario:
    name: str
    path: str                       # the scenario file, absolute
    description: str
    world: str                      # base world file, absolute
    people: Optional[list]          # replaces the base world's people; None keeps them
    people_yield: Optional[bool]    # simulator people_yield; None: config/sim.yaml's
    eval_seed: int
    episodes: int                   # greedy episodes per policy seed and setting


@dataclass
class Policy:
    name: str
    label: str
    algo: str                       # config/learner/<algo>.yaml
    seeds: List[int]
    episodes: int = 0               # training episodes; 0: the learner config's
    scenario: str = ''              # trained on this scenario's world; '': the empty track
    safety: bool = False            # trained with the safety node in the loop
    eval_episodes: int = 0          # greedy episodes per seed and setting; 0: the scenario's

    def episodes_on(self, scenario):
        return self.eval_episodes or scenario.episodes


@dataclass
class Suite:
    path: str
    runs_root: str
    results: str
    description: str = ''
    scenarios: List[Scenario] = field(default_factory=list)
    policies: List[Policy] = field(default_factory=list)
    # A study of the safety node's parameters shares the policies and the node-off
    # evaluations (which no node parameter changes) of `shared_root`; '' : runs_root. A policy
    # trained with the node in the loop is trained with the suite's node, so it cannot be
    # shared (load_suite refuses it).
    shared_root: str = ''
    safety_params: dict = field(default_factory=dict)  # overrides config/safety/safety_node.yaml
    locator: str = ''  # the safety node's perception backend; '': its config's

    def scenario(self, name):
        for s in self.scenarios:
            if s.name == name:
                return s
        raise KeyError(name)

    def world_path(self, scenario):
        """Where the composed world of `scenario` is written (and read by the simulator)."""
        return os.path.join(self.runs_root, 'worlds', scenario.name + '.yaml')

    def policy_dir(self, policy, seed):
        return os.path.join(self.shared_root or self.runs_root, 'policies',
                            '%s_seed%d' % (policy.name, seed))

    def eval_dir(self, scenario, policy, seed, setting):
        root = self.shared_root if setting == 'safety_off' and self.shared_root else self.runs_root
        return os.path.join(root, scenario.name, '%s_seed%d' % (policy.name, seed), setting)

    def safety_params_path(self):
        """The node's overrides as the launch loads them; None when there are none."""
        return os.path.join(self.runs_root, 'safety_params.yaml') if self.safety_params else None


def _is_int(value):
    return isinstance(value, int) and not isinstance(value, bool)


def _known_keys(data, known, path, key=None):
    unknown = set(data) - known
    if unknown:
        raise ConfigError(path, 'unknown keys %s (known: %s)' % (sorted(unknown), sorted(known)),
                          key=key)


def _int(data, key, path, default, minimum):
    value = data.get(key, default)
    if not _is_int(value) or value < minimum:
        raise ConfigError(path, 'must be an integer >= %d' % minimum, key=key)
    return value


def load_scenario(path, root):
    """Parse and check a scenario file; its `world` is relative to `root` (the repo)."""
    data = read_yaml_mapping(path, 'scenario')
    _known_keys(data, _SCENARIO_KEYS, path)
    if not isinstance(data.get('world'), str):
        raise ConfigError(path, 'needs a world file (relative to the repository)', key='world')
    world = os.path.join(root, data['world'])
    if not os.path.isfile(world):
        raise ConfigError(path, 'no such world file %s' % data['world'], key='world')
    people = data.get('people')
    if people is not None and not isinstance(people, list):
        raise ConfigError(path, 'must be a list of people (world-file format)', key='people')
    people_yield = data.get('people_yield')
    if people_yield is not None and not isinstance(people_yield, bool):
        raise ConfigError(path, 'must be true or false', key='people_yield')
    name = os.path.splitext(os.path.basename(path))[0]
    return Scenario(name=name, path=os.path.abspath(path),
                    description=str(data.get('description', name)), world=world,
                    people=people, people_yield=people_yield,
                    eval_seed=_int(data, 'eval_seed', path, 0, 0),
                    episodes=_int(data, 'episodes', path, 10, 1))


def network_backends(root):
    """{backend name: (the node's ~locator, absolute model path)} from BACKENDS_FILE."""
    path = os.path.join(root, BACKENDS_FILE)
    data = read_yaml_mapping(path, 'safety network backends')
    models = os.path.dirname(path)
    backends = {}
    for name, entry in data.items():
        if not isinstance(entry, dict) or set(entry) != {'locator', 'model'}:
            raise ConfigError(path, 'needs exactly the keys locator and model', key=str(name))
        backends[str(name)] = (str(entry['locator']), os.path.join(models, str(entry['model'])))
    return backends


def load_suite(path, root):
    """Parse and check a suite; scenarios are config/scenarios/<name>.yaml under `root`."""
    data = read_yaml_mapping(path, 'safety suite')
    _known_keys(data, _SUITE_KEYS, path)
    suite = Suite(path=os.path.abspath(path),
                  runs_root=os.path.join(root, str(data.get('runs_root', 'runs/safety_suite'))),
                  results=os.path.join(root, str(data.get('results', 'docs/results'))),
                  description=str(data.get('description', '')))
    if 'shared_root' in data:
        suite.shared_root = os.path.join(root, str(data['shared_root']))
    params = data.get('safety_params', {})
    if not isinstance(params, dict):
        raise ConfigError(path, 'must be a mapping of safety node keys (config/safety/'
                          'safety_node.yaml format)', key='safety_params')
    suite.safety_params = params
    locator = data.get('locator', '')
    if locator:
        backends = network_backends(root)
        if locator not in backends:
            raise ConfigError(path, 'must be one of %s' % sorted(backends), key='locator')
    suite.locator = locator
    names = data.get('scenarios')
    if not isinstance(names, list) or not names or len(set(map(str, names))) != len(names):
        raise ConfigError(path, 'needs a list of distinct scenario names', key='scenarios')
    for name in names:
        scenario_path = os.path.join(root, 'config', 'scenarios', '%s.yaml' % name)
        if not os.path.isfile(scenario_path):
            raise ConfigError(path, 'no config/scenarios/%s.yaml' % name, key='scenarios')
        suite.scenarios.append(load_scenario(scenario_path, root))
    policies = data.get('policies')
    if not isinstance(policies, list) or not policies:
        raise ConfigError(path, 'needs a non-empty list', key='policies')
    for i, entry in enumerate(policies):
        suite.policies.append(_parse_policy(entry, path, 'policies[%d]' % i, suite, root))
    if len({p.name for p in suite.policies}) != len(suite.policies):
        raise ConfigError(path, 'policy names must be distinct', key='policies')
    if suite.shared_root and any(p.safety for p in suite.policies):
        raise ConfigError(path, 'a policy trained with the safety node (safety: true) is '
                          'trained with this suite\'s node and cannot come from shared_root',
                          key='shared_root')
    return suite


def _parse_policy(entry, path, where, suite, root):
    if not isinstance(entry, dict):
        raise ConfigError(path, 'must be a mapping', key=where)
    _known_keys(entry, _POLICY_KEYS, path, key=where)
    for key in ('name', 'algo', 'seeds'):
        if key not in entry:
            raise ConfigError(path, 'missing %r' % key, key=where)
    seeds = entry['seeds']
    if not isinstance(seeds, list) or not seeds or not all(_is_int(s) and s >= 0 for s in seeds) \
            or len(set(seeds)) != len(seeds):
        raise ConfigError(path, 'must be a list of distinct integers >= 0', key=where + '.seeds')
    algo = str(entry['algo'])
    if not os.path.isfile(os.path.join(root, 'config', 'learner', algo + '.yaml')):
        raise ConfigError(path, 'no config/learner/%s.yaml' % algo, key=where + '.algo')
    scenario = str(entry.get('scenario', ''))
    if scenario and scenario not in {s.name for s in suite.scenarios}:
        raise ConfigError(path, 'scenario %r is not in the suite' % scenario,
                          key=where + '.scenario')
    safety = entry.get('safety', False)
    if not isinstance(safety, bool):
        raise ConfigError(path, 'must be true or false', key=where + '.safety')
    return Policy(name=str(entry['name']), label=str(entry.get('label', entry['name'])),
                  algo=algo, seeds=list(seeds), episodes=_int(entry, 'episodes', path, 0, 0),
                  scenario=scenario, safety=safety,
                  eval_episodes=_int(entry, 'eval_episodes', path, 0, 0))


def compose_world(scenario):
    """The world-file mapping of `scenario`: its base world with the people replaced."""
    with open(scenario.world) as stream:
        world = yaml.safe_load(stream)
    world = copy.deepcopy(world)
    world['name'] = scenario.name
    if scenario.people is not None:
        world['people'] = copy.deepcopy(scenario.people)
    return world


def write_world(scenario, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + '.tmp'
    with open(tmp, 'w') as stream:
        stream.write('# Written by scripts/safety_suite.py from %s; do not edit.\n'
                     % os.path.basename(scenario.path))
        yaml.safe_dump(compose_world(scenario), stream, sort_keys=False)
    os.replace(tmp, path)
    return path


def eval_complete(run_dir, episodes, checkpoint=None):
    """The evaluation in `run_dir` finished all its episodes (of `checkpoint`'s network when
    given: a cell made with a run's final.pt before the run had a selected.pt is redone)."""
    path = os.path.join(run_dir, 'eval_episodes.csv')
    summary = read_json(os.path.join(run_dir, 'eval_summary.json'))
    if summary is None or not os.path.isfile(path) or len(read_episodes(path)) != episodes:
        return False
    if checkpoint is None:
        return True
    # Evaluations written before eval_summary.json named its network drove final.pt.
    driven = (summary.get('policy') or {}).get('checkpoint') or 'final.pt'
    return driven == os.path.basename(checkpoint)


# ----------------------------------------------------------------------------- metrics

def cell_metrics(rows):
    """The suite's metrics over the greedy episodes `rows` (eval_episodes.csv rows)."""
    n = len(rows)

    def count(col):
        return sum(int(r[col]) for r in rows)
    separations = [float(r['min_person_separation']) for r in rows
                   if float(r['min_person_separation']) >= 0.0]
    speeds = [float(r['contact_speed']) for r in rows if int(r['hit_person'])]
    return {
        'episodes': n,
        'person_contacts': count('hit_person'),
        'robot_caused_contacts': count('robot_caused_contact'),
        'min_separation_median_m': float(np.median(separations)) if separations else math.nan,
        'min_separation_m': separations,
        'contact_speeds_mps': speeds,
        'success_rate': 100.0 * count('success') / n if n else math.nan,
        'successes': count('success'),
        'wall_collisions': count('collision'),
        'timeouts': count('timeout'),
        'mean_episode_s': sum(float(r['sim_s']) for r in rows) / n if n else math.nan,
        'braked_episodes': count('safety_braked'),
        'braked_ticks': count('safety_braked_ticks'),
    }


def wilson(k, n, z=1.959963984540054):
    """Wilson score interval of a proportion k / n."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def difference_ci(k1, n1, k2, n2):
    """95 % interval of p2 - p1 (Newcombe's hybrid score interval, his method 10)."""
    p1, p2 = k1 / n1, k2 / n2
    l1, u1 = wilson(k1, n1)
    l2, u2 = wilson(k2, n2)
    d = p2 - p1
    return d - math.sqrt((p2 - l2) ** 2 + (u1 - p1) ** 2), \
        d + math.sqrt((u2 - p2) ** 2 + (p1 - l1) ** 2)


def reduction_pct(off, on):
    return 100.0 * (off - on) / off if off else math.nan


def compare(off, on):
    """Off vs on: contact reductions with Fisher's exact test, success change with its
    interval (points)."""
    n_off, n_on = off['episodes'], on['episodes']
    low, high = difference_ci(off['successes'], n_off, on['successes'], n_on)
    return {
        'person_contact_reduction_pct': reduction_pct(off['person_contacts'],
                                                      on['person_contacts']),
        'person_contact_p': fisher_p(off['person_contacts'], n_off, on['person_contacts'], n_on),
        'robot_caused_reduction_pct': reduction_pct(off['robot_caused_contacts'],
                                                    on['robot_caused_contacts']),
        'robot_caused_p': fisher_p(off['robot_caused_contacts'], n_off,
                                   on['robot_caused_contacts'], n_on),
        'success_change_points': on['success_rate'] - off['success_rate'],
        'success_change_ci95_points': [100.0 * low, 100.0 * high],
        'success_p': fisher_p(off['successes'], n_off, on['successes'], n_on),
    }


def pooled_rows(suite, scenario, policy, setting):
    """Every greedy episode of `policy` (all its seeds) on `scenario` in `setting`."""
    rows = []
    for seed in policy.seeds:
        rows += read_episodes(os.path.join(suite.eval_dir(scenario, policy, seed, setting),
                                           'eval_episodes.csv'))
    return rows


def evaluated(suite, policy):
    """Every greedy evaluation of `policy` is finished."""
    return all(eval_complete(suite.eval_dir(s, policy, seed, setting), policy.episodes_on(s))
               for s in suite.scenarios for seed in policy.seeds for setting in SETTINGS)


def suite_results(suite):
    """{policy: {scenario: {setting: metrics, 'comparison': ...}}} from the run folders, for
    the policies whose every evaluation is finished."""
    out = {}
    for policy in suite.policies:
        if not evaluated(suite, policy):
            continue
        per = {}
        for scenario in suite.scenarios:
            cell = {s: cell_metrics(pooled_rows(suite, scenario, policy, s)) for s in SETTINGS}
            cell['comparison'] = compare(cell['safety_off'], cell['safety_on'])
            per[scenario.name] = cell
        out[policy.name] = per
    return out


JSON_KEYS = ('episodes', 'person_contacts', 'robot_caused_contacts', 'min_separation_median_m',
             'success_rate', 'wall_collisions', 'mean_episode_s', 'timeouts', 'braked_ticks')


def summary_json(suite, results, headline, command, root):
    """docs/results/safety_suite.json: `scenarios` holds the `headline` policy's numbers in
    the shape {NAME: {"safety_off": M, "safety_on": M}}; `policies` every policy's."""
    def cells(per):
        return {name: dict({s: {k: per[name][s][k] for k in JSON_KEYS} for s in SETTINGS},
                           comparison=per[name]['comparison'])
                for name in per}
    return {
        'command': command, 'suite': os.path.relpath(suite.path, root),
        'headline_policy': headline,
        'scenarios': cells(results[headline]),
        'policies': {p.name: {'label': p.label, 'seeds': p.seeds,
                              'scenarios': cells(results[p.name])}
                     for p in suite.policies if p.name in results},
        'not_evaluated': [p.name for p in suite.policies if p.name not in results],
    }
