"""What the IR detectors saw below the sonar plane (tables), remembered while a room is mapped, so that a
leg is not started through it: a table top is invisible to the sonar, and within 0.1 m of an IR
detector it is invisible to that detector too (its minimum range), so a robot stopped beside a table and
turning towards the next waypoint can drive into it without any sensor seeing it.

A detection says that something lies somewhere along the beam's reach, not where; a reading without one
says the whole reach is free. So a fine grid counts per cell the detections whose reach covered it and
the clear readings that did: a cell is taken for an obstacle when detections covered it and no clear
reading ever did (nor the robot's footprint). Approaching a table, the beam's reach in front of it was
seen clear before the table came into reach; the table's own cells never are. Beside a table, closer
than the detectors' reach starts, the cells between footprint and table stay unknown: they count as
obstacle, which is why a leg's clearance is less than the footprint's radius."""

import math

from locale_delivery.geometry import segment_distance


class LowObstacles:
    """A sparse grid (cells of `cell` m, in one fixed frame: odometry) of IR detections and clear readings."""

    def __init__(self, cell=0.05, min_detections=2):
        self.cell = cell
        self.min_detections = min_detections
        self.cells = {}  # (i, j) -> [detections, clear readings]

    def clear(self):
        self.cells = {}

    def add(self, pose, bearing, near, far, detected):
        """One reading of a detector looking along `bearing` (rad, counter-clockwise from ahead) of the robot
        at pose (x, y, yaw), that sees from `near` to `far` m from the robot's centre."""
        a = pose[2] + bearing
        c, s = math.cos(a), math.sin(a)
        steps = max(1, int(math.ceil((far - near) / (self.cell / 2))))
        seen = set()
        for k in range(steps + 1):
            r = near + (far - near) * k / steps
            seen.add((int(math.floor((pose[0] + r * c) / self.cell)), int(math.floor((pose[1] + r * s) / self.cell))))
        for key in seen:
            counts = self.cells.setdefault(key, [0, 0])
            counts[0 if detected else 1] += 1

    def add_footprint(self, pose, radius):
        """The robot stands at pose: its footprint is free (the IR detectors' reach starts beyond it)."""
        x, y = pose[0], pose[1]
        n = int(math.ceil(radius / self.cell))
        i0, j0 = int(math.floor(x / self.cell)), int(math.floor(y / self.cell))
        for i in range(i0 - n, i0 + n + 1):
            for j in range(j0 - n, j0 + n + 1):
                if math.hypot((i + 0.5) * self.cell - x, (j + 0.5) * self.cell - y) <= radius:
                    self.cells.setdefault((i, j), [0, 0])[1] += 1

    @property
    def points(self):
        """The centres of the cells taken for obstacles."""
        return [((i + 0.5) * self.cell, (j + 0.5) * self.cell) for (i, j), (hits, clears) in self.cells.items()
                if hits >= self.min_detections and clears == 0]

    def blocking(self, a, b, clearance, reach=math.inf):
        """The obstacle point nearest the straight drive from a to b, within its first `reach` metres, when
        it lies within `clearance` of it, else None. Points behind a (on the side away from b) do not
        block: the robot is already beside them and drives away. (Farther along a leg than the IR ahead
        sees, what is there is seen on the way; near its start it may be too close to see.)"""
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = math.hypot(dx, dy)
        if length > reach:
            b = (a[0] + dx * reach / length, a[1] + dy * reach / length)
        nearest, best = None, clearance
        for p in self.points:
            if (p[0] - a[0]) * dx + (p[1] - a[1]) * dy <= 0:
                continue  # behind or level with the start
            d = segment_distance(p, a, b)
            if d < best:
                nearest, best = p, d
        return nearest
