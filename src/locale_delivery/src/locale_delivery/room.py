"""The room loop: waypoints through a room, from one sonar scan taken at its entry (no map needed), or
from the route a training run drove through it."""

import math
import statistics
from collections import deque

from locale_delivery.geometry import local_point, point_in, segment_distance, wrap


def loop_points(ranges, yaws, margin=1.0, max_reach=9.0, entry_depth=0.75):
    """Waypoints (x, y) in the door frame (y into the room) of a loop through the room, from a sonar scan
    taken at the entry (0, entry_depth) facing into the room.

    ranges[k], yaws[k]: sonar k's range from the robot's centre (inf: no echo) and its bearing,
    counter-clockwise from ahead, for an evenly spaced ring of n sonars, n a multiple of 12. Along the
    beams 90 (along the door's wall), 60, 30 and 0 degrees either side of ahead, a point short of what the
    beam sees by `margin`, at most 70 % of its range and max_reach, and short of what a neighbouring beam
    sees close beside the leg (nearer than the base's 0.3 m plus half the margin from it); swept from
    right to left, like the training runs' loops through free points ordered round the room. A beam that
    sees something close (furniture in front of the door) gives no point."""
    n = len(ranges)
    step = max(1, n // 12)  # 30 degrees
    spacing = 2 * math.pi / n

    def seen(k):
        r = ranges[k % n]
        return min(r, 12.0) if math.isfinite(r) else 8.0  # no echo at all: a smooth wall, or far

    points = []
    for k in range(-3 * step, 3 * step + 1, step):
        reach = min(0.7 * seen(k), seen(k) - margin, max_reach)
        for j in (k - 1, k + 1):
            if seen(j) < reach and seen(j) * math.sin(spacing) < 0.3 + 0.5 * margin:
                reach = min(reach, seen(j) - margin)
        if reach < 0.8:
            continue
        a = yaws[k % n]
        points.append((-reach * math.sin(a), entry_depth + reach * math.cos(a)))
    return points


def route_corners(route, tolerance=0.1):
    """The corners of a route (a list of (x, y)): the points where it turns, so that each straight stretch
    is one leg (a training route comes as lattice steps). A point within `tolerance` of the straight line
    between the last corner and the next point is dropped; so are repeats."""
    points = []
    for p in route:
        if not points or math.hypot(p[0] - points[-1][0], p[1] - points[-1][1]) > 1e-6:
            points.append(tuple(p))
    if len(points) < 3:
        return points
    corners, last = [points[0]], 0  # last: the index of the last corner
    for i in range(1, len(points) - 1):
        a, b = points[last], points[i + 1]
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        # Every point after the last corner up to this one must lie near the segment a -> b (near the
        # line, and between its ends: a route that turns back is not straight).
        straight = length > 0 and all(
            abs((b[0] - a[0]) * (a[1] - q[1]) - (a[0] - q[0]) * (b[1] - a[1])) / length <= tolerance and
            -tolerance <= ((q[0] - a[0]) * (b[0] - a[0]) + (q[1] - a[1]) * (b[1] - a[1])) / length <= length + tolerance
            for q in points[last + 1:i + 1])
        if not straight:
            corners.append(points[i])
            last = i
    corners.append(points[-1])
    return corners


def place_by_jambs(plus, minus, half_width=0.45, side=1.0):
    """Where the robot stands in the door frame (x along the doorway, y into the room) from the ranges
    (from its centre) of the jambs' edges at (+half_width, 0) and (-half_width, 0): each is
    sqrt((half_width -+ x)^2 + y^2), so x = (minus^2 - plus^2) / (4 half_width); y takes the sign of
    `side` (inside the room: +1, in the corridor: -1). The robot's heading does not enter. None when a
    range is not finite, or they fit no place in front of a doorway that wide."""
    if not (math.isfinite(plus) and math.isfinite(minus)) or half_width <= 0:
        return None
    x = (minus * minus - plus * plus) / (4 * half_width)
    depth2 = plus * plus - (half_width - x) ** 2
    if abs(x) >= half_width or depth2 <= 0:
        return None
    return x, math.copysign(math.sqrt(depth2), side)


def frame_correction(believed, true):
    """The rigid motion (x, y, yaw) that takes the places where the robot truly stood (in the door frame,
    from the jambs) to where the door frame put it, least squares over two or more fixes, so that the
    frame's heading is corrected as well as its position. believed, true: lists of (x, y), the same length
    (>= 2, not all at one place). The new door frame is compose(door, correction)."""
    n = len(true)
    mb = [sum(p[i] for p in believed) / n for i in (0, 1)]
    mt = [sum(p[i] for p in true) / n for i in (0, 1)]
    # The rotation that best turns the true places about their mean onto the believed ones (2-D Kabsch).
    cross = sum((t[0] - mt[0]) * (b[1] - mb[1]) - (t[1] - mt[1]) * (b[0] - mb[0]) for b, t in zip(believed, true))
    dot = sum((t[0] - mt[0]) * (b[0] - mb[0]) + (t[1] - mt[1]) * (b[1] - mb[1]) for b, t in zip(believed, true))
    yaw = math.atan2(cross, dot)
    c, s = math.cos(yaw), math.sin(yaw)
    return mb[0] - (c * mt[0] - s * mt[1]), mb[1] - (s * mt[0] + c * mt[1]), yaw


def fit_residual(believed, true, correction):
    """The largest distance between a believed place and the true one moved by `correction`: how far the
    fixes disagree with one rigid frame (a misheard jamb, or odometry that slipped between them)."""
    return max(math.dist(point_in(correction, *t), b) for b, t in zip(believed, true))


class DoorwayFixes:
    """The jamb fixes taken at one doorway: where odometry had the robot, and where the jambs put it in the
    door's frame; `door` is the door frame (in odometry) they were taken against, `way` entering or
    leaving."""

    def __init__(self, door, way):
        self.door, self.way = door, way
        self.odometry, self.true = [], []

    def add(self, odometry, true):
        self.odometry.append(tuple(odometry))
        self.true.append(tuple(true))

    def believed(self):
        """Where the door frame `door` puts the robot at each fix."""
        return [local_point(self.door, x, y) for x, y in self.odometry]


class PassOffset:
    """How far the robot is right of a doorway's middle as it passes it (m, as it faces): by the jambs
    while the sonars either side of ahead hear both, by the door frame elsewhere, moved by how far the
    frame was off the jambs while they were heard (the median over the last `keep` updates, 0.2 m of a
    pass at 20 Hz and 0.2 m/s; at most `limit`). A door frame taken from the corridor's openings alone is
    0.1 m or more off across: steering back onto it once the jambs pass out of the beams can run the robot
    into a jamb."""

    def __init__(self, keep=20, limit=0.2):
        self.frame_errors = deque(maxlen=keep)
        self.limit = limit

    def update(self, by_frame, by_jambs=None):
        """The offset now, from the frame's `by_frame` and the jambs' `by_jambs` (None: not both heard)."""
        if by_jambs is not None:
            self.frame_errors.append(by_jambs - by_frame)
            return by_jambs
        if len(self.frame_errors) < 3:  # a reading or two may be a misheard jamb
            return by_frame
        error = statistics.median(self.frame_errors)
        return by_frame + max(-self.limit, min(self.limit, error))


def within_route(a, b, route, tolerance, step=0.1):
    """Whether the straight drive from a to b stays within `tolerance` of the polyline `route` (a list of
    (x, y)) all along: a short cut across what the route drove round (a row of tables) does not."""
    segments = list(zip(route, route[1:])) or [(route[0], route[0])]
    n = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / step)))
    for k in range(n + 1):
        p = (a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n)
        if min(segment_distance(p, s, e) for s, e in segments) > tolerance:
            return False
    return True


