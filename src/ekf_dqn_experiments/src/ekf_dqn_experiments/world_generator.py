"""Random indoor worlds for the navigation task, one per seed, in the world-file format of
config/worlds/track.yaml (the simulator's `check_world --drive` accepts every one).

A world is one rectangular room with its south-west corner where the paper's track has
it, so positions stay in the range the learner's default normalisation was set for; a
start pose near the west wall; 3 to 7 boxes placed at random; and three targets with legs
about as long as the track's (2.5 to 3.8 m). A drawn world is kept only if
- every target is inside the room with TARGET_CLEARANCE to every box,
- a robot with DRIVE_CLEARANCE to every box can reach each target from the start, and
- the paper's three actions can finish the mission: the waypoint rule of the simulator's
  solvability test (turn while the target's bearing is off by more than 0.1 rad, else
  drive straight), on the task's 0.5 s ticks, reaches the three targets in order within
  DRIVE_TICKS ticks with DRIVE_MARGIN to spare around the robot's footprint. The robot
  turns on 0.83 m arcs only, so a target near a wall can be unreachable in practice even
  when a path to it exists.
Otherwise the same random stream draws again, so a seed always gives the same world.
ROS-free (numpy, scipy).
"""

import math

import numpy as np
from scipy import ndimage

WEST, SOUTH = -1.55, -2.05          # the track's south-west wall corner (map m)
WIDTH = (6.0, 10.0)                 # room size drawn from these ranges (m); the track
DEPTH = (5.5, 9.0)                  # is 9.1 x 8.5
OBSTACLES = (3, 7)
LEG = (2.5, 3.8)                    # start -> 1st and target -> next target (m)
TARGET_RADIUS = 0.35
DRIVE_CLEARANCE = 0.45              # m from a box the robot's centre can pass (a 0.9 m gap)
TARGET_CLEARANCE = 0.6              # m from a target's centre to any box
START_CLEARANCE = 0.8
RESOLUTION = 0.05                   # m, the reachability grid
TARGET_COLORS = ([0, 190, 0], [250, 250, 250], [15, 15, 15])
TARGET_NAMES = ('green', 'white', 'black')
MAX_DRAWS = 2000
# The drive check: the default task's tick (config/tasks/default/simulator.yaml), the
# paper's actions as (v m/s, omega rad/s) from config/robot.yaml's wheels (radius 0.0975 m,
# separation 0.331 m): (3, 3), (1.5, 1) and (1, 1.5) rad/s.
TICK = 0.5
DRIVE_TICKS = 100                   # of the task's 150 (the track needs 81 this way)
DRIVE_MARGIN = 0.1                  # m beyond the footprint's circumscribed circle
FOOTPRINT_RADIUS = math.hypot(0.455, 0.381) / 2
_WHEEL_R, _AXLE = 0.0975, 0.331
ACTIONS = [(_WHEEL_R * (wl + wr) / 2, _WHEEL_R * (wr - wl) / _AXLE)
           for wl, wr in ((3.0, 3.0), (1.5, 1.0), (1.0, 1.5))]


class Box:
    def __init__(self, name, x, y, sx, sy, sz, yaw=0.0, color=None, wall=False):
        self.name, self.x, self.y = name, x, y
        self.sx, self.sy, self.sz, self.yaw = sx, sy, sz, yaw
        self.color, self.wall = color, wall
        self._cos, self._sin = math.cos(yaw), math.sin(yaw)

    def point_distance(self, x, y):
        """Distance from one point to this box's footprint (0 inside), in plain floats: the
        drive check calls it every substep, where numpy's per-call overhead would dominate.
        clearance_field does the same for a grid."""
        rx, ry = x - self.x, y - self.y
        dx = max(abs(self._cos * rx + self._sin * ry) - self.sx / 2, 0.0)
        dy = max(abs(-self._sin * rx + self._cos * ry) - self.sy / 2, 0.0)
        return math.hypot(dx, dy)

    def as_yaml(self):
        entry = {'name': self.name, 'center': [_r(self.x), _r(self.y)],
                 'size': [_r(self.sx), _r(self.sy), _r(self.sz)]}
        if self.yaw:
            entry['yaw'] = _r(self.yaw)
        if self.color is not None:
            entry['color'] = list(self.color)
        return entry


def _r(value):
    return round(float(value), 3)


def walls(width, depth):
    east, north = WEST + width, SOUTH + depth
    cx, cy = (WEST + east) / 2, (SOUTH + north) / 2
    t = 0.1
    return [Box('wall_south', cx, SOUTH, width + t, t, 1.0, wall=True),
            Box('wall_north', cx, north, width + t, t, 1.0, wall=True),
            Box('wall_west', WEST, cy, t, depth + t, 1.0, wall=True),
            Box('wall_east', east, cy, t, depth + t, 1.0, wall=True)]


def clearance_field(boxes, xs, ys):
    """Distance from every grid point to the nearest box's footprint (0 inside). Four
    buffers are reused for every box: a dozen fresh grid-sized arrays per box made the
    generator spend a quarter of its CPU in the kernel, allocating and faulting pages."""
    gx, gy = np.meshgrid(xs, ys)
    field = np.full(gx.shape, np.inf)
    rx, ry, lx, ly = (np.empty_like(gx) for _ in range(4))
    for b in boxes:
        np.subtract(gx, b.x, out=rx)
        np.subtract(gy, b.y, out=ry)
        np.multiply(b._cos, rx, out=lx)
        lx += np.multiply(b._sin, ry, out=ly)
        np.multiply(-b._sin, rx, out=rx)
        rx += np.multiply(b._cos, ry, out=ly)          # rx now holds the box-frame y
        np.abs(lx, out=lx)
        lx -= b.sx / 2
        np.maximum(lx, 0.0, out=lx)
        np.abs(rx, out=rx)
        rx -= b.sy / 2
        np.maximum(rx, 0.0, out=rx)
        np.hypot(lx, rx, out=lx)
        np.minimum(field, lx, out=field)
    return field


