"""The whole reproduce.md of a sweep (reproduce_markdown: title, the sweep record, Table 2,
Q-learning, the comparison, the figure links) and every number of it for table2.json
(report_data). ROS-free.
"""

import math
import os

from .comparison import comparison_data, comparison_markdown
from .report_format import DASH, markdown_table
from .stats import PAPER_TABLE2
from .table2 import qlearning_markdown, table2_data, table2_markdown


def sweep_markdown(sweep):
    if not sweep:
        return 'Sweep record (sweep.json): missing.'
    rows = [['Command', '`%s`' % sweep.get('command', DASH)],
            ['Started', sweep.get('started', DASH)], ['Finished', sweep.get('finished', DASH)],
            ['Wall time', _duration(sweep.get('wall_s'))],
            ['Passes (an interrupted sweep and its resumptions)', len(sweep.get('passes', [1]))],
            ['Runs', sweep.get('runs', DASH)], ['Runs at a time', sweep.get('jobs', DASH)],
            ['Cores', sweep.get('cores', DASH)],
            ['All runs finished', 'yes' if sweep.get('complete', True) else 'no']]
    return markdown_table(['Sweep', ''], rows)


def _duration(seconds):
    if not isinstance(seconds, (int, float)) or not math.isfinite(seconds):
        return DASH
    return '%.0f s (%.2f h)' % (seconds, seconds / 3600.0)


def reproduce_markdown(spec, sweep=None, figures=None, n_resamples=10000, seed=0):
    """The whole reproduce.md: title, sweep record, Table 2, comparison, figure links."""
    described = ': %s.' % spec.description if spec.description else '.'
    lines = ['# Reproducing Table 2 and Figures 9-12', '',
             'Spec: `%s`%s' % (os.path.basename(spec.path), described), '',
             sweep_markdown(sweep), '', '## Table 2', '', table2_markdown(spec),
             '## Q-learning', '', qlearning_markdown(spec), '',
             '## EKF-DQN vs DQN, and prediction vs filtering (EKF-DQN(p) vs EKF-DQN(0))', '',
             comparison_markdown(spec, n_resamples=n_resamples, seed=seed), '## Figures', '']
    for name, entry in (figures or {}).items():
        if 'missing' in entry:
            lines.append('- %s: missing (%s)' % (name, entry['missing']))
        else:
            lines += ['%s' % entry['caption'], '', '![%s](%s)' % (name, name), '']
    return '\n'.join(lines).rstrip('\n') + '\n'


def report_data(spec, sweep=None, figures=None, n_resamples=10000, seed=0):
    """Every number of reproduce.md (table2.json)."""
    return {'spec': spec.path, 'sweep': sweep, 'table2': table2_data(spec),
            'comparison': comparison_data(spec, n_resamples=n_resamples, seed=seed),
            'paper': PAPER_TABLE2, 'figures': figures or {}}
