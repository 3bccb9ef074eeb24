"""Reading a straight corridor with the sonar ring: where the corridor's axis runs (in odometry), how far
the robot is off its centre line, and the doorways it passes.

The robot knows no map: odometry drifts (a few degrees of heading over 20 m), so the axis is re-estimated
from the walls as the robot goes, and a doorway is where the side sonar's echo goes long for a stretch
and comes back. The sonar cone (30 degrees) makes a 0.9 m doorway look about 0.4 m wide from the
corridor's centre line, symmetrically, so the midpoint of the long echoes is the doorway's midpoint."""

import math
from collections import deque

from locale_delivery.geometry import wrap
from locale_delivery.legs import Aborted


class CorridorTracker:
    """The corridor axis (a heading in odometry) and the robot's offset from the centre line.

    update() takes the robot's odometry pose and the distances from its centre to the left and right
    walls (None where there is no wall: a doorway, no echo). The axis comes from pairs of poses some
    metres apart: the robot moved `ds` in direction `psi` while its offset from the centre changed by
    `de`, so the axis runs at psi - asin(de / ds)."""

    def __init__(self, heading, half_width=1.2, window=1.5, gain=0.3):
        self.axis = heading          # rad in odometry: the direction of travel along the corridor
        self.half_width = half_width  # m, learned from both walls
        self.window = window          # m of travel between the two poses of an axis estimate
        self.gain = gain              # weight of each new axis estimate
        self.offset = None            # m left of the centre line (None: no wall seen)
        self._history = deque()       # (x, y, offset) where the offset was measured

    def restart(self):
        """After a manoeuvre off the centre line: the next axis estimate starts afresh."""
        self._history.clear()
        self.offset = None

    def reverse(self):
        """The robot turned round: the axis points the other way, left and right swap."""
        self.axis = wrap(self.axis + math.pi)
        if self.offset is not None:
            self.offset = -self.offset
        self._history = deque((x, y, -e) for x, y, e in self._history)

    def update(self, pose, left, right):
        x, y, yaw = pose
        heading_error = wrap(yaw - self.axis)
        cos_error = math.cos(heading_error)
        # Perpendicular distances to the walls (the beams are square to the robot, not to the walls).
        left_d = left * cos_error if left is not None else None
        right_d = right * cos_error if right is not None else None
        if left_d is not None and right_d is not None and abs(left_d + right_d - 2 * self.half_width) < 0.6:
            self.half_width += 0.05 * ((left_d + right_d) / 2 - self.half_width)
            self.offset = (right_d - left_d) / 2
        elif left_d is not None and abs(left_d - self.half_width) < 0.8:
            self.offset = self.half_width - left_d
        elif right_d is not None and abs(right_d - self.half_width) < 0.8:
            self.offset = right_d - self.half_width
        else:
            self.offset = None
            return None
        self._history.append((x, y, self.offset))
        while len(self._history) > 2:
            x0, y0, _ = self._history[1]
            if math.hypot(x - x0, y - y0) < self.window:
                break
            self._history.popleft()
        x0, y0, e0 = self._history[0]
        ds = math.hypot(x - x0, y - y0)
        if ds >= self.window:
            psi = math.atan2(y - y0, x - x0)
            if abs(wrap(psi - self.axis)) < 0.5:  # moving along the axis, not turned round
                estimate = psi - math.asin(max(-1.0, min(1.0, (self.offset - e0) / ds)))
                self.axis = wrap(self.axis + self.gain * wrap(estimate - self.axis))
            self._history.popleft()
        return self.offset


class Opening:
    """A doorway passed on one side: the odometry positions of its first and last long echo."""

    def __init__(self, side, first, last, wall_distance):
        self.side = side                    # +1 left of the direction of travel, -1 right
        self.first, self.last = first, last  # (x, y) in odometry
        self.wall_distance = wall_distance  # m from the robot's centre to the wall beside it

    @property
    def centre(self):
        """The robot's position, on its path, abreast of the doorway's midpoint."""
        return ((self.first[0] + self.last[0]) / 2, (self.first[1] + self.last[1]) / 2)

    @property
    def width(self):
        return math.hypot(self.last[0] - self.first[0], self.last[1] - self.first[1])


