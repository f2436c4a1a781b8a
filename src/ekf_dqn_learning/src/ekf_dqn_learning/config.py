"""Learner configuration: defaults, YAML loading with `extends`, merge and validation.

Every key a config file may set is in DEFAULTS; a file only lists what it changes.
Types are taken from the defaults (an int is accepted where a float is expected), so a
typo or a mistyped value fails at load time with the file and the dotted key, instead
of hours into a run.
"""

import copy
import math
import os

import yaml

from .errors import ConfigError

ALGORITHMS = ('dqn', 'ekf_dqn', 'qlearning')
FEATURE_SOURCES = ('measured', 'ekf_prediction')
LOSSES = ('mse', 'huber')
UPDATE_SCHEDULES = ('per_step', 'per_episode')
EPSILON_KINDS = ('exponential', 'linear')
EPSILON_UNITS = ('episode', 'step')
# What qlearning.state_features may pick: the measured state, and the DQN features that
# features.heading, target_one_hot and target_relative switch on (target_0..target_N, N
# the number of targets: one more than the targets, for "all reached").
STATE_FEATURE_NAMES = ('x', 'y', 'v', 'omega')
_OPTIONAL_STATE_FEATURES = {'sin_yaw': 'heading', 'cos_yaw': 'heading',
                            'target_bearing_sin': 'target_relative',
                            'target_bearing_cos': 'target_relative',
                            'target_distance': 'target_relative'}

DEFAULTS = {
    'algorithm': 'dqn',
    'run': {
        'name': 'dqn',
        'seed': 0,
        'episodes': 150,
        # A checkpoint costs ~20-40 ms and 1.4 MB (DQN, full replay) against ~250 ms per
        # episode, so every episode: a hard kill loses at most the episode it interrupts.
        'checkpoint_every': 1,
        # A newer checkpoint deletes the one before it unless that one's episode count is a
        # multiple of this: disk stays at one checkpoint per this many episodes.
        'keep_checkpoint_every': 10,
        'eval_episodes': 10,
        # Greedy evaluation of the final network right after training (learner_node).
        'evaluate_after_training': False,
        # Every episode starts at a pose drawn around the world's start (random_xy,
        # random_theta of the world file), training and evaluation alike.
        'randomize_start': False,
        # Train on these worlds instead of ~world_file's alone: each training episode is
        # one of them, drawn from (seed, episode). Names relative to ~worlds_dir
        # (config/worlds/; e.g. generated/room_101), ".yaml" optional; each needs
        # ~world_file's number of targets. Greedy evaluation stays on ~world_file.
        # Empty: ~world_file only.
        'training_worlds': [],
        'plot': True,
    },
    # Wheel angular velocities (w_l, w_r) in rad/s, one pair per discrete action.
    'actions': [[3.0, 3.0], [1.5, 1.0], [1.0, 1.5]],
    'robot': {
        'wheel_radius': 0.0975,
        'wheel_separation': 0.331,
    },
    'features': {
        'source': 'measured',
        'prediction_horizon': 1,
        # Same datum as config/datum.yaml; learner_node takes ~datum from that file.
        'gps_datum': {'latitude': 40.4168, 'longitude': -3.7038, 'altitude': 650.0},
        'normalise': True,
        # Centre and half-width of config/worlds/track.yaml's room (x -1.5..7.5, y -2..6.5).
        'position_center': [3.0, 2.25],
        'position_scale': 4.5,
        'speed_scale': 0.6,
        'omega_scale': 3.6,
        # The source's x, y in the map frame (the paper's state). false: an egocentric state
        # for the DQN family (what is near, where the target is), for more than one world.
        'position': True,
        'heading': False,
        'target_one_hot': False,
        'num_targets': 3,
        'sonar': False,
        'sonar_count': 16,
        'sonar_max_range': 5.0,
        # Bearing (sin, cos) and distance of the active target from the source's own pose.
        'target_relative': False,
        # Target centres (m, map) in visiting order; learner_node reads them from the world
        # file it is given (~world_file). These are config/worlds/track.yaml's.
        'target_centres': [[3.0, 0.0], [5.5, 1.7], [4.5, 4.6]],
    },
    'reward': {
        'collision_penalty': 1.0,
        'target_bonus': 1.0,
        'target_includes_progress': False,
        # Per tick ending with anything nearer to a sonar than proximity_range (m); 0: off.
        'proximity_penalty': 0.0,
        'proximity_range': 0.35,
    },
    'epsilon': {
        'kind': 'exponential',
        'start': 1.0,
        'decay': 0.995,
        'minimum': 0.01,
        'linear_episodes': 100,
        # What the schedule counts: episodes (the paper's text) or training steps (the
        # reading common in Keras DQN code, decay applied after every action).
        'per': 'episode',
    },
    'learning': {
        'gamma': 0.95,
        'terminal_on_timeout': True,
    },
    'dqn': {
        'hidden_layers': [200, 200],
        'learning_rate': 0.001,
        'batch_size': 64,
        'replay_capacity': 6000,
        'sample_with_replacement': False,
        'learning_starts': 64,
        'update_schedule': 'per_step',
        'updates_per_step': 1,
        'updates_per_episode': 50,
        'target_network': False,
        'target_sync_every': 500,
        'double_dqn': False,
        'loss': 'mse',
        'huber_delta': 1.0,
        'grad_clip_norm': 0.0,
        # Steps summed into each stored return before bootstrapping (1: one-step DQN).
        'n_step': 1,
        # Per-update decay of an exponential moving average of the online network's weights;
        # > 0: that average is the greedy policy (validation rounds, selected.pt, policy files,
        # evaluation) while training still explores with the online network. 0: off.
        'policy_average_decay': 0.0,
    },
    # Greedy validation rounds during training; the best round's network is the run's policy
    # (checkpoints/selected.pt, what evaluation and every consumer of a run drive). See
    # validation.py for the episodes and the rule.
    'validation': {
        'every': 0,       # episodes between rounds; 0: no validation, the final network
        'start': 0,       # the first round after this many episodes (and one after the last)
        'episodes': 10,   # greedy episodes per round, the same ones every round
        # Worlds the rounds drive, episode i in worlds[i % len] (names as run.training_worlds'),
        # e.g. rooms neither trained on nor evaluated on; empty: ~world_file, as evaluation.
        'worlds': [],
    },
    'qlearning': {
        'alpha': 0.1,
        'state_features': ['x', 'y', 'v'],
        'bins': [20, 20, 5],
        'low': [-1.5, -2.0, 0.0],
        'high': [7.5, 6.5, 0.6],
    },
}

