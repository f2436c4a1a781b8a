"""Markdown pieces shared by the sweep reports (table2, comparison, study_table,
reproduce_page): numbers as table cells (DASH for a missing one), intervals, p-values, a
markdown table, a group's label, the lines that name the runs left out, and a spec's report
file written whole."""

import math
import os

import numpy as np

from .stats import PAPER_TABLE2, mean_ci95

DASH = '—'


def fmt(value, digits=2, suffix=''):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return DASH
    return '%.*f%s' % (digits, value, suffix)


def mean_and_seeds(per_seed, digits=1, suffix=''):
    """'mean (v1, v2, ...)' of a {seed: value or None} dict, None values shown as DASH and
    left out of the mean; 'missing' when there is no seed at all."""
    values = [v for v in per_seed.values() if v is not None]
    if not per_seed:
        return 'missing'
    mean = fmt(float(np.mean(values)), digits, suffix) if values else DASH
    return '%s (%s)' % (mean, ', '.join(fmt(v, digits) if v is not None else DASH
                                        for v in per_seed.values()))


def fmt_mean_ci(values, digits=2):
    if not values:
        return DASH
    mean, half = mean_ci95(values)
    if not math.isfinite(half):
        return '%.*f (n=1)' % (digits, mean)
    return '%.*f ± %.*f' % (digits, mean, digits, half)


def fmt_interval(interval, digits=2):
    if interval is None:
        return DASH
    return '[%.*f, %.*f]' % (digits, interval[0], digits, interval[1])


def fmt_p(p):
    if p is None or not math.isfinite(p):
        return DASH
    return '%.4f' % p if p >= 1e-4 else '%.1e' % p


def markdown_table(header, rows):
    lines = ['| ' + ' | '.join(_cell(c) for c in header) + ' |', '|' + '---|' * len(header)]
    lines += ['| ' + ' | '.join(_cell(c) for c in row) + ' |' for row in rows]
    return '\n'.join(lines)


def _cell(value):
    # A label such as "EKF-DQN s_{k|k}" would otherwise end its cell at the '|'.
    return str(value).replace('|', '\\|')


def group_label(name, results):
    if results is not None:
        return results.label
    return PAPER_TABLE2.get(name, {}).get('label', name)


def missing_lines(name, missing):
    """'- group: seeds 1, 2 missing (reason)' per reason, from MissingRun dicts."""
    reasons = {}
    for run in missing:
        reasons.setdefault(run['reason'], []).append(str(run['seed']))
    return ['- %s: seed%s %s missing (%s)'
            % (name, 's' if len(seeds) > 1 else '', ', '.join(seeds), reason)
            for reason, seeds in reasons.items()]


def missing_group_lines(results_by_name):
    lines = []
    for name, results in results_by_name.items():
        if results is None:
            lines.append('- %s: missing (no such group in the spec)' % name)
        else:
            lines += missing_lines(name, [m.to_dict() for m in results.missing])
    return lines


def write_spec_markdown(out, heading, spec, body):
    """`# heading: <spec file>`, the spec's description, then `body`, written to a temporary
    file and renamed over `out`, so a report is never left half written."""
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    title = '# %s: %s\n\n' % (heading, os.path.basename(spec.path))
    if spec.description:
        title += spec.description + '\n\n'
    tmp = out + '.tmp'
    with open(tmp, 'w') as stream:
        stream.write(title + body)
    os.replace(tmp, out)
