"""train_locator.py's steps: datasets with column labels -> fine-tuning -> ONNX -> held-out
per-bin metrics, written to person_columns.yaml and a section of MODEL_CARD.md."""
import hashlib
import os
import time

import numpy as np
import yaml

from . import column_metrics, export, model, model_card, pretrained
from .pipeline import (PARITY_TOLERANCE, PipelineError, camera_depth_range, inputs,
                       make_dataset)
from . import preprocess

KEYS = {'arch', 'pretrained', 'seed', 'epochs', 'schedule_epochs', 'batch', 'lr', 'bins',
        'column_min_pixels', 'thresholds', 'near_distance', 'min_visible_fraction', 'sensors',
        'datasets'}
SPLITS = ('train', 'val')
SAMPLES = 8
PARITY_FRAMES = 64


def check_config(cfg):
    if not isinstance(cfg, dict):
        raise PipelineError('the locator training config must be a mapping')
    unknown, missing = set(cfg) - KEYS, KEYS - set(cfg)
    if unknown or missing:
        raise PipelineError('locator training config: unknown keys %s, missing keys %s' % (
            sorted(unknown), sorted(missing)))
    if cfg['arch'] not in model.ARCHS:
        raise PipelineError('arch must be one of %s' % ', '.join(model.ARCHS))
    if cfg['schedule_epochs'] < cfg['epochs']:
        raise PipelineError('schedule_epochs must be >= epochs')
    if not isinstance(cfg['bins'], int) or cfg['bins'] < 1:
        raise PipelineError('bins must be a positive integer')
    for split in SPLITS:
        if split not in cfg['datasets']:
            raise PipelineError('datasets needs a %r entry' % split)


def column_dataset(binary, root, cfg, name, work):
    # make_dataset's own cache check compares the whole command line, bins included.
    local = dict(cfg, datasets={name: dict(cfg['datasets'][name])})
    ds = make_dataset(binary, root, local, name, work,
                      extra=['--column-bins', str(cfg['bins']),
                             '--column-min-pixels', str(cfg['column_min_pixels'])])
    if ds.columns is None or ds.columns[0].shape[1] != cfg['bins']:
        raise PipelineError('%s: no column labels with %d bins' % (name, cfg['bins']))
    return ds


def pick_threshold(p, truth, candidates):
    """The candidate with the best validation F1 (the first on ties: the lower one, which
    misses fewer people)."""
    from .column_trainer import f1
    scores = [f1(truth, p >= t) for t in candidates]
    best = int(np.argmax(scores))
    return float(candidates[best]), scores


def evaluate_opencv(onnx_path, ds, threshold):
    """As deployed: frames without any valid depth never reach the network."""
    has_depth = np.isfinite(ds.depth).reshape(len(ds), -1).any(axis=1)
    person, person_depth = ds.columns
    p = export.opencv_probabilities(onnx_path, inputs(ds)[has_depth])
    band = column_metrics.bin_band_depth(person[has_depth], person_depth[has_depth],
                                         ds.depth[has_depth])
    s = column_metrics.summary(person[has_depth], p >= threshold, band)
    s['frames_without_depth'] = int((~has_depth).sum())
    s['person_bins_in_frames_without_depth'] = int(person[~has_depth].sum())
    return s


