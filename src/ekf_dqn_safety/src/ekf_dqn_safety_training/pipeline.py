"""train_classifier.py's steps: datasets -> fine-tuning -> ONNX -> held-out evaluation."""
import hashlib
import os
import subprocess
import time

import numpy as np
import yaml

from . import dataset_io, export, metrics, model, model_card, preprocess, pretrained

KEYS = {'arch', 'pretrained', 'seed', 'epochs', 'batch', 'lr', 'threshold', 'near_distance',
        'min_visible_fraction', 'sensors', 'datasets'}
DATASET_KEYS = {'frames', 'seed', 'file_world_share', 'worlds'}
SPLITS = ('train', 'val')
PARITY_TOLERANCE = 1e-4
SAMPLES = 8


class PipelineError(RuntimeError):
    pass


def check_config(cfg):
    if not isinstance(cfg, dict):
        raise PipelineError('the training config must be a mapping')
    unknown, missing = set(cfg) - KEYS, KEYS - set(cfg)
    if unknown or missing:
        raise PipelineError('training config: unknown keys %s, missing keys %s' % (
            sorted(unknown), sorted(missing)))
    if cfg['arch'] not in model.ARCHS:
        raise PipelineError('arch must be one of %s' % ', '.join(model.ARCHS))
    if cfg['pretrained'] and cfg['arch'] not in model.PRETRAINED_ARCHS:
        raise PipelineError('pretrained weights exist here only for %s'
                            % ', '.join(model.PRETRAINED_ARCHS))
    for split in SPLITS:
        if split not in cfg['datasets']:
            raise PipelineError('datasets needs a %r entry' % split)
    for name, d in cfg['datasets'].items():
        if not isinstance(d, dict) or set(d) - DATASET_KEYS or not {'frames', 'seed'} <= set(d):
            raise PipelineError('datasets/%s needs frames and seed (and may set %s)' % (
                name, ', '.join(sorted(DATASET_KEYS - {'frames', 'seed'}))))


def make_dataset(binary, root, cfg, name, work, extra=()):
    d = cfg['datasets'][name]
    out = os.path.join(work, 'datasets', name)
    cmd = [binary, '--out', out, '--frames', str(d['frames']), '--seed', str(d['seed']),
           '--sensors', os.path.join(root, cfg['sensors']),
           '--near-distance', str(cfg['near_distance']),
           '--min-visible-fraction', str(cfg['min_visible_fraction'])]
    for w in d.get('worlds', []):
        cmd += ['--world', os.path.join(root, w)]
    if 'file_world_share' in d:
        cmd += ['--file-world-share', str(d['file_world_share'])]
    cmd += list(extra)
    meta = os.path.join(out, 'meta.yaml')
    if os.path.isfile(meta):
        with open(meta) as f:
            if yaml.safe_load(f).get('command') == ' '.join(['make_dataset'] + cmd[1:]):
                return dataset_io.load(out)
    if not os.access(binary, os.X_OK):
        raise PipelineError('%s not found: run `make build` first' % binary)
    subprocess.run(cmd, check=True)
    return dataset_io.load(out)


def camera_depth_range(sensors_yaml):
    with open(sensors_yaml) as f:
        cam = yaml.safe_load(f)['camera']
    return [float(cam['min_depth']), float(cam['max_depth'])]


def inputs(ds):
    return preprocess.to_input(ds.rgb, ds.depth)


def evaluate_opencv(onnx_path, ds, threshold):
    """The deployed path: frames without any valid depth never reach the network (the node
    brakes on them), so they are counted apart; the rest is classified by cv::dnn."""
    has_depth = np.isfinite(ds.depth).reshape(len(ds), -1).any(axis=1)
    p = export.opencv_probabilities(onnx_path, inputs(ds)[has_depth])[:, 1]
    s = metrics.summary(ds.near[has_depth], p >= threshold,
                        ds.labels['nearest_distance'][has_depth])
    s['frames_without_depth'] = int((~has_depth).sum())
    s['frames_without_depth_near'] = int(ds.near[~has_depth].sum())
    return s


