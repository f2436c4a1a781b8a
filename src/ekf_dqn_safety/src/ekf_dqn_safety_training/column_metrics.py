"""Per-bin precision, recall and F1 of the column model, by distance band and by bearing."""
import numpy as np

# Distance bands of a bin, m along the optical axis: the person's depth for a bin with a
# person, else the depth the locator would report there (nearest valid reading above the
# horizon), so a false positive lands in the band where the robot would place it.
BANDS = (('<1 m', 0.0, 1.0), ('1-2 m', 1.0, 2.0), ('2-3 m', 2.0, 3.0), ('3-4.5 m', 3.0, 1e9))
BEARINGS = ('left', 'centre', 'right')  # thirds of the image, left = the robot's left


def above_horizon_depth(depth, bins):
    """N x H x W depth -> N x bins nearest valid reading in rows above the optical centre
    (the floor lies below it), NaN where a bin has none; what the C++ locator ranges on."""
    n, h, w = depth.shape
    top = depth[:, :int(np.floor((h - 1) / 2.0)) + 1]
    out = np.full((n, bins), np.nan, np.float32)
    edges = [u * bins // w for u in range(w)]
    for b in range(bins):
        cols = [u for u in range(w) if edges[u] == b]
        block = top[:, :, cols].reshape(n, -1)
        valid = np.isfinite(block)
        any_valid = valid.any(axis=1)
        out[any_valid, b] = np.where(valid, block, np.inf)[any_valid].min(axis=1)
    return out


def bin_band_depth(person, person_depth, frame_depth):
    bins = person.shape[1]
    measured = above_horizon_depth(frame_depth, bins)
    return np.where(person == 1, person_depth, measured)


def bearing_of_bins(bins):
    return np.array([BEARINGS[min(3 * b // bins, 2)] for b in range(bins)])


def _prf(truth, pred):
    tp = int(np.sum(truth & pred))
    fp = int(np.sum(~truth & pred))
    fn = int(np.sum(truth & ~pred))
    precision = tp / (tp + fp) if tp + fp else None
    recall = tp / (tp + fn) if tp + fn else None
    f1 = 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else None
    return {'positives': tp + fn, 'tp': tp, 'fp': fp, 'fn': fn, 'precision': precision,
            'recall': recall, 'f1': f1}


def summary(person, predicted, band_depth):
    """person, predicted: N x B (0/1); band_depth: N x B m (NaN: no reading, no person)."""
    truth = np.asarray(person).astype(bool)
    pred = np.asarray(predicted).astype(bool)
    d = np.asarray(band_depth, dtype=float)
    out = dict({'frames': int(truth.shape[0]), 'bins': int(truth.shape[1])}, **_prf(truth, pred))
    out['frames_exact'] = float(np.mean(np.all(truth == pred, axis=1)))
    bands = []
    for name, lo, hi in BANDS:
        sel = np.isfinite(d) & (d >= lo) & (d < hi)
        bands.append(dict({'band': name}, **_prf(truth & sel, pred & sel)))
    sel = ~np.isfinite(d)
    bands.append(dict({'band': 'no depth above the horizon (no point)'},
                      **_prf(truth & sel, pred & sel)))
    out['bands'] = bands
    where = np.broadcast_to(bearing_of_bins(truth.shape[1]), truth.shape)
    out['bearings'] = [dict({'bearing': b}, **_prf(truth & (where == b), pred & (where == b)))
                       for b in BEARINGS]
    grid = []
    for name, lo, hi in BANDS:
        row = {'band': name}
        for b in BEARINGS:
            sel = np.isfinite(d) & (d >= lo) & (d < hi) & (where == b)
            row[b] = _prf(truth & sel, pred & sel)['f1']
        grid.append(row)
    out['band_by_bearing_f1'] = grid
    return out


def _pct(v):
    return '-' if v is None else '%.1f %%' % (100 * v)


def markdown(s):
    lines = ['| distance band | person bins | precision | recall | F1 | false positives |',
             '|---|---|---|---|---|---|']
    for b in s['bands']:
        lines.append('| %s | %d | %s | %s | %s | %d |' % (
            b['band'], b['positives'], _pct(b['precision']), _pct(b['recall']), _pct(b['f1']),
            b['fp']))
    lines += ['', '| bearing | person bins | precision | recall | F1 |', '|---|---|---|---|---|']
    for b in s['bearings']:
        lines.append('| %s | %d | %s | %s | %s |' % (
            b['bearing'], b['positives'], _pct(b['precision']), _pct(b['recall']),
            _pct(b['f1'])))
    lines += ['', '| F1 by band and bearing | ' + ' | '.join(BEARINGS) + ' |',
              '|---|---|---|---|']
    for row in s['band_by_bearing_f1']:
        lines.append('| %s | %s |' % (row['band'], ' | '.join(_pct(row[b]) for b in BEARINGS)))
    return '\n'.join(lines)