_CHOICES = {
    'algorithm': ALGORITHMS,
    'features.source': FEATURE_SOURCES,
    'dqn.loss': LOSSES,
    'dqn.update_schedule': UPDATE_SCHEDULES,
    'epsilon.kind': EPSILON_KINDS,
    'epsilon.per': EPSILON_UNITS,
}

# Keys whose value must be a strictly positive number.
_POSITIVE = (
    'run.episodes', 'run.checkpoint_every', 'run.keep_checkpoint_every',
    'features.position_scale', 'features.speed_scale', 'features.omega_scale',
    'features.num_targets', 'features.sonar_count', 'features.sonar_max_range',
    'robot.wheel_radius', 'robot.wheel_separation', 'dqn.learning_rate', 'dqn.batch_size',
    'dqn.replay_capacity', 'dqn.updates_per_step', 'dqn.target_sync_every',
    'dqn.huber_delta', 'dqn.n_step', 'epsilon.linear_episodes', 'validation.episodes',
    'reward.proximity_range',
)
_NON_NEGATIVE = (
    # 0: the EKF's filtered state (EKF-DQN(0)); p >= 1: its p-step-ahead prediction.
    'features.prediction_horizon',
    'run.seed', 'run.eval_episodes', 'dqn.learning_starts', 'dqn.updates_per_episode',
    'dqn.grad_clip_norm', 'reward.collision_penalty', 'reward.target_bonus',
    'reward.proximity_penalty',
    'validation.every', 'validation.start',
)
_UNIT_INTERVAL = ('learning.gamma', 'epsilon.start', 'epsilon.minimum', 'epsilon.decay',
                  'qlearning.alpha', 'dqn.policy_average_decay')


def default_config():
    """A fresh, independent copy of DEFAULTS."""
    return copy.deepcopy(DEFAULTS)


def load_config(path, overrides=None):
    """Load a learner YAML file (following `extends`), merge it over DEFAULTS, validate.

    `overrides` is an optional nested dict applied last (e.g. a seed from the command line).
    Returns the resolved config as plain dicts/lists; raises ConfigError naming the file.
    """
    merged = default_config()
    for layer_path, layer in _load_chain(os.path.abspath(str(path)), []):
        _merge_checked(merged, layer, DEFAULTS, layer_path, prefix='')
    if overrides:
        _merge_checked(merged, overrides, DEFAULTS, '<overrides>', prefix='')
    validate(merged, str(path))
    return merged


def resolve(config_dict, source='<dict>'):
    """Merge an in-memory (possibly partial) config over DEFAULTS and validate it."""
    merged = default_config()
    _merge_checked(merged, config_dict or {}, DEFAULTS, source, prefix='')
    validate(merged, source)
    return merged


def dump_config(config, path):
    """Write a resolved config as YAML (atomically: a crashed write never leaves half a file)."""
    tmp = '%s.tmp' % path
    with open(tmp, 'w') as stream:
        yaml.safe_dump(config, stream, default_flow_style=None, sort_keys=False)
    os.replace(tmp, path)


