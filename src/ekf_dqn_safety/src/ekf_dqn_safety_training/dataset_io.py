"""Reads a dataset folder written by the make_dataset tool."""
import csv
import os

import numpy as np
import yaml

LABEL_COLUMNS = ('index', 'near', 'nearest_distance', 'nearest_pixels', 'people_visible',
                 'scene', 'world', 'x', 'y', 'theta')


class DatasetError(RuntimeError):
    pass


class Dataset:
    def __init__(self, rgb, depth, labels, meta, columns=None):
        self.rgb = rgb          # N x H x W x 3 uint8
        self.depth = depth      # N x H x W float32 metres, NaN = no reading
        self.labels = labels    # dict column -> numpy array
        self.meta = meta
        # (person N x B int64, depth N x B float32 with -1 = no person) from columns.csv,
        # or None for datasets written before the column labels existed.
        self.columns = columns

    def __len__(self):
        return len(self.rgb)

    @property
    def near(self):
        return self.labels['near'].astype(np.int64)


def load(folder):
    meta_path = os.path.join(folder, 'meta.yaml')
    if not os.path.isfile(meta_path):
        raise DatasetError('%s: no meta.yaml (not a dataset, or its writing did not finish)'
                           % folder)
    with open(meta_path) as f:
        meta = yaml.safe_load(f)
    n, h, w = int(meta['frames']), int(meta['height']), int(meta['width'])
    rgb = np.fromfile(os.path.join(folder, 'rgb.u8'), np.uint8)
    depth = np.fromfile(os.path.join(folder, 'depth.f32'), np.float32)
    if rgb.size != n * h * w * 3 or depth.size != n * h * w:
        raise DatasetError('%s: image files do not hold %d frames of %dx%d' % (folder, n, w, h))
    with open(os.path.join(folder, 'labels.csv')) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != n or tuple(rows[0].keys()) != LABEL_COLUMNS:
        raise DatasetError('%s: labels.csv does not match meta.yaml' % folder)
    labels = {}
    for col in LABEL_COLUMNS:
        values = [r[col] for r in rows]
        labels[col] = np.array(values if col in ('scene', 'world') else
                               [float(v) for v in values])
    return Dataset(rgb.reshape(n, h, w, 3), depth.reshape(n, h, w), labels, meta,
                   load_columns(folder, n))


def load_columns(folder, frames):
    path = os.path.join(folder, 'columns.csv')
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        header = f.readline().strip().split(',')
    bins = (len(header) - 1) // 2
    expected = ['index'] + ['person_%d' % b for b in range(bins)] + [
        'depth_%d' % b for b in range(bins)]
    if header != expected:
        raise DatasetError('%s: unexpected header' % path)
    table = np.loadtxt(path, delimiter=',', skiprows=1, ndmin=2)
    if table.shape != (frames, 1 + 2 * bins) or np.any(table[:, 0] != np.arange(frames)):
        raise DatasetError('%s does not match meta.yaml' % path)
    return (table[:, 1:1 + bins].astype(np.int64),
            table[:, 1 + bins:].astype(np.float32))
