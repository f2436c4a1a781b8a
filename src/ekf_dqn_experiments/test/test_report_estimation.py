"""The EKF's error against ground truth, its NEES and the 95 % chi-square band."""

import math

import numpy as np
import pytest

from ekf_dqn_experiments import estimation_error


def poses(t, x, y, yaw, cov=None):
    n = len(t)
    return {'t': np.asarray(t, dtype=np.int64), 'x': np.asarray(x, float),
            'y': np.asarray(y, float), 'yaw': np.asarray(yaw, float),
            'cov': np.tile(np.eye(3), (n, 1, 1)) if cov is None else np.asarray(cov, float)}


def test_the_band_holds_95_percent_of_chi_square_3():
    rng = np.random.default_rng(1)
    samples = np.sum(rng.standard_normal((200000, 3)) ** 2, axis=1)
    low, high = estimation_error.nees_band()
    assert np.mean((samples >= low) & (samples <= high)) == pytest.approx(0.95, abs=0.005)


def test_errors_are_joined_on_equal_stamps_and_the_heading_error_wraps():
    cov = np.diag([0.04, 0.01, 0.25])
    estimate = poses([10, 20, 30], [1.2, 2.0, 9.0], [0.1, 0.0, 0.0],
                     [math.pi - 0.1, 0.0, 0.0], cov=[cov] * 3)
    truth = poses([10, 20], [1.0, 2.0], [0.0, 0.0], [-math.pi + 0.1, 0.0])
    err = estimation_error.errors(estimate, truth)
    assert list(err['t']) == [10, 20]
    assert err['ex'][0] == pytest.approx(0.2) and err['ey'][0] == pytest.approx(0.1)
    assert err['eyaw'][0] == pytest.approx(-0.2)
    # (0.2^2 / 0.04) + (0.1^2 / 0.01) + (0.2^2 / 0.25)
    assert err['nees'][0] == pytest.approx(1.0 + 1.0 + 0.16)
    assert err['sx'][0] == pytest.approx(0.2) and err['syaw'][0] == pytest.approx(0.5)
    stats = estimation_error.summary(err)
    assert stats['ticks'] == 2 and stats['within_2sigma_x'] == 1.0


def test_a_covariance_that_is_not_positive_definite_gives_no_nees():
    estimate = poses([1], [1.0], [0.0], [0.0], cov=[np.diag([1.0, 0.0, 1.0])])
    err = estimation_error.errors(estimate, poses([1], [0.0], [0.0], [0.0]))
    assert math.isnan(err['nees'][0])
    assert estimation_error.summary(err)['nees_valid'] == 0


def test_no_common_stamp_gives_no_errors():
    assert estimation_error.errors(poses([1], [0], [0], [0]), poses([2], [0], [0], [0])) is None


def test_the_ellipse_lies_along_the_larger_variance():
    width, height, angle = estimation_error.ellipse([[0.01, 0.0], [0.0, 0.04]])
    assert (width, height) == pytest.approx((0.8, 0.4))
    assert abs(math.cos(math.radians(angle))) == pytest.approx(0.0, abs=1e-9)