def write_samples(out_dir, ds, x, ref):
    """A few frames, their network input and PyTorch's output, for the C++ parity tests."""
    near = np.flatnonzero(ds.near == 1)[:SAMPLES // 2]
    clear = np.flatnonzero(ds.near == 0)[:SAMPLES // 2]
    idx = np.concatenate([near, clear])
    ds.rgb[idx].tofile(os.path.join(out_dir, 'samples_rgb.u8'))
    ds.depth[idx].tofile(os.path.join(out_dir, 'samples_depth.f32'))
    x[idx].tofile(os.path.join(out_dir, 'samples_input.f32'))
    with open(os.path.join(out_dir, 'samples.yaml'), 'w') as f:
        yaml.safe_dump({'frames': int(len(idx)), 'width': int(ds.rgb.shape[2]),
                        'height': int(ds.rgb.shape[1]), 'near': ds.near[idx].tolist(),
                        'p_near_torch': [float(v) for v in ref[idx, 1]]}, f)


def write_outputs(out_dir, info, onnx_path, command):
    with open(os.path.join(out_dir, 'person_near.yaml'), 'w') as f:
        f.write('# Written by %s; read by safety_node (preprocessing) and the model card.\n'
                % command)
        yaml.safe_dump(info, f, sort_keys=False)
    model_card.write(os.path.join(out_dir, 'MODEL_CARD.md'), info, os.path.getsize(onnx_path))


def evaluate_only(cfg, root, work, out_dir, binary, log, command):
    """Re-evaluates the model in out_dir on the held-out sets and rewrites its description
    and card (training history kept)."""
    check_config(cfg)
    with open(os.path.join(out_dir, 'person_near.yaml')) as f:
        info = yaml.safe_load(f)
    onnx_path = os.path.join(out_dir, info['onnx'])
    info['held_out'] = {}
    for name in cfg['datasets']:
        if name in SPLITS:
            continue
        s = evaluate_opencv(onnx_path, make_dataset(binary, root, cfg, name, work),
                            cfg['threshold'])
        info['held_out'][name] = s
        log('%s: accuracy %.4f, recall <= 0.8 m %.4f, %d frames without depth' % (
            name, s['accuracy'], s['recall_within_0.8m'], s['frames_without_depth']))
    info['evaluated_by'] = command
    write_outputs(out_dir, info, onnx_path, info['command'])
    return info


def run(cfg, root, work, out_dir, binary, resume, log, command):
    from .trainer import Trainer  # imports torch: only when training

    check_config(cfg)
    t0 = time.time()
    data = {name: make_dataset(binary, root, cfg, name, work) for name in cfg['datasets']}
    weights = pretrained.weights_path(os.path.join(work, 'cache')) if cfg['pretrained'] else None
    x_train, x_val = inputs(data['train']), inputs(data['val'])
    trainer = Trainer(cfg['arch'], weights, os.path.join(work, cfg['arch']), seed=cfg['seed'],
                      epochs=cfg['epochs'], batch=cfg['batch'], lr=cfg['lr'], log=log)
    if resume:
        trainer.resume()
    net = trainer.fit(x_train, data['train'].near, x_val, data['val'].near,
                      data['val'].labels['nearest_distance'])
    net.eval()

    os.makedirs(out_dir, exist_ok=True)
    onnx_path = os.path.join(out_dir, 'person_near.onnx')
    h, w = x_val.shape[2:]
    export.export_onnx(net, onnx_path, h, w)
    worst, ref = export.parity(net, onnx_path, x_val[:64])
    if worst > PARITY_TOLERANCE:
        raise PipelineError('OpenCV and PyTorch differ by %.2e (> %.0e)' % (
            worst, PARITY_TOLERANCE))
    write_samples(out_dir, data['val'], x_val[:64], ref)

    held_out = {name: evaluate_opencv(onnx_path, ds, cfg['threshold'])
                for name, ds in data.items() if name not in SPLITS}
    for name, s in held_out.items():
        log('%s: accuracy %.4f, recall %.4f, recall <= 0.8 m %.4f' % (
            name, s['accuracy'], s['recall'], s['recall_within_0.8m']))
    with open(onnx_path, 'rb') as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    info = {
        'onnx': 'person_near.onnx', 'onnx_sha256': digest, 'opset': export.OPSET,
        'arch': cfg['arch'], 'pretrained': bool(cfg['pretrained']),
        'pretrained_source': ('%s %s (%s, sha256 %s)' % (
            pretrained.PACKAGE, pretrained.VERSION, pretrained.WEIGHTS_MEMBER.split('/')[-1],
            pretrained.WEIGHTS_SHA256)) if cfg['pretrained'] else 'none: trained from scratch',
        'input_width': int(w), 'input_height': int(h),
        'mean': [float(v) for v in preprocess.MEAN], 'std': [float(v) for v in preprocess.STD],
        'depth_clip': float(preprocess.DEPTH_CLIP), 'near_distance': cfg['near_distance'],
        'min_visible_fraction': cfg['min_visible_fraction'], 'threshold': cfg['threshold'],
        'camera_depth_range': camera_depth_range(os.path.join(root, cfg['sensors'])),
        'parity_max_abs_diff': worst, 'command': command, 'config': cfg,
        'history': trainer.history, 'kept_epoch': trainer.best[1],
        'held_out': held_out, 'training_seconds': round(time.time() - t0),
        'dataset_stats': {n: {k: d.meta[k] for k in ('frames', 'near_frames', 'ambiguous_dropped')}
                          for n, d in data.items()},
    }
    write_outputs(out_dir, info, onnx_path, command)
    log('wrote %s (%.1f MB), OpenCV parity %.1e' % (
        onnx_path, os.path.getsize(onnx_path) / 1e6, worst))
    return info
