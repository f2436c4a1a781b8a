"""What the report needs from a run folder besides the bag: episodes.csv, the datum of the
run's config.yaml and the world file named in environment.json.

The run folder stores the world file's name and SHA-256, not the file: the report looks it
up in the repository's config/worlds/ (or takes --world) and warns when its content is not
the one the run used.
"""

import csv
import hashlib
import json
import os

from ekf_dqn_learning.config import read_yaml_mapping
from ekf_dqn_learning.errors import ConfigError
from ekf_dqn_learning.geodesy import EnuFrame


class RunFolderError(Exception):
    """The run folder lacks a file the report cannot do without, or holds a broken one."""


class RunFolder:

    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(os.path.normpath(path))
        self.warnings = []
        self.rows = self._episodes()
        self.config = self._config()
        self.environment = self._json('environment.json')
        self.summary = self._json('summary.json')

    def file(self, name):
        return os.path.join(self.path, name)

    def _episodes(self):
        path = self.file('episodes.csv')
        try:
            with open(path, newline='') as stream:
                rows = list(csv.DictReader(stream))
        except FileNotFoundError:
            raise RunFolderError('%s: no episodes.csv (the run finished no episode)'
                                 % self.path) from None
        for i, row in enumerate(rows):
            for column in ('episode', 'steps', 'return', 'success', 'collision', 'hit_person',
                           'timeout', 'safety_braked_ticks', 'targets_reached'):
                try:
                    float(row[column])
                except (KeyError, TypeError, ValueError):
                    raise RunFolderError('%s: row %d has no number in column %r'
                                         % (path, i + 2, column)) from None
        return rows

    def _config(self):
        try:
            return read_yaml_mapping(self.file('config.yaml'), 'run config')
        except ConfigError as exc:
            raise RunFolderError(str(exc)) from None

    def _json(self, name):
        try:
            with open(self.file(name)) as stream:
                return json.load(stream)
        except FileNotFoundError:
            self.warnings.append('%s: no %s' % (self.path, name))
        except json.JSONDecodeError as exc:
            self.warnings.append('%s: %s is not valid JSON (%s)' % (self.path, name, exc))
        return {}

    def enu(self):
        """The map frame of the run: ENU at its config's features.gps_datum."""
        try:
            return EnuFrame.from_config(self.config)
        except (KeyError, TypeError, ValueError):
            raise RunFolderError('%s: config.yaml has no features.gps_datum {latitude, '
                                 'longitude, altitude}' % self.file('config.yaml')) from None

    def world(self, worlds_dir, override=None):
        """(world dict, path) of the run's world, or (None, None) with a warning."""
        name = self.environment.get('world')
        path = override or (os.path.join(worlds_dir, name) if name else None)
        if path is None:
            self.warnings.append('environment.json names no world file and no --world was '
                                 'given: the map shows no walls, obstacles, targets or people')
            return None, None
        try:
            world = read_yaml_mapping(path, 'world file')
        except ConfigError as exc:
            self.warnings.append('%s: the map shows no walls, obstacles, targets or people'
                                 % exc)
            return None, None
        expected = self.environment.get('world_sha256')
        with open(path, 'rb') as stream:
            actual = hashlib.sha256(stream.read()).hexdigest()
        if expected and expected != actual:
            self.warnings.append('%s differs from the world file the run used (SHA-256 %s in '
                                 'environment.json, %s now): the map may not be the one driven'
                                 % (path, expected[:12], actual[:12]))
        return world, path