class OpeningDetector:
    """One side's doorways from that side's perpendicular sonar: at least `min_long` long echoes in a
    row (farther than the wall by `depth_margin`), ended by `min_short` echoes back at the wall."""

    def __init__(self, side, depth_margin=0.9, min_long=3, min_short=2):
        self.side = side
        self.depth_margin = depth_margin
        self.min_long, self.min_short = min_long, min_short
        self._long = []       # positions of the long echoes of the current stretch
        self._short = 0
        self._wall = deque(maxlen=10)

    def reset(self):
        self._long, self._short = [], 0

    def update(self, position, distance, wall_expected):
        """distance: from the robot centre along the side beam (inf without an echo). Returns an Opening
        when one has just ended, else None."""
        if distance > wall_expected + self.depth_margin:
            if not self._wall:  # a stretch counts only from a wall seen before it
                return None
            self._long.append(position)
            self._short = 0
            return None
        if abs(distance - wall_expected) < 0.4:
            self._wall.append(distance)
        if not self._long:
            return None
        self._short += 1
        if self._short < self.min_short:
            return None
        found = None
        if len(self._long) >= self.min_long:
            wall = sorted(self._wall)[len(self._wall) // 2] if self._wall else wall_expected
            found = Opening(self.side, self._long[0], self._long[-1], wall)
        self.reset()
        return found

    @property
    def open_now(self):
        return len(self._long) > 0


def fresh_detectors():
    """A doorway detector per side (1: left, -1: right), to start again after a turn or a stop."""
    return {1: OpeningDetector(1), -1: OpeningDetector(-1)}


# m: an echo this close ahead is the corridor's end (the robot turns round or stops there).
CORRIDOR_END = 1.2


def follow_corridor(robot, tracker, detectors, until, turn_round=True):
    """Along the corridor's centre line until until(pose, opening) is true; openings are reported as they
    end. At the end of the corridor it turns round (turn_round), or stops there and returns None. `robot`
    is a locale_delivery.motion.Robot."""
    sensors = robot.sensors
    left_sonar, right_sonar = sensors.side_sonars()
    last = {}
    while True:
        pose = robot.pose()
        opening = None
        sides = {}
        for k, side in ((left_sonar, 1), (right_sonar, -1)):
            d, stamp = sensors.centre_distance(k)
            if stamp is None or last.get(k) == stamp:
                continue
            last[k] = stamp
            sides[side] = d
            found = detectors[side].update((pose[0], pose[1]), d, tracker.half_width + (tracker.offset or 0.0) * -side)
            if found is not None:
                robot.debug("doorway on the %s: abreast at (%.3f, %.3f), %.2f m of long echoes, wall %.2f m",
                            "left" if side > 0 else "right", found.centre[0], found.centre[1], found.width,
                            found.wall_distance)
            opening = opening or found
        if sides:
            near = lambda d: d if d < tracker.half_width + 0.6 else None
            left, right = sides.get(1), sides.get(-1)
            if left is None or right is None:  # one fired this step: take the other's last
                left = left if left is not None else sensors.centre_distance(left_sonar)[0]
                right = right if right is not None else sensors.centre_distance(right_sonar)[0]
            tracker.update(pose, near(left), near(right))
        if until(pose, opening):
            robot.command(0.0, 0.0)
            return opening
        if sensors.front_clearance() < CORRIDOR_END:
            robot.stop()
            if not turn_round:
                return None
            turn_round_in(robot, tracker, detectors)
            continue
        if sensors.bumped():
            robot.stop()
            raise Aborted("bumper contact in the corridor")
        offset = tracker.offset or 0.0
        heading = wrap(tracker.axis - pose[2])
        w = max(-robot.p.turn_rate, min(robot.p.turn_rate, 1.5 * heading - 0.8 * offset))
        robot.command(robot.p.speed if abs(heading) < 0.4 else 0.0, w)
        robot.step()


def turn_round_in(robot, tracker, detectors):
    """Turns round on the corridor's axis: the tracker and the doorway detectors start afresh."""
    tracker.reverse()
    robot.turn_to(tracker.axis)
    tracker.restart()
    detectors.update(fresh_detectors())
