"""The EKF's error against ground truth and against its own covariance (NEES).

Estimate and truth are joined on equal stamps (both are published once per lockstep tick,
stamped t_k). NEES is taken over the pose (x, y, yaw): a consistent filter's NEES follows
chi-square with 3 degrees of freedom, so 95 % of its ticks fall between that distribution's
2.5 % and 97.5 % quantiles.
"""

import math

import numpy as np
from scipy.stats import chi2

NEES_DOF = 3
BAND = 0.95


def wrap(angle):
    return (np.asarray(angle) + math.pi) % (2.0 * math.pi) - math.pi


def nees_band(dof=NEES_DOF, mass=BAND):
    """(low, high) of the two-sided `mass` interval of chi-square(dof)."""
    tail = (1.0 - mass) / 2.0
    return float(chi2.ppf(tail, dof)), float(chi2.ppf(1.0 - tail, dof))


def errors(estimate, truth):
    """Per joint stamp: {'t', 'ex', 'ey', 'epos', 'eyaw', 'sx', 'sy', 'syaw', 'nees'}.

    estimate: records.poses() of ekf/odom; truth: of ground_truth/odom. Ticks whose
    covariance is not positive definite get NaN NEES (counted by the caller as not valid).
    """
    index = {int(t): i for i, t in enumerate(truth['t'])}
    pairs = [(i, index[int(t)]) for i, t in enumerate(estimate['t']) if int(t) in index]
    if not pairs:
        return None
    e, g = (np.array(side) for side in zip(*pairs))
    diff = np.stack([estimate['x'][e] - truth['x'][g], estimate['y'][e] - truth['y'][g],
                     wrap(estimate['yaw'][e] - truth['yaw'][g])], axis=1)
    cov = estimate['cov'][e]
    nees = np.full(len(e), np.nan)
    for k in range(len(e)):
        try:
            nees[k] = float(diff[k] @ np.linalg.solve(cov[k], diff[k]))
        except np.linalg.LinAlgError:
            continue
        if not np.all(np.linalg.eigvalsh(cov[k]) > 0.0):
            nees[k] = np.nan
    variances = np.clip(np.stack([cov[:, 0, 0], cov[:, 1, 1], cov[:, 2, 2]], axis=1), 0.0, None)
    sigma = np.sqrt(variances)
    return {'t': estimate['t'][e], 'ex': diff[:, 0], 'ey': diff[:, 1],
            'epos': np.hypot(diff[:, 0], diff[:, 1]), 'eyaw': diff[:, 2],
            'sx': sigma[:, 0], 'sy': sigma[:, 1], 'syaw': sigma[:, 2], 'nees': nees}


def summary(err):
    """Numbers of one episode's errors for the report's table."""
    valid = err['nees'][np.isfinite(err['nees'])]
    low, high = nees_band()
    inside = np.logical_and(valid >= low, valid <= high)
    return {'ticks': int(len(err['t'])),
            'rmse_position': float(np.sqrt(np.mean(err['epos'] ** 2))),
            'rmse_yaw_deg': float(np.degrees(np.sqrt(np.mean(err['eyaw'] ** 2)))),
            'within_2sigma_x': float(np.mean(np.abs(err['ex']) <= 2.0 * err['sx'])),
            'within_2sigma_y': float(np.mean(np.abs(err['ey']) <= 2.0 * err['sy'])),
            'within_2sigma_yaw': float(np.mean(np.abs(err['eyaw']) <= 2.0 * err['syaw'])),
            'mean_nees': float(np.mean(valid)) if valid.size else float('nan'),
            'nees_in_band': float(np.mean(inside)) if valid.size else float('nan'),
            'nees_valid': int(valid.size)}


def ellipse(cov_xy, sigmas=2.0):
    """(width, height, angle_deg) of the `sigmas` ellipse of a 2x2 position covariance."""
    values, vectors = np.linalg.eigh(np.asarray(cov_xy, dtype=float))
    values = np.clip(values, 0.0, None)
    angle = math.degrees(math.atan2(vectors[1, 1], vectors[0, 1]))
    return 2.0 * sigmas * math.sqrt(values[1]), 2.0 * sigmas * math.sqrt(values[0]), angle
