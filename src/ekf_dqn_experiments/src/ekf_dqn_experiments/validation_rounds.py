"""How steady a sweep's validation rounds are, per group: how far a round's score moves from
the round before, the mean score of the later rounds, and which round each run handed on.

A run's rounds score the network of that moment on the same greedy episodes, so the change
from one round to the next is how much the network moves between rounds (as far as those
episodes show it), and the later rounds' mean is how good it is once it has settled. ROS-free.
"""

import os

import numpy as np

from ekf_dqn_learning.run_io import VALIDATION_FILE

from .report_format import markdown_table, mean_and_seeds, missing_lines
from .run_results import load_group_results, read_csv_rows


def round_stability(rounds, first=0):
    """Of [(episodes_done, successes, episodes, selected)] in round order: the mean and the
    largest absolute change in successes between consecutive rounds, the mean successes of
    the rounds from `first` episodes done on, and the selected round (None where absent)."""
    scores = [successes for _, successes, _, _ in rounds]
    changes = np.abs(np.diff(scores)) if len(scores) > 1 else np.array([])
    late = [successes for done, successes, _, _ in rounds if done >= first]
    chosen = [done for done, _, _, selected in rounds if selected]
    return {'mean_change': float(changes.mean()) if changes.size else None,
            'max_change': int(changes.max()) if changes.size else None,
            'late_mean': float(np.mean(late)) if late else None,
            'selected': chosen[0] if chosen else None,
            'episodes': rounds[0][2] if rounds else None}


def read_rounds(run_dir):
    """A run's validation.csv as [(episodes_done, successes, episodes, selected)], [] when
    it has none."""
    return [(int(r['episodes_done']), int(r['successes']), int(r['episodes']),
             r['selected'] == '1') for r in read_csv_rows(os.path.join(run_dir, VALIDATION_FILE))]


def rounds_markdown(spec, first=200):
    """One row per group: per seed (the spec's order), the rounds' mean and largest change,
    the later rounds' mean score and the round handed on."""
    rows, missing, sizes = [], [], set()
    for group in spec.groups:
        res = load_group_results(spec, group)
        per_seed = {}
        for run in res.runs:
            rounds = read_rounds(run.run_dir)
            if rounds:
                per_seed[str(run.seed)] = round_stability(rounds, first)
                sizes.add(per_seed[str(run.seed)]['episodes'])
        rows.append([group.label or group.name, len(per_seed)]
                    + [mean_and_seeds({s: v[key] for s, v in per_seed.items()}, digits)
                       for key, digits in (('mean_change', 2), ('max_change', 0),
                                           ('late_mean', 1))]
                    + [', '.join(str(v['selected']) for v in per_seed.values()) or '—'])
        missing += missing_lines(group.name, [m.to_dict() for m in res.missing])
    header = ['Group', 'Seeds with rounds', 'Change between consecutive rounds (mean; per seed)',
              'Largest change (mean; per seed)',
              'Mean score of the rounds from episode %d (mean; per seed)' % first,
              'Round handed on, episodes done (per seed)']
    lines = ['Validation rounds of every finished run (validation.csv): successes out of %s '
             'greedy episodes a round. Per-seed values are in the spec\'s seed order.'
             % ' or '.join(str(n) for n in sorted(sizes)) if sizes else
             'No finished run has validation rounds.', '', markdown_table(header, rows)]
    if missing:
        lines += ['', 'Missing runs:'] + missing
    return '\n'.join(lines) + '\n'
