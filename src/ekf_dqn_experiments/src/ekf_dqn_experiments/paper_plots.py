"""Figures 10-12 of the paper in its style (PNG, Agg backend), drawn from a sweep's runs.

10: moving averages of several algorithms, mean over seeds with a band (plot_seed_bands; or
one run each, plot_comparison); 11: score per episode averaged over seeds (plot_mean_scores);
12: a greedy trajectory over the world map (plot_trajectory). Figure 9, one run's score, is
the learner's own ekf_dqn_learning.plots.plot_scores.
"""

import numpy as np
from ekf_dqn_learning.metrics import MOVING_AVERAGE_WINDOW, moving_average
from ekf_dqn_learning.plots import finish_score_plot, save_figure

from .figure_style import plt
from .world_drawing import draw_world


def plot_comparison(runs, path, title='Moving average of the score',
                    window=MOVING_AVERAGE_WINDOW):
    """Moving averages of several runs on one axis, as in Figure 10; runs = {label: returns}."""
    figure, axes = plt.subplots(figsize=(8, 4.5))
    for label, returns in runs.items():
        axes.plot(range(len(returns)), moving_average(returns, window), linewidth=2.0,
                  label=label)
    finish_score_plot(figure, axes, title, path)


def _padded(curves):
    """Equal-length rows from curves of possibly different lengths, NaN past each end."""
    length = max(len(c) for c in curves)
    rows = np.full((len(curves), length), np.nan)
    for i, curve in enumerate(curves):
        rows[i, :len(curve)] = curve
    return rows


def seed_band(returns_per_seed, window=MOVING_AVERAGE_WINDOW, band='minmax'):
    """(mean, low, high) per episode of the seeds' moving averages.

    band 'minmax': low/high = min/max over the seeds; 'std': mean -+ one standard deviation.
    Episodes that only some seeds reached are averaged over those seeds.
    """
    if not returns_per_seed:
        raise ValueError('no runs')
    rows = _padded([moving_average(r, window) for r in returns_per_seed])
    mean = np.nanmean(rows, axis=0)
    if band == 'minmax':
        return mean, np.nanmin(rows, axis=0), np.nanmax(rows, axis=0)
    if band == 'std':
        std = np.nanstd(rows, axis=0)
        return mean, mean - std, mean + std
    raise ValueError('band must be minmax or std, not %r' % band)


def plot_seed_bands(groups, path, title='Moving average of the score',
                    window=MOVING_AVERAGE_WINDOW, band='minmax'):
    """Figure 10: per algorithm, the mean over seeds of the moving average, with a band.

    groups = {label: [returns of seed 1, returns of seed 2, ...]}; labels without runs are
    skipped.
    """
    figure, axes = plt.subplots(figsize=(8, 4.5))
    band_name = 'min-max' if band == 'minmax' else '±1 std'
    for label, runs in groups.items():
        runs = [r for r in runs if len(r)]
        if not runs:
            continue
        mean, low, high = seed_band(runs, window, band)
        episodes = np.arange(mean.size)
        line, = axes.plot(episodes, mean, linewidth=2.0,
                          label='%s (MA%d, mean of %d seeds)' % (label, window, len(runs)))
        axes.fill_between(episodes, low, high, color=line.get_color(), alpha=0.2,
                          linewidth=0)
    axes.text(0.01, 0.98, 'bands: %s over seeds' % band_name, transform=axes.transAxes,
              va='top', fontsize=8)
    finish_score_plot(figure, axes, title, path)


def plot_mean_scores(returns_per_seed, path, title='Score per episode',
                     window=MOVING_AVERAGE_WINDOW, reference=None):
    """Figure 11: score per episode averaged over seeds (light) and its moving average;
    `reference` (value, label): a dashed level to compare with (the paper's plateau)."""
    runs = [r for r in returns_per_seed if len(r)]
    if not runs:
        raise ValueError('no runs')
    mean = np.nanmean(_padded([np.asarray(r, dtype=float) for r in runs]), axis=0)
    episodes = range(mean.size)
    figure, axes = plt.subplots(figsize=(8, 4.5))
    axes.plot(episodes, mean, color='#9ecae1', linewidth=1.0,
              label='score (mean of %d seeds)' % len(runs))
    axes.plot(episodes, moving_average(mean, window), color='#08519c', linewidth=2.0,
              label='moving average (N=%d)' % window)
    if reference is not None:
        axes.axhline(reference[0], color='#d95f0e', linestyle='--', linewidth=1.5,
                     label=reference[1])
    finish_score_plot(figure, axes, title, path)


def plot_trajectory(world, xy, gps_xy, path, title='Trajectory of a greedy episode'):
    """Figure 12: the state source's path (line) and the GPS fixes (dots) over the world map.

    xy, gps_xy: sequences of (x, y) in map metres; gps_xy may be empty.
    """
    figure, axes = plt.subplots(figsize=(7.5, 7.0))
    draw_world(axes, world)
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    gps_xy = np.asarray(gps_xy, dtype=float).reshape(-1, 2)
    if gps_xy.size:
        axes.plot(gps_xy[:, 0], gps_xy[:, 1], linestyle='none', marker='.', markersize=3,
                  color='#e6550d', alpha=0.7, label='GPS fixes', zorder=5)
    if xy.size:
        axes.plot(xy[:, 0], xy[:, 1], color='#08519c', linewidth=2.0,
                  label='state source pose', zorder=6)
        axes.plot([xy[-1, 0]], [xy[-1, 1]], marker='*', markersize=12, color='#08519c',
                  linestyle='none', label='end', zorder=7)
    axes.set_aspect('equal')
    axes.autoscale_view()
    axes.set_xlabel('x (m)')
    axes.set_ylabel('y (m)')
    axes.set_title(title)
    axes.grid(True, alpha=0.3)
    axes.legend(loc='upper left', fontsize=8, framealpha=0.9)
    figure.tight_layout()
    save_figure(figure, path)
