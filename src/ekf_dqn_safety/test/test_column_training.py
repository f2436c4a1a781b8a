"""ROS-free tests of the column model's training code (pytest)."""
import os
import sys

import numpy as np
import pytest
import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from ekf_dqn_safety_training import (column_metrics, column_pipeline,  # noqa: E402
                                     column_trainer, dataset_io, model, model_card)


def test_column_model_has_one_probability_per_bin():
    net = model.build('mobilenet_v2', outputs=20).eval()
    with torch.no_grad():
        p = model.WithSigmoid(net)(torch.zeros(2, 4, 60, 80))
    assert p.shape == (2, 20)
    assert torch.all((p > 0) & (p < 1))


def test_mirrored_images_get_mirrored_bins(tmp_path):
    t = column_trainer.ColumnTrainer('mobilenet_v2', None, str(tmp_path), 4, epochs=1)
    y = torch.tensor([[1., 0., 0., 0.], [1., 1., 0., 0.]])
    out = t.flip_labels(y, torch.tensor([True, False]))
    assert out.tolist() == [[0., 0., 0., 1.], [1., 1., 0., 0.]]
    assert y.tolist()[0] == [1., 0., 0., 0.]  # the caller's labels are left alone


def test_above_horizon_depth_ignores_the_floor_and_missing_readings():
    depth = np.full((1, 6, 4), np.nan, np.float32)
    depth[0, :3, 0] = [3.0, 2.0, np.nan]   # rows 0-2 are at or above the horizon (cy 2.5)
    depth[0, 3:, :] = 0.6                  # the floor
    d = column_metrics.above_horizon_depth(depth, 2)
    assert d[0, 0] == pytest.approx(2.0)
    assert np.isnan(d[0, 1])


def test_column_metrics_by_band_and_bearing():
    person = np.array([[1, 0, 0, 0, 0, 1]])
    pred = np.array([[1, 1, 0, 0, 0, 0]])
    depth = np.array([[0.7, 1.5, np.nan, 2.5, 3.5, 4.0]])
    s = column_metrics.summary(person, pred, depth)
    assert (s['tp'], s['fp'], s['fn']) == (1, 1, 1)
    assert s['f1'] == pytest.approx(0.5)
    bands = {b['band']: b for b in s['bands']}
    assert bands['<1 m']['recall'] == 1.0
    assert bands['1-2 m']['fp'] == 1 and bands['1-2 m']['precision'] == 0.0
    assert bands['3-4.5 m']['recall'] == 0.0
    bearings = {b['bearing']: b for b in s['bearings']}
    assert bearings['left']['tp'] == 1 and bearings['left']['fp'] == 1
    assert bearings['right']['fn'] == 1
    assert '| <1 m | 1 | 100.0 % | 100.0 % | 100.0 % | 0 |' in column_metrics.markdown(s)


def test_threshold_is_the_best_validation_f1():
    truth = np.array([[1, 0, 1, 0]], bool)
    p = np.array([[0.45, 0.2, 0.9, 0.35]])
    t, scores = column_pipeline.pick_threshold(p, truth, [0.3, 0.4, 0.5])
    assert t == 0.4 and scores[1] == 1.0


def test_columns_csv_is_read_and_checked(tmp_path):
    (tmp_path / 'columns.csv').write_text(
        'index,person_0,person_1,depth_0,depth_1\n0,1,0,0.8,-1\n1,0,0,-1,-1\n')
    person, depth = dataset_io.load_columns(str(tmp_path), 2)
    assert person.tolist() == [[1, 0], [0, 0]]
    assert depth[0, 0] == pytest.approx(0.8)
    with pytest.raises(dataset_io.DatasetError, match='does not match'):
        dataset_io.load_columns(str(tmp_path), 3)
    assert dataset_io.load_columns(str(tmp_path / 'nowhere'), 2) is None


def test_locator_config_checks_name_the_problem():
    good = {'arch': 'mobilenet_v2', 'pretrained': True, 'seed': 0, 'epochs': 1, 'batch': 8,
            'lr': 1e-3, 'schedule_epochs': 1, 'bins': 20, 'column_min_pixels': 2,
            'thresholds': [0.5],
            'near_distance': 1.2, 'min_visible_fraction': 0.03, 'sensors': 'config/sensors.yaml',
            'datasets': {'train': {'frames': 10, 'seed': 1}, 'val': {'frames': 10, 'seed': 2}}}
    column_pipeline.check_config(good)
    with pytest.raises(column_pipeline.PipelineError, match='missing keys'):
        column_pipeline.check_config({k: v for k, v in good.items() if k != 'bins'})
    with pytest.raises(column_pipeline.PipelineError, match='bins'):
        column_pipeline.check_config(dict(good, bins=0))
    with pytest.raises(column_pipeline.PipelineError, match='schedule_epochs'):
        column_pipeline.check_config(dict(good, epochs=2))


def test_each_card_writer_keeps_the_other_part(tmp_path):
    card = tmp_path / 'MODEL_CARD.md'
    card.write_text('# Model card: person_near\nnear text\n\n' + model_card.COLUMNS_MARKER +
                    '\ncolumns text\n')
    near, columns, kept = model_card._parts(str(card))
    assert kept == ''
    assert near.startswith('# Model card: person_near') and 'columns' not in near
    assert columns.strip().startswith(model_card.COLUMNS_MARKER) and 'columns text' in columns
