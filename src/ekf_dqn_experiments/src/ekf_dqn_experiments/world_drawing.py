"""A world file (the dict of config/worlds/*.yaml) drawn on matplotlib axes: walls,
obstacles, numbered targets, people and the start pose. The paper's Figure 12, the run
report's episode maps and the safety suite's figures draw their maps with it."""

import math

from matplotlib.patches import Circle, Polygon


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
