#!/usr/bin/env python3
"""Prints what a run folder holds: status, reward average, success rate, figures."""
import glob
import json
import os
import sys


def main(folder):
    path = os.path.join(folder, 'summary.json')
    if not os.path.exists(path):
        print('run %s: no summary.json (the run failed before its first episode)' % folder)
        return 1
    with open(path) as stream:
        summary = json.load(stream)
    print('run folder:      %s (%s)' % (os.path.abspath(folder), summary.get('status')))
    print('episodes:        %s of %s' % (summary['episodes'], summary['episodes_planned']))
    print('reward average:  %.3f (best %.3f, final MA20 %.3f)' % (
        summary['mean_return'], summary['best_return'], summary['final_return_ma20']))
    print('success rate:    %.1f %% (%d successes, %d collisions, %d timeouts)' % (
        100.0 * summary['success_rate'], summary['successes'], summary['collisions'],
        summary['timeouts']))
    print('speed:           %.0f steps/s over %.0f wall s'
          % (summary['steps_per_s'], summary['wall_s']))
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