def _load_chain(path, seen):
    """The layers of `path`, base files first. `extends` is relative to the extending file."""
    if path in seen:
        raise ConfigError(path, 'circular "extends" chain: %s' % ' -> '.join(seen + [path]))
    data = read_yaml_mapping(path)
    parent = data.pop('extends', None)
    layers = []
    if parent is not None:
        if not isinstance(parent, str):
            raise ConfigError(path, 'must be a file name', key='extends')
        parent_path = os.path.join(os.path.dirname(path), parent)
        layers = _load_chain(os.path.abspath(parent_path), seen + [path])
    return layers + [(path, data)]


def read_yaml_mapping(path, what='config file'):
    """A YAML file whose top level is a mapping ({} when empty); ConfigError names the file."""
    try:
        with open(path) as stream:
            data = yaml.safe_load(stream)
    except FileNotFoundError:
        raise ConfigError(path, '%s not found' % what) from None
    except yaml.YAMLError as exc:
        raise ConfigError(path, 'malformed YAML: %s' % exc) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(path, 'top level must be a mapping, got %s' % type(data).__name__)
    return data


def _merge_checked(target, layer, schema, source, prefix):
    if not isinstance(layer, dict):
        raise ConfigError(source, 'must be a mapping', key=prefix.rstrip('.') or None)
    for key, value in layer.items():
        dotted = prefix + str(key)
        if key not in schema:
            raise ConfigError(source, 'unknown key (known here: %s)'
                              % ', '.join(sorted(schema)), key=dotted)
        expected = schema[key]
        if isinstance(expected, dict):
            _merge_checked(target[key], value, expected, source, dotted + '.')
        else:
            target[key] = _coerce(value, expected, source, dotted)


# Lists whose default is empty, so no element shows their type: strings, maybe none.
_MAYBE_EMPTY_STRING_LISTS = ('run.training_worlds', 'validation.worlds')


