"""Figures in the style of the paper's Figures 9-12 (PNG, Agg backend).

9: one run's score per episode and its moving average (plot_scores); 10: moving averages of
several algorithms, mean over seeds with a band (plot_seed_bands); 11: score per episode
averaged over seeds (plot_mean_scores); 12: a greedy trajectory over the world map
(plot_trajectory).
"""

import math
import os

import matplotlib

matplotlib.use('Agg')  # headless: runs happen on machines without a display
import matplotlib.pyplot as plt  # noqa: E402  (must follow the backend choice)
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from .metrics import MOVING_AVERAGE_WINDOW, moving_average  # noqa: E402


def plot_scores(returns, path, title='Score per episode', window=MOVING_AVERAGE_WINDOW):
    """Per-episode return (light) and its trailing moving average (dark), as in Figure 9."""
    episodes = range(len(returns))
    figure, axes = plt.subplots(figsize=(8, 4.5))
    axes.plot(episodes, returns, color='#9ecae1', linewidth=1.0, label='score')
    axes.plot(episodes, moving_average(returns, window), color='#08519c', linewidth=2.0,
              label='moving average (N=%d)' % window)
    _finish(figure, axes, title, path)


def plot_comparison(runs, path, title='Moving average of the score',
                    window=MOVING_AVERAGE_WINDOW):
    """Moving averages of several runs on one axis, as in Figure 10; runs = {label: returns}."""
    figure, axes = plt.subplots(figsize=(8, 4.5))
    for label, returns in runs.items():
        axes.plot(range(len(returns)), moving_average(returns, window), linewidth=2.0,
                  label=label)
    _finish(figure, axes, title, path)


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
    _finish(figure, axes, title, path)


def plot_mean_scores(returns_per_seed, path, title='Score per episode',
                     window=MOVING_AVERAGE_WINDOW):
    """Figure 11: score per episode averaged over seeds (light) and its moving average."""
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
    _finish(figure, axes, title, path)


def _box_corners(center, size, yaw):
    cx, cy = float(center[0]), float(center[1])
    hx, hy = float(size[0]) / 2.0, float(size[1]) / 2.0
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]


def _rgb(color, default):
    if not isinstance(color, (list, tuple)) or len(color) < 3:
        return default
    return tuple(min(max(float(c) / 255.0, 0.0), 1.0) for c in color[:3])


def draw_world(axes, world):
    """Walls, obstacles, targets (in their colours, numbered in visiting order), people and
    the start pose of a world file (the dict of config/worlds/*.yaml) on `axes`."""
    for wall in world.get('walls') or []:
        axes.add_patch(Polygon(_box_corners(wall['center'], wall['size'], wall.get('yaw', 0.0)),
                               closed=True, facecolor=_rgb(wall.get('color'), (0.35,) * 3),
                               edgecolor='black', linewidth=0.5))
    for obstacle in world.get('obstacles') or []:
        corners = _box_corners(obstacle['center'], obstacle['size'], obstacle.get('yaw', 0.0))
        axes.add_patch(Polygon(corners, closed=True,
                               facecolor=_rgb(obstacle.get('color'), (0.6, 0.4, 0.2)),
                               edgecolor='black', linewidth=0.5))
    for i, target in enumerate(world.get('targets') or []):
        x, y = target['center']
        axes.add_patch(Circle((x, y), float(target.get('radius', 0.35)),
                              facecolor=_rgb(target.get('color'), (0.0, 0.7, 0.0)),
                              edgecolor='black', linewidth=1.0, zorder=2))
        axes.annotate('%d' % (i + 1), (x, y), xytext=(0, 16), textcoords='offset points',
                      ha='center', fontsize=8, fontweight='bold', zorder=8,
                      bbox={'boxstyle': 'round,pad=0.15', 'facecolor': 'white', 'alpha': 0.8})
    for person in world.get('people') or []:
        points = person.get('path') or []
        if not points:
            continue
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        if len(points) > 1:
            axes.plot(xs, ys, color='#3c50a0', linestyle=':', linewidth=1.0)
        axes.add_patch(Circle((xs[0], ys[0]), float(person.get('radius', 0.2)),
                              facecolor=_rgb(person.get('color'), (0.24, 0.31, 0.63)),
                              edgecolor='black', hatch='///', zorder=3, label='person'))
    start = world.get('start')
    if isinstance(start, dict):
        x, y, theta = (float(start.get(k, 0.0)) for k in ('x', 'y', 'theta'))
        axes.plot([x], [y], marker='s', color='black', markersize=7, linestyle='none',
                  label='start', zorder=4)
        axes.annotate('', xy=(x + 0.5 * math.cos(theta), y + 0.5 * math.sin(theta)),
                      xytext=(x, y), arrowprops={'arrowstyle': '->', 'color': 'black'})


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
    _save(figure, path)


def _finish(figure, axes, title, path):
    axes.set_xlabel('Episodes')
    axes.set_ylabel('Score')
    axes.set_title(title)
    axes.grid(True, alpha=0.3)
    axes.legend(loc='lower right')
    figure.tight_layout()
    _save(figure, path)


def _save(figure, path):
    tmp = '%s.tmp.png' % path
    try:
        figure.savefig(tmp, dpi=100)
    finally:
        plt.close(figure)
    os.replace(tmp, path)
