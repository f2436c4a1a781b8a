"""One episode's EKF error against ground truth with the filter's own ±2σ, and its NEES
against the 95 % chi-square band."""

import numpy as np

from .estimation_error import BAND, NEES_DOF, nees_band
from .figure_style import plt, save


def _seconds(err):
    return (err['t'] - err['t'][0]) * 1e-9


def plot_errors(path, title, err):
    """x, y and heading error over the episode's time, each with its ±2σ band."""
    t = _seconds(err)
    figure, axes = plt.subplots(3, 1, figsize=(8.0, 7.0), sharex=True)
    rows = (('ex', 'sx', 'x error (m)', 1.0), ('ey', 'sy', 'y error (m)', 1.0),
            ('eyaw', 'syaw', 'heading error (deg)', 180.0 / np.pi))
    for ax, (e, s, label, scale) in zip(axes, rows):
        band = 2.0 * err[s] * scale
        ax.fill_between(t, -band, band, color='#c6dbef', label='±2σ of the EKF')
        ax.plot(t, err[e] * scale, color='#08519c', linewidth=1.2, label='EKF − truth')
        ax.axhline(0.0, color='black', linewidth=0.5)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc='upper right', fontsize=8)
    axes[-1].set_xlabel('time since the episode start (s)')
    axes[0].set_title(title)
    figure.tight_layout()
    save(figure, path)


def plot_nees(path, title, err):
    """NEES of the pose (x, y, yaw) per tick, with the two-sided 95 % chi-square band."""
    t = _seconds(err)
    low, high = nees_band()
    figure, ax = plt.subplots(figsize=(8.0, 3.6))
    ax.axhspan(low, high, color='#c7e9c0',
               label='%d %% band of χ²(%d): %.2f – %.2f' % (round(BAND * 100), NEES_DOF, low, high))
    ax.plot(t, err['nees'], color='#006d2c', linewidth=1.2, marker='.', markersize=3,
            label='NEES of (x, y, ψ)')
    ax.axhline(NEES_DOF, color='#006d2c', linewidth=0.6, linestyle='--',
               label='expected value %d' % NEES_DOF)
    finite = err['nees'][np.isfinite(err['nees'])]
    if finite.size and finite.max() > 10 * high:
        ax.set_yscale('log')
    ax.set_xlabel('time since the episode start (s)')
    ax.set_ylabel('NEES')
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc='upper right', fontsize=8)
    figure.tight_layout()
    save(figure, path)
