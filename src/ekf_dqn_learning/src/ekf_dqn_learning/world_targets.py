"""Target centres from a world file, for features that need to know where the targets are.

The robot knows its map: the targets' positions are part of the world file the simulator
loads, not ground truth about the robot, so a state may use them together with the
robot's own (measured or estimated) pose.
"""

import math
import os

from .config import read_yaml_mapping
from .errors import ConfigError


def load_target_centres(path):
    """[(x, y), ...] in visiting order from a world YAML's `targets:` list (map metres)."""
    targets = read_yaml_mapping(path, 'world file').get('targets')
    if not isinstance(targets, list) or not targets:
        raise ConfigError(path, 'needs a non-empty list', key='targets')
    centres = []
    for i, target in enumerate(targets):
        centre = target.get('center') if isinstance(target, dict) else None
        if (not isinstance(centre, list) or len(centre) != 2
                or not all(isinstance(c, (int, float)) and not isinstance(c, bool)
                           and math.isfinite(c) for c in centre)):
            raise ConfigError(path, 'must be [x, y] in metres', key='targets[%d].center' % i)
        centres.append((float(centre[0]), float(centre[1])))
    return centres


def apply_world_targets(config, centres):
    """Puts the world's targets into `config`: their centres (features.target_centres) and
    their number (features.num_targets), which sizes the next-target one-hot. A network's
    input size therefore follows the world: a checkpoint trained on a world with another
    number of targets is refused by the trainer (feature names differ)."""
    config['features']['target_centres'] = [list(c) for c in centres]
    config['features']['num_targets'] = len(centres)
    return config


def training_worlds(config, world_file, source, worlds_dir=''):
    """The Trainer's `worlds` for run.training_worlds and validation.worlds (None when both
    are empty): {'home': (~world_file, centres), 'training': [(file, centres)],
    'validation': [(file, centres)]}. Each name is resolved in `worlds_dir` (~worlds_dir;
    empty: ~world_file's folder), its target centres read, and its target count checked
    against ~world_file's (the network's next-target one-hot is sized by it)."""
    lists = {'training': ('run.training_worlds', config['run']['training_worlds']),
             'validation': ('validation.worlds', config['validation']['worlds'])}
    if not any(names for _, names in lists.values()):
        return None
    home = (world_file, config['features']['target_centres'])
    worlds = {'home': home}
    for what, (key, names) in lists.items():
        if names and not world_file:
            raise ConfigError(source, 'needs ~world_file (the names are relative to its '
                              'folder, and evaluation runs in it)', key=key)
        worlds[what] = [_world(name, '%s[%d]' % (key, i), home, worlds_dir, source)
                        for i, name in enumerate(names)]
    return worlds


def _world(name, key, home, worlds_dir, source):
    world_file = home[0]
    base = worlds_dir or os.path.dirname(os.path.abspath(world_file))
    path = os.path.join(base, name if name.endswith('.yaml') else name + '.yaml')
    if not os.path.isfile(path):
        raise ConfigError(source, 'no world file %s' % path, key=key)
    centres = load_target_centres(path)
    if len(centres) != len(home[1]):
        raise ConfigError(source, '%s has %d targets, ~world_file %s has %d' % (
            path, len(centres), world_file, len(home[1])), key=key)
    return (path, centres)