def rejoin_point(here, route, start, tolerance, step=0.25):
    """After a leg cut short, where to get back onto the route (a list of (x, y)): the first point of
    its stretch from route[start] towards route[start + 1], every `step` from route[start] on, that a
    straight drive from `here` reaches keeping within `tolerance` of the route (within_route), and not
    where the robot already stands; None when there is none."""
    a, b = route[start], route[start + 1]
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    for k in range(int(length // step) + 1):
        t = k * step / length if length > 0 else 0.0
        p = (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
        if math.hypot(p[0] - here[0], p[1] - here[1]) > 0.1 and within_route(here, p, route, tolerance):
            return p
    return None


class WallFix:
    """Keeps a room's door frame on the room's walls while its legs run along them. Rooms are built square
    to their doors: the door's own wall is the door frame's x axis (y = 0), and the other walls (and the
    edges of furniture standing square to them) run along x or y. On a leg along either axis the sonars
    square to it, left and right, hear such a wall as a straight line of echoes; the echoes of the last
    `window` metres, fitted with a line, say how turned the frame is where the robot drives, and the door's
    wall also how far off across it: odometry drifts a degree or two over a 10 m leg (enough to bring the
    robot a quarter of a metre towards furniture its route passes 0.55 m off), and a room loop's turns add
    a degree each (the wheel base is known to 1 %). A stretch
    whose fit is not straight within `max_residual` (with the echoes farther than 0.1 m from a first fit
    left out: a gap between benches, a long multipath echo), shorter than `min_span`, or turned more than
    `max_yaw`, is no wall; only echoes within `max_offset` of where the frame has the door's wall count for
    it (the doorway, furniture by the wall). A turn is taken only when it stands out of the echoes' noise
    (twice the slope's standard error: 1 cm of noise over 2 m would turn the frame to and fro by half a
    degree). Echoes are kept in odometry, so a corrected frame refits them unchanged; a turn off the axis
    starts new stretches. A wall heard on a stretch is remembered where the frame had it when the stretch
    ended; heard again on a later stretch (within `max_shift` of there) it fixes the robot's place across
    it as well, as the door's wall does (a loop's way back along a wall it drove up 20 m before). square=False:
    the door's wall only."""

    def __init__(self, window=3.0, min_span=1.5, min_points=12, max_offset=0.5, max_residual=0.04,
                 max_yaw=math.radians(4.0), max_heading=math.radians(8.0), reach=2.5, half_door=0.45, square=True,
                 max_shift=0.4):
        self.window, self.min_span, self.min_points = window, min_span, min_points
        self.max_offset, self.max_residual, self.max_yaw = max_offset, max_residual, max_yaw
        self.max_heading, self.reach, self.half_door, self.square = max_heading, reach, half_door, square
        self.max_shift = max_shift
        self.stretches = {}  # normal (the wall's side: 0 +x, 1 +y, 2 -x, 3 -y of the frame) -> echoes in odometry
        self.axis = None     # the frame's axis the robot heads along on these stretches: 0 x, 1 y
        # Walls heard, by normal: their place across (v below: y for walls along x, -x for walls along y).
        self.walls = {3: [0.0]}  # the door's own
        self.heard = {}  # normal -> where this stretch has a wall not remembered yet

    def wall_bearings(self, frame, pose):
        """The bearings (rad, counter-clockwise from ahead) square to the robot's heading, left and right,
        when it heads along one of the frame's axes within max_heading (only towards the door's wall
        without `square`); [] otherwise."""
        off = wrap(pose[2] - frame[2])
        quarter = round(off / (math.pi / 2))
        if abs(wrap(off - quarter * math.pi / 2)) >= self.max_heading:
            return []
        bearings = [math.pi / 2, -math.pi / 2]
        return [b for b in bearings if self.square or self._normal(quarter, b) == 3]

    @staticmethod
    def _normal(quarter, bearing):
        """The frame's direction (0 +x, 1 +y, 2 -x, 3 -y) of the sonar at `bearing` when heading `quarter`."""
        return (quarter + (1 if bearing > 0 else -1)) % 4

    def add(self, frame, pose, bearing, distance):
        """The echo `distance` (from the robot's centre) of the sonar at `bearing` (one of wall_bearings;
        None: the robot is off the axes, the stretches end), the robot at `pose` (odometry), the door
        frame `frame`. The beam (30 degrees wide) hears a wall within 15 degrees of square to it at the
        foot of the perpendicular."""
        if bearing is None or bearing not in self.wall_bearings(frame, pose):
            self._end_stretches(None)
            return
        quarter = round(wrap(pose[2] - frame[2]) / (math.pi / 2))
        if quarter % 2 != self.axis:
            self._end_stretches(quarter % 2)
        if not (math.isfinite(distance) and 0 < distance <= self.reach):
            return
        normal = self._normal(quarter, bearing)
        x, y = local_point(frame, pose[0], pose[1])
        dx, dy = ((1, 0), (0, 1), (-1, 0), (0, -1))[normal]
        wx, wy = x + distance * dx, y + distance * dy
        if normal == 3:
            # Beside the doorway the beam's near edge reaches a jamb's corner or through the gap.
            if abs(x) < self.half_door + distance * math.tan(math.radians(15)) + 0.1:
                return
            if abs(wy) > self.max_offset:
                return
        points = self.stretches.setdefault(normal, [])
        points.append(point_in(frame, wx, wy))
        latest = points[-1]
        points[:] = [p for p in points if math.dist(p, latest) <= self.window]

    def _end_stretches(self, axis):
        for normal, v in self.heard.items():
            self.walls.setdefault(normal, []).append(v)
        self.stretches, self.axis, self.heard = {}, axis, {}

    def _remembered(self, normal, v):
        """The place of the wall remembered on that side nearest v, if one is within max_shift (the door's
        wall: within max_offset)."""
        near = min(self.walls.get(normal, []), key=lambda w: abs(w - v), default=None)
        limit = self.max_offset if normal == 3 else self.max_shift
        return near if near is not None and abs(near - v) <= limit else None

    def _fit(self, frame, normal, pose):
        """The line fitted to one stretch, along the axis, as (offset across it where the robot is, slope),
        or None when it is no wall."""
        points = self.stretches.get(normal, [])
        if len(points) < self.min_points:
            return None
        along = normal % 2 == 1  # a wall at +-y runs along x
        xr, yr = local_point(frame, pose[0], pose[1])
        local = [local_point(frame, *p) for p in points]
        if normal == 3:
            local = [p for p in local if abs(p[1]) <= self.max_offset]
        # (u along the wall from the robot, v across it), turned so that the wall runs along u.
        uv = [(p[0] - xr, p[1]) if along else (p[1] - yr, -p[0]) for p in local]
        for attempt in range(2):  # fit, leave out what lies off it, fit again
            if len(uv) < self.min_points or max(u for u, _ in uv) - min(u for u, _ in uv) < self.min_span:
                return None
            n = len(uv)
            mu, mv = sum(u for u, _ in uv) / n, sum(v for _, v in uv) / n
            suu = sum((u - mu) ** 2 for u, _ in uv)
            slope = sum((u - mu) * (v - mv) for u, v in uv) / suu
            at_robot = mv - slope * mu
            line = [(u, v) for u, v in uv if abs(v - at_robot - slope * u) <= 0.1]
            if len(line) == len(uv) or attempt:
                break
            uv = line
        residual = math.sqrt(sum((v - at_robot - slope * u) ** 2 for u, v in uv) / n)
        if residual > self.max_residual or abs(math.atan(slope)) > self.max_yaw:
            return None
        if normal == 3 and abs(at_robot) > self.max_offset:
            return None
        if abs(slope) < 2.0 * residual / math.sqrt(suu * (n - 2) / n):
            slope = 0.0
        return at_robot, slope

    def correction(self, frame, pose):
        """The rigid motion T (the corrected frame is compose(frame, T)) that turns the frame, about the
        robot, to run along the walls of the stretches and, where one of them is a wall remembered (the
        door's own first), moves it across to put that wall back where it was; None while no stretch makes
        a wall. A wall not remembered gives the turn alone (the nearer of two), and is remembered when its
        stretch ends."""
        fits = {k: self._fit(frame, k, pose) for k in self.stretches}
        fits = {k: f for k, f in fits.items() if f is not None}
        if not fits:
            return None
        xr, yr = local_point(frame, pose[0], pose[1])
        robot_v = {k: yr if k % 2 else -xr for k in fits}  # the robot's v, across the walls of that side
        known = {k: self._remembered(k, f[0]) for k, f in fits.items()}
        for k in fits:
            if known[k] is None and k != 3:
                self.heard[k] = fits[k][0]
        with_place = [k for k in fits if known[k] is not None]
        if with_place:
            k = 3 if 3 in with_place else min(with_place, key=lambda j: abs(fits[j][0] - robot_v[j]))
        else:
            k = min(fits, key=lambda j: abs(fits[j][0] - robot_v[j]))
        at_robot, slope = fits[k]
        yaw = math.atan(slope)
        c, s = math.cos(yaw), math.sin(yaw)
        # In the corrected frame the robot stands as far from the wall as the fitted line says, from where
        # the wall was remembered (along it, where it stood); T takes that place to where the frame has it.
        v = robot_v[k] if known[k] is None else known[k] + (robot_v[k] - at_robot) * c
        x2, y2 = (xr, v) if k % 2 else (-v, yr)
        return xr - (c * x2 - s * y2), yr - (s * x2 + c * y2), yaw