def write_samples(out_dir, ds, x, ref):
    """Frames with and without people, their input and PyTorch's output, for the C++
    parity test (person_columns_samples*)."""
    person = ds.columns[0][:len(x)]
    with_people = np.flatnonzero(person.sum(1) > 0)[:SAMPLES // 2]
    without = np.flatnonzero(person.sum(1) == 0)[:SAMPLES - len(with_people)]
    idx = np.concatenate([with_people, without])
    base = os.path.join(out_dir, 'person_columns_samples')
    ds.rgb[idx].tofile(base + '_rgb.u8')
    ds.depth[idx].tofile(base + '_depth.f32')
    x[idx].tofile(base + '_input.f32')
    with open(base + '.yaml', 'w') as f:
        yaml.safe_dump({'frames': int(len(idx)), 'width': int(ds.rgb.shape[2]),
                        'height': int(ds.rgb.shape[1]), 'bins': int(person.shape[1]),
                        'person': person[idx].tolist(),
                        'p_torch': [[float(v) for v in row] for row in ref[idx]]}, f)


def write_outputs(out_dir, info, onnx_path, command):
    with open(os.path.join(out_dir, 'person_columns.yaml'), 'w') as f:
        f.write('# Written by %s; read by ColumnLocator (column_locator.h) and the model card.\n'
                % command)
        yaml.safe_dump(info, f, sort_keys=False)
    model_card.write_columns(os.path.join(out_dir, 'MODEL_CARD.md'), info,
                             os.path.getsize(onnx_path))


def run(cfg, root, work, out_dir, binary, resume, log, command):
    from .column_trainer import ColumnTrainer, predict_columns

    check_config(cfg)
    t0 = time.time()
    data = {name: column_dataset(binary, root, cfg, name, work) for name in cfg['datasets']}
    log('datasets ready (%.0f s)' % (time.time() - t0))
    weights = pretrained.weights_path(os.path.join(work, 'cache')) if cfg['pretrained'] else None
    x_train, x_val = inputs(data['train']), inputs(data['val'])
    y_train = data['train'].columns[0].astype(np.float32)
    y_val = data['val'].columns[0].astype(np.float32)
    trainer = ColumnTrainer(cfg['arch'], weights, os.path.join(work, cfg['arch']), cfg['bins'],
                            seed=cfg['seed'], epochs=cfg['epochs'], batch=cfg['batch'],
                            lr=cfg['lr'], log=log, schedule_epochs=cfg['schedule_epochs'])
    if resume:
        trainer.resume()
    net = trainer.fit(x_train, y_train, x_val, y_val, None)
    net.eval()
    threshold, scores = pick_threshold(predict_columns(net, x_val), y_val > 0.5,
                                       cfg['thresholds'])
    log('threshold %.2f (validation bin F1 %s)' % (threshold, ', '.join(
        '%.2f: %.4f' % (t, s) for t, s in zip(cfg['thresholds'], scores))))

    os.makedirs(out_dir, exist_ok=True)
    onnx_path = os.path.join(out_dir, 'person_columns.onnx')
    h, w = x_val.shape[2:]
    export.export_onnx(net, onnx_path, h, w, wrapper=model.WithSigmoid)
    worst, ref = export.parity(net, onnx_path, x_val[:PARITY_FRAMES], wrapper=model.WithSigmoid)
    if worst > PARITY_TOLERANCE:
        raise PipelineError('OpenCV and PyTorch differ by %.2e (> %.0e)' % (
            worst, PARITY_TOLERANCE))
    write_samples(out_dir, data['val'], x_val[:PARITY_FRAMES], ref)

    held_out = {name: evaluate_opencv(onnx_path, ds, threshold)
                for name, ds in data.items() if name not in SPLITS}
    for name, s in held_out.items():
        log('%s: bin precision %.4f, recall %.4f, F1 %.4f' % (
            name, s['precision'], s['recall'], s['f1']))
    with open(onnx_path, 'rb') as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    info = {
        'onnx': 'person_columns.onnx', 'onnx_sha256': digest, 'opset': export.OPSET,
        'arch': cfg['arch'], 'pretrained': bool(cfg['pretrained']),
        'pretrained_source': ('%s %s (%s, sha256 %s)' % (
            pretrained.PACKAGE, pretrained.VERSION, pretrained.WEIGHTS_MEMBER.split('/')[-1],
            pretrained.WEIGHTS_SHA256)) if cfg['pretrained'] else 'none: trained from scratch',
        'input_width': int(w), 'input_height': int(h),
        'mean': [float(v) for v in preprocess.MEAN], 'std': [float(v) for v in preprocess.STD],
        'depth_clip': float(preprocess.DEPTH_CLIP), 'near_distance': cfg['near_distance'],
        'bins': int(cfg['bins']), 'column_min_pixels': int(cfg['column_min_pixels']),
        'threshold': threshold, 'threshold_val_f1': dict(zip(
            [float(t) for t in cfg['thresholds']], scores)),
        'camera_depth_range': camera_depth_range(os.path.join(root, cfg['sensors'])),
        'parity_max_abs_diff': worst, 'command': command, 'config': cfg,
        'history': trainer.history, 'kept_epoch': trainer.best[1],
        # Fine-tuning time summed over epochs, so a resumed run reports all of it.
        'training_seconds': round(sum(h['seconds'] for h in trainer.history)),
        'held_out': held_out, 'seconds_this_run': round(time.time() - t0),
        'dataset_stats': {n: {'frames': int(len(d)),
                              'person_bins': int(d.columns[0].sum()),
                              'frames_with_person_bins': int((d.columns[0].sum(1) > 0).sum())}
                          for n, d in data.items()},
    }
    write_outputs(out_dir, info, onnx_path, command)
    log('wrote %s (%.1f MB), OpenCV parity %.1e' % (
        onnx_path, os.path.getsize(onnx_path) / 1e6, worst))
    return info
