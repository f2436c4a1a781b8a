#!/usr/bin/env python3
"""Prints what a run folder holds: status, reward average, success rate, figures.

Exit code 0 only for a completed run. The counts come from summary.json; when episodes.csv
holds more finished episodes (a run killed too hard to write its summary) the report says
so, and the next `make run` of the folder resumes from its last checkpoint.
"""
import csv
import glob
import json
import os
import sys


def number(value, form='%.3f'):
    """summary.json writes NaN (no episode yet) as null."""
    return 'n/a' if value is None else form % value


def episode_rows(folder):
    try:
        with open(os.path.join(folder, 'episodes.csv'), newline='') as stream:
            return sum(1 for _ in csv.DictReader(stream))
    except FileNotFoundError:
        return 0


def latest_checkpoint(folder):
    paths = sorted(glob.glob(os.path.join(folder, 'checkpoints', 'checkpoint_*.pt')))
    return os.path.basename(paths[-1]) if paths else None


def read_summary(folder):
    try:
        with open(os.path.join(folder, 'summary.json')) as stream:
            return json.load(stream)
    except (FileNotFoundError, json.JSONDecodeError):
        return None


def main(folder):
    summary = read_summary(folder)
    rows = episode_rows(folder)
    checkpoint = latest_checkpoint(folder)
    if summary is None:
        if rows == 0 and checkpoint is None:
            print('run %s: no summary.json and no finished episode (the run failed before '
                  'its first episode)' % folder)
        else:
            print('run %s: no summary.json (the learner was stopped before it could write '
                  'one); episodes.csv holds %d finished episodes, last checkpoint %s: the '
                  'same make run resumes it' % (folder, rows, checkpoint or 'none'))
        return 1
    print('run folder:      %s (%s)' % (os.path.abspath(folder), summary.get('status')))
    print('episodes:        %s of %s' % (summary['episodes'], summary['episodes_planned']))
    if rows > summary['episodes']:
        print('                 (episodes.csv holds %d: the run went on after this summary '
              'and was stopped before writing another; last checkpoint %s)'
              % (rows, checkpoint or 'none'))
    print('reward average:  %s (best %s, final MA20 %s)' % (
        number(summary['mean_return']), number(summary['best_return']),
        number(summary['final_return_ma20'])))
    rate = summary['success_rate']
    print('success rate:    %s %% (%d successes, %d collisions, %d timeouts)' % (
        number(None if rate is None else 100.0 * rate, '%.1f'),
        summary['successes'], summary['collisions'], summary['timeouts']))
    print('speed:           %s steps/s over %s wall s'
          % (number(summary['steps_per_s'], '%.0f'), number(summary['wall_s'], '%.0f')))
    greedy_path = os.path.join(folder, 'eval_summary.json')
    if os.path.exists(greedy_path):
        with open(greedy_path) as stream:
            greedy = json.load(stream)
        if greedy.get('episodes'):
            print('greedy (eps 0):  %.0f %% success over %d episodes, mean return %.3f' % (
                100.0 * greedy['success_rate'], greedy['episodes'], greedy['mean_return']))
    for figure in sorted(glob.glob(os.path.join(folder, '*.png'))):
        print('figure:          %s' % os.path.abspath(figure))
    return 0 if summary.get('status') == 'completed' else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
