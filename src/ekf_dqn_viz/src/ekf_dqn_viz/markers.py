"""What the demo draws in rviz, as plain data (no ROS): `viz_node` turns each `Shape` into
a visualization_msgs/Marker.

- the world file: walls and obstacles (boxes, with their yaw and colour), the targets (flat
  discs, numbered in visiting order) and the start pose;
- the people of ground_truth/people (a capsule-like cylinder with a head and their name);
- the robot at its true pose (its body box, a heading arrow, a line of mission text);
- the safety node's decision (a coloured line of text above the robot).
"""

import math
from dataclasses import dataclass, field
from typing import List, Tuple

GREY = (0.55, 0.55, 0.55, 1.0)
WHITE = (1.0, 1.0, 1.0, 1.0)
GREEN = (0.1, 0.75, 0.1, 1.0)
ORANGE = (1.0, 0.6, 0.0, 1.0)
RED = (0.9, 0.1, 0.1, 1.0)
ROBOT_COLOUR = (0.75, 0.15, 0.1, 1.0)
SKIN = (0.93, 0.76, 0.62, 1.0)
PERSON_COLOUR = (0.2, 0.3, 0.8, 1.0)
# Text offsets along map y: the view is top-down, where a height would not separate lines.
MISSION_OFFSET = 0.55
SAFETY_OFFSET = -0.55


@dataclass
class Shape:
    """One marker: kind is cube, cylinder, sphere, arrow or text; pose (x, y, z, yaw) in
    `frame`; scale as rviz reads it for that kind (text: only z, the letter height)."""

    ns: str
    id: int
    kind: str
    pose: Tuple[float, float, float, float]
    scale: Tuple[float, float, float]
    colour: Tuple[float, float, float, float]
    text: str = ''
    frame: str = 'map'


@dataclass
class SafetyView:
    """The line of text for one safety/status and its colour."""

    level: str          # clear, slowed, stopped
    text: str
    colour: Tuple[float, float, float, float] = field(default=GREEN)


def rgb(values, alpha=1.0, default=GREY):
    """A world file's [r, g, b] (0-255) as rviz's 0-1 floats."""
    if not values or len(values) != 3:
        return default
    return tuple(float(v) / 255.0 for v in values) + (alpha,)


def world_shapes(world):
    """Every static thing of a world file (its YAML as a dict) as Shapes in `map`."""
    shapes = []
    for ns, items, colour in (('walls', world.get('walls') or [], GREY),
                              ('obstacles', world.get('obstacles') or [], (0.5, 0.35, 0.2, 1.0))):
        for i, box in enumerate(items):
            sx, sy, sz = (float(v) for v in box['size'])
            x, y = (float(v) for v in box['center'])
            shapes.append(Shape(ns, i, 'cube', (x, y, sz / 2.0, float(box.get('yaw', 0.0))),
                                (sx, sy, sz), rgb(box.get('color'), default=colour)))
    for i, target in enumerate(world.get('targets') or []):
        x, y = (float(v) for v in target['center'])
        radius = float(target.get('radius', 0.35))
        shapes.append(Shape('targets', i, 'cylinder', (x, y, 0.005, 0.0),
                            (2 * radius, 2 * radius, 0.01), rgb(target.get('color'))))
        shapes.append(Shape('target_labels', i, 'text', (x, y - radius - 0.15, 0.3, 0.0),
                            (0.0, 0.0, 0.2),
                            WHITE, '%d %s' % (i + 1, target.get('name', ''))))
    start = world.get('start')
    if start:
        shapes.append(Shape('start', 0, 'arrow', (float(start['x']), float(start['y']), 0.01,
                                                  float(start.get('theta', 0.0))),
                            (0.4, 0.05, 0.05), (0.3, 0.3, 1.0, 0.8)))
    return shapes


def people_colours(world):
    """{name: colour} of the world file's people (their `color`, else a blue)."""
    return {p['name']: rgb(p.get('color'), default=PERSON_COLOUR)
            for p in world.get('people') or [] if isinstance(p, dict) and 'name' in p}


def people_shapes(people, colours=None):
    """Shapes of ground_truth/people: `people` is [(name, x, y, radius, height)], each
    drawn in its world-file colour (`colours`, from people_colours)."""
    colours = colours or {}
    shapes = []
    for i, (name, x, y, radius, height) in enumerate(people):
        body = max(height - 2 * radius, 0.1)
        shapes.append(Shape('people', i, 'cylinder', (x, y, body / 2.0, 0.0),
                            (2 * radius, 2 * radius, body), colours.get(name, PERSON_COLOUR)))
        # A head narrower than the body, so that from above the body's colour shows round it.
        head = 1.2 * radius
        shapes.append(Shape('people_heads', i, 'sphere', (x, y, body + radius, 0.0),
                            (head, head, head), SKIN))
        shapes.append(Shape('people_names', i, 'text', (x, y + radius + 0.15, height, 0.0),
                            (0.0, 0.0, 0.15), WHITE, name))
    return shapes


def robot_shapes(x, y, yaw, size, mission_text=''):
    """The robot's body box (size = length, width, height) at its true pose, an arrow along
    its heading and the mission line above it."""
    length, width, height = size
    shapes = [Shape('robot', 0, 'cube', (x, y, height / 2.0, yaw), (length, width, height),
                    ROBOT_COLOUR),
              Shape('robot', 1, 'arrow', (x, y, height + 0.02, yaw), (0.5, 0.06, 0.06),
                    (1.0, 1.0, 0.0, 1.0))]
    if mission_text:
        shapes.append(Shape('robot', 2, 'text', (x, y + MISSION_OFFSET, height + 1.0, 0.0),
                            (0.0, 0.0, 0.18), WHITE, mission_text))
    return shapes


def mission_text(episode, tick, next_target_name, targets_reached, num_targets, done=False,
                 reason=''):
    """The line shown above the robot: episode, tick, targets and what is next."""
    if done:
        return 'episode %d ended at tick %d: %s' % (episode, tick, reason or 'done')
    return 'episode %d, tick %d: %d/%d targets, next %s' % (
        episode, tick, targets_reached, num_targets, next_target_name or '-')


def safety_view(braking, speed_scale, reason, limiting, nearest_range, nearest_kind):
    """What one safety/status says, in words and colour: clear (green), slowed (orange) or
    stopped (red; includes turning in place and the fail-safe brake)."""
    near = ''
    if nearest_range is not None and nearest_range >= 0 and nearest_kind:
        near = ', nearest %s %.2f m' % (nearest_kind, nearest_range)
    if not braking:
        return SafetyView('clear', 'safety: clear' + near, GREEN)
    why = reason or limiting or 'braking'
    if speed_scale > 0:
        return SafetyView('slowed', 'safety: slowed to %d %% (%s)%s'
                          % (int(round(100 * speed_scale)), why, near), ORANGE)
    return SafetyView('stopped', 'safety: STOP (%s)%s' % (why, near), RED)


def safety_shape(view, x, y):
    """The safety line, below the robot in the top-down view."""
    return Shape('safety', 0, 'text', (x, y + SAFETY_OFFSET, 1.2, 0.0), (0.0, 0.0, 0.2),
                 view.colour, view.text)


def yaw_quaternion(yaw):
    """(x, y, z, w) of a rotation by yaw about z."""
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def yaw_of(qx, qy, qz, qw):
    return math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))


def latest_people(people_msg_people) -> List[Tuple[str, float, float, float, float]]:
    """[(name, x, y, radius, height)] of a People message's people (duck-typed)."""
    return [(p.name, p.position.x, p.position.y, p.radius, p.height)
            for p in people_msg_people]
