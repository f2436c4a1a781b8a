"""Accuracy of person-near predictions, overall and per distance band."""
import numpy as np

# (name, low, high) of the nearest visible person's distance, m; "none" = nobody visible.
BANDS = (('0.3-0.8 m', 0.0, 0.8), ('0.8-1.2 m', 0.8, 1.2), ('1.2-2 m', 1.2, 2.0),
         ('2-4 m', 2.0, 4.0), ('4-6+ m', 4.0, 1e9))


def summary(near, predicted, nearest_distance):
    near = np.asarray(near).astype(bool)
    predicted = np.asarray(predicted).astype(bool)
    dist = np.asarray(nearest_distance, dtype=float)
    out = {
        'frames': int(near.size),
        'accuracy': float(np.mean(near == predicted)),
        'recall': float(np.mean(predicted[near])) if near.any() else None,
        'false_positive_rate': float(np.mean(predicted[~near])) if (~near).any() else None,
    }
    close = near & (dist <= 0.8)
    out['recall_within_0.8m'] = float(np.mean(predicted[close])) if close.any() else None
    bands = []
    for name, lo, hi in BANDS:
        sel = (dist >= 0) & (dist > lo if lo > 0 else dist >= lo) & (dist <= hi)
        bands.append(_band(name, sel, near, predicted))
    bands.append(_band('nobody visible', dist < 0, near, predicted))
    out['bands'] = bands
    return out


def _band(name, sel, near, predicted):
    return {'band': name, 'frames': int(sel.sum()), 'near': int((sel & near).sum()),
            'correct': float(np.mean(near[sel] == predicted[sel])) if sel.any() else None}


def markdown(s):
    lines = ['| nearest visible person | frames | of them near | correct |',
             '|---|---|---|---|']
    for b in s['bands']:
        lines.append('| %s | %d | %d | %s |' % (
            b['band'], b['frames'], b['near'],
            '-' if b['correct'] is None else '%.2f %%' % (100 * b['correct'])))
    return '\n'.join(lines)
