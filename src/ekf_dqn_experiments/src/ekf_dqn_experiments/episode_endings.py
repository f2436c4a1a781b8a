"""How a sweep's training episodes end, per group: success, a contact with a person, a wall or
obstacle, the step limit, or (where the mission ended otherwise) the rest, counted over a
window of episodes of each finished run (by default the last 100 of 150, where exploration is
below 0.22 and a run that misses the success bar loses its episodes). ROS-free.
"""

import os

from .report_format import markdown_table, mean_and_seeds, missing_lines
from .run_results import load_group_results, read_csv_rows

# (key, column label, episodes.csv flag or None for the rest)
ENDINGS = (('success', 'success', 'success'),
           ('person', 'contact with a person', 'hit_person'),
           ('wall', 'wall or obstacle', 'collision'),
           ('timeout', 'step limit', 'timeout'))


def count_endings(rows, first=0):
    """{ending: count} over episodes.csv rows from index `first` on; 'other' counts the rows
    no flag marks."""
    counts = {key: 0 for key, _, _ in ENDINGS}
    counts['other'] = 0
    for row in rows[first:]:
        for key, _, flag in ENDINGS:
            if int(float(row[flag])):
                counts[key] += 1
                break
        else:
            counts['other'] += 1
    return counts


def endings_data(spec, first=50):
    """Per group: {'label', 'episodes' (per seed), ending: {seed: count}, 'missing'}."""
    groups = []
    for group in spec.groups:
        res = load_group_results(spec, group)
        entry = {'name': group.name, 'label': group.label, 'episodes': {},
                 'missing': [m.to_dict() for m in res.missing]}
        for key in [k for k, _, _ in ENDINGS] + ['other']:
            entry[key] = {}
        for run in res.runs:
            rows = read_csv_rows(os.path.join(run.run_dir, 'episodes.csv'))
            counts = count_endings(rows, first)
            entry['episodes'][str(run.seed)] = len(rows[first:])
            for key, value in counts.items():
                entry[key][str(run.seed)] = value
        groups.append(entry)
    return groups


def endings_markdown(spec, first=50):
    """One row per group: episodes counted, then each ending's mean and per-seed counts."""
    rows, missing = [], []
    for g in endings_data(spec, first):
        rows.append([g['label'], mean_and_seeds(g['episodes'], 0)]
                    + [mean_and_seeds(g[key], 1) for key, _, _ in ENDINGS]
                    + [mean_and_seeds(g['other'], 1)])
        missing += missing_lines(g['name'], g['missing'])
    header = (['Group', 'Episodes counted (per seed)']
              + ['Ended: %s (mean; per seed)' % label for _, label, _ in ENDINGS]
              + ['Ended otherwise (mean; per seed)'])
    lines = ['Training episodes %d onwards (0-based episode index) of every finished run, by how '
             'they ended (episodes.csv). Per-seed values are in the spec\'s seed order.'
             % first, '', markdown_table(header, rows)]
    if missing:
        lines += ['', 'Missing runs:'] + missing
    return '\n'.join(lines) + '\n'
