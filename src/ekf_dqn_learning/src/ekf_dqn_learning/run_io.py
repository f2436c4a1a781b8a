"""The run folder runs/<name>/: config.yaml, episodes.csv, checkpoints, summary.json, figures.

Files that a crash could leave half-written (checkpoints, summary, config) are written to a
temporary name and renamed, so a reader only ever sees a complete old or new file.
"""

import csv
import glob
import json
import os
import re

import torch

from .config import dump_config
from .errors import CheckpointError
from .metrics import EpisodeRecord, json_safe

CSV_COLUMNS = ('episode', 'steps', 'return', 'success', 'targets_reached', 'collision',
               'hit_person', 'timeout', 'safety_braked', 'safety_braked_ticks', 'epsilon',
               'mean_loss', 'mean_q', 'sim_s', 'wall_s', 'steps_per_s', 'robot_caused_contact',
               'contact_speed', 'min_person_separation')
WALL_CLOCK_COLUMNS = ('wall_s', 'steps_per_s')
CHECKPOINT_FORMAT = 1
_CHECKPOINT_PATTERN = re.compile(r'checkpoint_(\d+)\.pt$')


def format_csv_row(record):
    # repr-exact floats: two runs with the same seed must produce byte-identical files.
    return [record.episode, record.steps, repr(float(record.episode_return)),
            int(record.success), record.targets_reached, int(record.collision),
            int(record.hit_person), int(record.timeout), int(record.safety_braked_ticks > 0),
            int(record.safety_braked_ticks), repr(float(record.epsilon)),
            repr(float(record.mean_loss)), repr(float(record.mean_q)),
            repr(round(float(record.sim_s), 9)), '%.6f' % record.wall_s,
            '%.3f' % record.steps_per_s, int(record.robot_caused_contact),
            repr(float(record.contact_speed)), repr(float(record.min_person_separation))]


class EpisodeCsv:
    """episodes.csv, appended and flushed after every episode so a crash loses at most one."""

    def __init__(self, path):
        self.path = path

    def rewrite(self, records):
        """Replace the file by a header plus `records` (used at start and on resume)."""
        tmp = self.path + '.tmp'
        with open(tmp, 'w', newline='') as stream:
            writer = csv.writer(stream)
            writer.writerow(CSV_COLUMNS)
            for record in records:
                writer.writerow(format_csv_row(record))
        os.replace(tmp, self.path)

    def append(self, record):
        with open(self.path, 'a', newline='') as stream:
            csv.writer(stream).writerow(format_csv_row(record))
            stream.flush()
            os.fsync(stream.fileno())

    def read_rows(self):
        with open(self.path, newline='') as stream:
            return list(csv.DictReader(stream))


class RunDirectory:

    def __init__(self, root, name):
        self.path = os.path.join(str(root), name)
        self.config_path = os.path.join(self.path, 'config.yaml')
        self.summary_path = os.path.join(self.path, 'summary.json')
        self.episodes = EpisodeCsv(os.path.join(self.path, 'episodes.csv'))
        self.eval_episodes = EpisodeCsv(os.path.join(self.path, 'eval_episodes.csv'))
        self.checkpoint_dir = os.path.join(self.path, 'checkpoints')

    def create(self):
        os.makedirs(self.checkpoint_dir, exist_ok=True)

    def exists(self):
        return os.path.isdir(self.path)

    def write_config(self, config):
        dump_config(config, self.config_path)

    def file(self, name):
        return os.path.join(self.path, name)

    def write_json(self, name, data):
        path = self.file(name)
        tmp = path + '.tmp'
        with open(tmp, 'w') as stream:
            json.dump(json_safe(data), stream, indent=2, sort_keys=True)
            stream.write('\n')
        os.replace(tmp, path)

    def checkpoint_path(self, episodes_done):
        return os.path.join(self.checkpoint_dir, 'checkpoint_%06d.pt' % episodes_done)

    def final_checkpoint_path(self):
        return os.path.join(self.checkpoint_dir, 'final.pt')

    def selected_checkpoint_path(self):
        """The network of the run's best validation round."""
        return os.path.join(self.checkpoint_dir, 'selected.pt')

    def policy_checkpoint(self):
        """The checkpoint a finished run hands on: its validation-selected network when it
        validated (validation.every > 0), else its final one."""
        selected = self.selected_checkpoint_path()
        return selected if os.path.isfile(selected) else self.final_checkpoint_path()

    def checkpoints(self):
        """{episodes done: path} of the periodic checkpoints on disk."""
        found = {}
        for path in glob.glob(os.path.join(self.checkpoint_dir, 'checkpoint_*.pt')):
            match = _CHECKPOINT_PATTERN.search(os.path.basename(path))
            if match:
                found[int(match.group(1))] = path
        return found

    def latest_checkpoint(self):
        """Path of the checkpoint with the most completed episodes, or None."""
        found = self.checkpoints()
        return found[max(found)] if found else None

    def prune_checkpoints(self, newest, keep_every):
        """Delete the checkpoints older than `newest` whose count is no multiple of
        `keep_every`: with a checkpoint per episode, disk grows by one per `keep_every`."""
        for done, path in self.checkpoints().items():
            if done < newest and done % keep_every:
                os.remove(path)

    def clear_outputs(self):
        """Remove what an earlier run left here (overwrite): its checkpoints, summaries,
        figures and CSVs. A bag or a launch log beside them is not the learner's and stays."""
        names = [os.path.join(self.checkpoint_dir, name) for name in
                 (os.listdir(self.checkpoint_dir) if os.path.isdir(self.checkpoint_dir) else [])]
        names += [self.file(name) for name in _RUN_OUTPUTS]
        for path in names:
            if os.path.isfile(path):
                os.remove(path)

    def episode_rows(self):
        """Finished episodes in episodes.csv (0 when it is missing)."""
        if not os.path.isfile(self.episodes.path):
            return 0
        return len(self.episodes.read_rows())


