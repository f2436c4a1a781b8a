"""One episode on the world map: true path, GPS fixes, EKF estimate with 2-sigma ellipses
once a second, p-step predictions as arrows, safety interventions and contacts."""

import numpy as np
from matplotlib.patches import Ellipse

from .estimation_error import ellipse
from .figure_style import plt, save
from .world_drawing import draw_world

ELLIPSE_EVERY_NS = 1_000_000_000


def once_a_second(stamps):
    """Indices of the first stamp in every whole second since the first one."""
    chosen, next_mark = [], None
    for i, t in enumerate(stamps):
        if next_mark is None or t >= next_mark:
            chosen.append(i)
            next_mark = (t if next_mark is None else next_mark) + ELLIPSE_EVERY_NS
            while next_mark <= t:
                next_mark += ELLIPSE_EVERY_NS
    return chosen


def plot_episode_map(path, title, world, layers):
    """layers: dict with optional 'truth', 'gps', 'ekf' (records dicts sliced to the
    episode), 'predictions', 'stopped' / 'slowed' / 'contacts' ([(x, y, label)])."""
    figure, axes = plt.subplots(figsize=(8.0, 7.5))
    if world:
        draw_world(axes, world)
    truth, gps, ekf = layers.get('truth'), layers.get('gps'), layers.get('ekf')
    if gps is not None and len(gps['t']):
        axes.plot(gps['x'], gps['y'], linestyle='none', marker='.', markersize=4,
                  color='#e6550d', alpha=0.8, label='GPS fixes', zorder=5)
    if truth is not None and len(truth['t']):
        axes.plot(truth['x'], truth['y'], color='black', linewidth=1.8, label='true path',
                  zorder=6)
    if ekf is not None and len(ekf['t']):
        axes.plot(ekf['x'], ekf['y'], color='#2171b5', linewidth=1.4, label='EKF estimate',
                  zorder=7)
        for n, i in enumerate(once_a_second(ekf['t'])):
            width, height, angle = ellipse(ekf['cov'][i][:2, :2])
            axes.add_patch(Ellipse((ekf['x'][i], ekf['y'][i]), width, height, angle=angle,
                                   fill=False, edgecolor='#6baed6', linewidth=0.9, zorder=7,
                                   label='EKF 2σ, once a second' if n == 0 else None))
    _predictions(axes, layers.get('predictions'), ekf)
    _marks(axes, layers.get('slowed'), 'v', '#fd8d3c', 'safety node slowed')
    _marks(axes, layers.get('stopped'), 'X', '#d62728', 'safety node stopped')
    contacts = layers.get('contacts') or []
    for kind, colour in (('wall or obstacle', '#54278f'), ('person', '#e7298a')):
        _marks(axes, [c for c in contacts if c[2] == kind], '*', colour, 'contact: ' + kind,
               size=15)
    axes.set_aspect('equal')
    axes.autoscale_view()
    axes.set_xlabel('x (m, map: east)')
    axes.set_ylabel('y (m, map: north)')
    axes.set_title(title)
    axes.grid(True, alpha=0.3)
    handles, labels = axes.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    axes.legend(unique.values(), unique.keys(), loc='upper left', fontsize=7, framealpha=0.9)
    figure.tight_layout()
    save(figure, path)


def _predictions(axes, predictions, ekf):
    """An arrow from the estimate at tick k through its predicted positions k+1..k+P."""
    if predictions is None or ekf is None or not len(predictions['t']):
        return
    where = {int(t): i for i, t in enumerate(ekf['t'])}
    first = True
    for t, xy in zip(predictions['t'], predictions['xy']):
        i = where.get(int(t))
        if i is None or not np.isfinite(xy).all():
            continue
        chain = np.vstack([[ekf['x'][i], ekf['y'][i]], xy])
        axes.plot(chain[:-1, 0], chain[:-1, 1], color='#31a354', linewidth=0.8, zorder=8)
        axes.annotate('', xy=chain[-1], xytext=chain[-2], zorder=8,
                      arrowprops={'arrowstyle': '->', 'color': '#31a354', 'linewidth': 0.8})
        if first:
            axes.plot([], [], color='#31a354', linewidth=0.8,
                      label='EKF %d-step prediction' % (len(chain) - 1))
            first = False


def _marks(axes, points, marker, colour, label, size=9):
    if not points:
        return
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    axes.plot(xs, ys, linestyle='none', marker=marker, markersize=size, color=colour,
              markeredgecolor='black', markeredgewidth=0.5, label=label, zorder=9)