def reachable(boxes, width, depth, start, targets):
    """True if the robot's centre can drive from `start` to every target keeping
    DRIVE_CLEARANCE to every box (4-connected grid of RESOLUTION)."""
    xs = np.arange(WEST, WEST + width, RESOLUTION)
    ys = np.arange(SOUTH, SOUTH + depth, RESOLUTION)
    free = clearance_field(boxes, xs, ys) >= DRIVE_CLEARANCE
    labels, _ = ndimage.label(free)

    def label_at(x, y):
        return labels[int(round((y - SOUTH) / RESOLUTION)), int(round((x - WEST) / RESOLUTION))]

    home = label_at(*start)
    return home != 0 and all(label_at(x, y) == home for x, y in targets)


def _wrap(angle):
    return (angle + math.pi) % (2 * math.pi) - math.pi


def drive(boxes, start, theta, targets, substeps=10):
    """Ticks the waypoint rule needs to reach every target in order without coming within
    FOOTPRINT_RADIUS + DRIVE_MARGIN of a box; None if it cannot within DRIVE_TICKS."""
    x, y = start
    goal = 0
    for tick in range(DRIVE_TICKS):
        gx, gy = targets[goal]
        bearing = _wrap(math.atan2(gy - y, gx - x) - theta)
        v, omega = ACTIONS[2 if bearing > 0.1 else 1 if bearing < -0.1 else 0]
        dt = TICK / substeps
        for _ in range(substeps):
            if omega:
                x += v / omega * (math.sin(theta + omega * dt) - math.sin(theta))
                y -= v / omega * (math.cos(theta + omega * dt) - math.cos(theta))
            else:
                x += v * dt * math.cos(theta)
                y += v * dt * math.sin(theta)
            theta += omega * dt
            if _point_clearance(boxes, x, y) < FOOTPRINT_RADIUS + DRIVE_MARGIN:
                return None
            if math.hypot(gx - x, gy - y) < TARGET_RADIUS:
                goal += 1
                if goal == len(targets):
                    return tick + 1
                gx, gy = targets[goal]
    return None


def _point_clearance(boxes, x, y):
    """Distance from one point to the nearest box."""
    return min(b.point_distance(x, y) for b in boxes)


def _draw(rng):
    width, depth = rng.uniform(*WIDTH), rng.uniform(*DEPTH)
    room = walls(width, depth)
    east, north = WEST + width, SOUTH + depth
    start = (WEST + rng.uniform(1.0, 1.6), rng.uniform(SOUTH + 1.5, north - 1.5))
    targets, at = [], start
    for _ in range(3):
        leg, bearing = rng.uniform(*LEG), rng.uniform(-math.pi, math.pi)
        at = (at[0] + leg * math.cos(bearing), at[1] + leg * math.sin(bearing))
        targets.append(at)
    obstacles = []
    for i in range(int(rng.integers(OBSTACLES[0], OBSTACLES[1] + 1))):
        obstacles.append(Box('obstacle_%d' % i, rng.uniform(WEST, east), rng.uniform(SOUTH, north),
                             rng.uniform(0.3, 1.6), rng.uniform(0.3, 0.8), rng.uniform(0.4, 1.0),
                             yaw=rng.uniform(-math.pi / 2, math.pi / 2),
                             color=[int(c) for c in rng.integers(40, 220, 3)]))
    theta = math.atan2(targets[0][1] - start[1], targets[0][0] - start[0]) + rng.uniform(-0.5, 0.5)
    return width, depth, room, obstacles, start, theta, targets


def _acceptable(width, depth, room, obstacles, start, targets):
    inside = [WEST < x < WEST + width and SOUTH < y < SOUTH + depth for x, y in targets]
    if not all(inside):
        return False
    boxes = room + obstacles
    if _point_clearance(boxes, *start) < START_CLEARANCE:
        return False
    if any(_point_clearance(boxes, x, y) < TARGET_CLEARANCE for x, y in targets):
        return False
    if any(math.dist(a, b) < 2 * TARGET_RADIUS + 0.5
           for i, a in enumerate(targets) for b in targets[i + 1:]):
        return False
    return reachable(boxes, width, depth, start, targets)


def generate(seed):
    """The world of `seed` as a dict ready for yaml.safe_dump."""
    rng = np.random.default_rng([seed, 0x776f726c64])  # 'world'
    for draw in range(MAX_DRAWS):
        width, depth, room, obstacles, start, theta, targets = _draw(rng)
        if _acceptable(width, depth, room, obstacles, start, targets) and \
                drive(room + obstacles, start, theta, targets) is not None:
            break
    else:
        raise RuntimeError('no acceptable world in %d draws for seed %d' % (MAX_DRAWS, seed))
    return {
        'name': 'room_%d' % seed,
        'floor_color': [int(c) for c in rng.integers(130, 200, 3)],
        'walls': [w.as_yaml() for w in room],
        'obstacles': [o.as_yaml() for o in obstacles],
        'targets': [{'name': n, 'center': [_r(x), _r(y)], 'radius': TARGET_RADIUS, 'color': c}
                    for n, (x, y), c in zip(TARGET_NAMES, targets, TARGET_COLORS)],
        'start': {'x': _r(start[0]), 'y': _r(start[1]), 'theta': _r(theta),
                  'random_xy': 0.2, 'random_theta': 0.15},
    }, draw + 1