ENVIRONMENT_FILE = 'environment.json'
VALIDATION_FILE = 'validation.csv'
_RUN_OUTPUTS = ('config.yaml', 'episodes.csv', 'summary.json', 'scores.png', ENVIRONMENT_FILE,
                'eval_episodes.csv', 'eval_summary.json', 'eval_trajectory.csv', VALIDATION_FILE)


def policy_checkpoint(run_path):
    """RunDirectory.policy_checkpoint() of the run folder `run_path`."""
    run_path = os.path.normpath(str(run_path))
    return RunDirectory(os.path.dirname(run_path), os.path.basename(run_path)).policy_checkpoint()


def without_wall_clock(rows):
    """episodes.csv rows (dicts) without the columns that measure wall time: what two runs
    of the same seed and config must agree on."""
    return [{k: v for k, v in row.items() if k not in WALL_CLOCK_COLUMNS} for row in rows]


def deterministic_rows(path):
    """without_wall_clock() of the episodes CSV at `path`."""
    with open(path, newline='') as stream:
        return without_wall_clock(csv.DictReader(stream))


def read_json_file(path):
    """The JSON in `path`, or None when it is missing or torn."""
    try:
        with open(path) as stream:
            return json.load(stream)
    except (FileNotFoundError, json.JSONDecodeError):
        return None


TRAJECTORY_COLUMNS = ('episode', 'step', 'x', 'y', 'yaw', 'gps_x', 'gps_y', 'next_target',
                      'action')


def write_trajectory_csv(path, rows):
    """Greedy episodes' per-tick poses (the state source's and GPS), for Figure 12."""
    tmp = path + '.tmp'
    with open(tmp, 'w', newline='') as stream:
        writer = csv.writer(stream)
        writer.writerow(TRAJECTORY_COLUMNS)
        for row in rows:
            writer.writerow([row[0], row[1]] + ['%.4f' % v for v in row[2:7]]
                            + [row[7], row[8]])
    os.replace(tmp, path)


def save_checkpoint(path, payload):
    """torch.save to a temporary file, then rename over `path`."""
    payload = dict(payload, format=CHECKPOINT_FORMAT)
    tmp = path + '.tmp'
    torch.save(payload, tmp)
    os.replace(tmp, path)


def load_checkpoint(path):
    """Load a checkpoint written by save_checkpoint; CheckpointError names the file."""
    if path is None or not os.path.isfile(path):
        raise CheckpointError(path or '<none>', 'checkpoint file not found')
    try:
        # Checkpoints hold numpy arrays and RNG tuples besides tensors, so the full
        # unpickler is needed; only load checkpoints this project wrote.
        payload = torch.load(path, map_location='cpu')
    except Exception as exc:  # torch raises several types for truncated/garbage files
        raise CheckpointError(path, 'unreadable or corrupt checkpoint (%s: %s)'
                              % (type(exc).__name__, exc)) from None
    if not isinstance(payload, dict) or payload.get('format') != CHECKPOINT_FORMAT:
        raise CheckpointError(path, 'not an ekf_dqn_learning checkpoint (format %r)'
                              % (payload.get('format') if isinstance(payload, dict) else None))
    for key in ('episodes_done', 'agent', 'records', 'config'):
        if key not in payload:
            raise CheckpointError(path, 'checkpoint lacks %r' % key)
    return payload


def records_from_checkpoint(payload):
    return [EpisodeRecord.from_dict(data) for data in payload['records']]