def _coerce(value, expected, source, dotted):
    """Check `value` against the type of the default; ints widen to floats."""
    if isinstance(expected, bool):
        if not isinstance(value, bool):
            raise ConfigError(source, 'expected true/false, got %r' % (value,), key=dotted)
        return value
    if isinstance(expected, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(source, 'expected a number, got %r' % (value,), key=dotted)
        if not math.isfinite(value):
            raise ConfigError(source, 'expected a finite number, got %r' % (value,), key=dotted)
        return float(value)
    if isinstance(expected, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(source, 'expected an integer, got %r' % (value,), key=dotted)
        return value
    if isinstance(expected, str):
        if not isinstance(value, str):
            raise ConfigError(source, 'expected a string, got %r' % (value,), key=dotted)
        return value
    if dotted in _MAYBE_EMPTY_STRING_LISTS:
        if not isinstance(value, list):
            raise ConfigError(source, 'expected a list, got %r' % (value,), key=dotted)
        return [_coerce(item, '', source, '%s[%d]' % (dotted, i)) for i, item in enumerate(value)]
    if isinstance(expected, list):
        if not isinstance(value, list) or not value:
            raise ConfigError(source, 'expected a non-empty list, got %r' % (value,), key=dotted)
        element = expected[0]
        return [_coerce(item, element, source, '%s[%d]' % (dotted, i))
                for i, item in enumerate(value)]
    raise ConfigError(source, 'unsupported default type', key=dotted)


def get_path(config, dotted):
    node = config
    for part in dotted.split('.'):
        node = node[part]
    return node


def validate(config, source):
    """Cross-key checks the per-key type checks cannot express."""
    for dotted, choices in _CHOICES.items():
        value = get_path(config, dotted)
        if value not in choices:
            raise ConfigError(source, 'must be one of %s, got %r' % (choices, value), key=dotted)
    for dotted in _POSITIVE:
        if not get_path(config, dotted) > 0:
            raise ConfigError(source, 'must be > 0', key=dotted)
    for dotted in _NON_NEGATIVE:
        if get_path(config, dotted) < 0:
            raise ConfigError(source, 'must be >= 0', key=dotted)
    for dotted in _UNIT_INTERVAL:
        if not 0.0 <= get_path(config, dotted) <= 1.0:
            raise ConfigError(source, 'must be in [0, 1]', key=dotted)
    for i, pair in enumerate(config['actions']):
        if len(pair) != 2:
            raise ConfigError(source, 'each action is a pair [w_l, w_r] in rad/s',
                              key='actions[%d]' % i)
    for i, centre in enumerate(config['features']['target_centres']):
        if len(centre) != 2:
            raise ConfigError(source, 'each centre is [x, y] in metres',
                              key='features.target_centres[%d]' % i)
    for key in ('run.training_worlds', 'validation.worlds'):
        for i, name in enumerate(get_path(config, key)):
            if not isinstance(name, str) or not name:
                raise ConfigError(source, 'each entry is a world file name, e.g. '
                                  'generated/room_101', key='%s[%d]' % (key, i))
    if len(config['features']['position_center']) != 2:
        raise ConfigError(source, 'must be [x, y]', key='features.position_center')
    if any(width <= 0 for width in config['dqn']['hidden_layers']):
        raise ConfigError(source, 'layer widths must be > 0', key='dqn.hidden_layers')
    _validate_replay(config, source)
    if config['dqn']['policy_average_decay'] == 1.0:
        # A decay of 1 never moves the average: the policy would be the untrained network.
        raise ConfigError(source, 'must be < 1 (0: off)', key='dqn.policy_average_decay')
    if config['dqn']['double_dqn'] and not config['dqn']['target_network']:
        # Double DQN picks with the online network and evaluates with the target one;
        # without a target network it silently degenerates to plain DQN.
        raise ConfigError(source, 'needs dqn.target_network: true', key='dqn.double_dqn')
    if config['dqn']['n_step'] > 1 and not config['learning']['terminal_on_timeout']:
        # An episode cut by its step limit would leave its last steps' returns unfinished,
        # to be bootstrapped with fewer than n discounts; only terminal ends are handled.
        raise ConfigError(source, 'needs learning.terminal_on_timeout: true', key='dqn.n_step')
    if config['reward']['proximity_penalty'] > 0.0 and not config['features']['sonar']:
        # The penalty is judged on the sonar ranges, which the learner takes in only then.
        raise ConfigError(source, 'needs features.sonar: true', key='reward.proximity_penalty')
    _validate_algorithm_source(config, source)
    _validate_qlearning(config['qlearning'], config['features'], source)


def _validate_replay(config, source):
    if config['algorithm'] == 'qlearning':
        return  # tabular: no replay memory
    dqn = config['dqn']
    capacity = dqn['replay_capacity']
    # A batch larger than the memory is drawn with repeats, and a memory that never holds
    # learning_starts transitions never starts learning: both are silent today.
    if dqn['batch_size'] > capacity:
        raise ConfigError(source, 'must not exceed dqn.replay_capacity (%d), got %d'
                          % (capacity, dqn['batch_size']), key='dqn.batch_size')
    if dqn['learning_starts'] > capacity:
        raise ConfigError(source, 'must not exceed dqn.replay_capacity (%d): learning would '
                          'never start, got %d' % (capacity, dqn['learning_starts']),
                          key='dqn.learning_starts')


def _validate_algorithm_source(config, source):
    algorithm = config['algorithm']
    feature_source = config['features']['source']
    if algorithm == 'ekf_dqn' and feature_source != 'ekf_prediction':
        raise ConfigError(source, 'algorithm ekf_dqn needs features.source: ekf_prediction',
                          key='features.source')
    if algorithm in ('dqn', 'qlearning') and feature_source != 'measured':
        raise ConfigError(source, 'algorithm %s uses the measured state; use algorithm '
                          'ekf_dqn for EKF predictions' % algorithm, key='features.source')


def _state_feature_switch(name, fcfg):
    """The features.* switch a Q-learning state feature needs ('' for the measured state);
    None when there is no such feature."""
    if name in STATE_FEATURE_NAMES:
        return ''
    if name in _OPTIONAL_STATE_FEATURES:
        return _OPTIONAL_STATE_FEATURES[name]
    one_hot = ['target_%d' % i for i in range(fcfg['num_targets'] + 1)]
    return 'target_one_hot' if name in one_hot else None


def _validate_qlearning(qcfg, fcfg, source):
    n = len(qcfg['state_features'])
    for key in ('bins', 'low', 'high'):
        if len(qcfg[key]) != n:
            raise ConfigError(source, 'needs one entry per qlearning.state_features (%d)' % n,
                              key='qlearning.' + key)
    for name in qcfg['state_features']:
        switch = _state_feature_switch(name, fcfg)
        if switch is None:
            raise ConfigError(source, 'unknown state feature %r (one of %s, sin_yaw, cos_yaw, '
                              'target_0..target_%d, target_bearing_sin, target_bearing_cos, '
                              'target_distance)' % (name, STATE_FEATURE_NAMES,
                                                    fcfg['num_targets']),
                              key='qlearning.state_features')
        if switch and not fcfg[switch]:
            raise ConfigError(source, 'state feature %r needs features.%s: true'
                              % (name, switch), key='qlearning.state_features')
    for i in range(n):
        if qcfg['bins'][i] < 1:
            raise ConfigError(source, 'bins must be >= 1', key='qlearning.bins')
        if not qcfg['high'][i] > qcfg['low'][i]:
            raise ConfigError(source, 'high must exceed low', key='qlearning.high')
