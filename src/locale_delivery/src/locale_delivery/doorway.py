"""Doorway behaviours: passing through a doorway centred by the echoes of its jambs, and fixing where the
robot stands by those echoes (a door frame perceived from the corridor is a decimetre or so off, odometry
drifts on a room's loop: enough to touch a jamb of a 0.9 m doorway, which leaves the 0.6 m robot 0.15 m
either side). They take the robot (locale_delivery.motion.Robot) and its parameters; no ROS here."""

import math
from collections import deque

from locale_delivery.geometry import compose, local_point, wrap
from locale_delivery.legs import Aborted
from locale_delivery.room import DoorwayFixes, PassOffset, fit_residual, frame_correction, place_by_jambs

# m across per m of jamb range difference: a jamb's range changes ~0.55 m per m across.
JAMB_RANGE_PER_OFFSET = 1.1
# m: a jamb fix farther than this from where the door frame puts the robot is a misheard jamb.
MAX_FIX_SHIFT = 0.6


def pass_doorway(robot, door, y_from, y_to):
    """Through the doorway along the door frame's y axis, from y_from to y_to (either way), slowly,
    steering to the middle of the opening: by the sonars 30 and 45 degrees either side of ahead where
    both hear a jamb (each is nearer on the side the robot is off to), by the door's frame elsewhere,
    moved by how far it was off the jambs while they were heard (PassOffset)."""
    robot.drive_to(door, 0.0, y_from, careful=False)
    sign = 1.0 if y_to > y_from else -1.0
    heading = wrap(door[2] + sign * math.pi / 2)
    robot.turn_to(heading)
    sensors = robot.sensors
    left_beams, right_beams = sensors.jamb_beams()
    recent = {k: deque(maxlen=3) for k in left_beams + right_beams}  # echoes: the nearest of the last few
    last = {}
    offset = PassOffset()
    trace = []  # every 0.1 m: (depth, offset by the frame, offset by the jambs or None)
    shown = lambda: " ".join("%.1f:%+.2f/%s" % (y, x, "-" if j is None else "%+.2f" % j) for y, x, j in trace)
    while True:
        px, py, yaw = robot.pose()
        lx, ly = local_point(door, px, py)
        if (y_to - ly) * sign < 0.05:
            break
        bumped = sensors.bumped()
        if bumped:
            robot.stop()
            robot.info("doorway pass, depth: frame offset / jambs' offset: %s", shown())
            raise Aborted("bumper contact (%s) in the doorway at (%.2f, %.2f) of its frame, heading %.0f deg "
                          "off it" % (bumped, lx, ly, math.degrees(wrap(yaw - heading))))
        for k in recent:
            d, stamp = sensors.centre_distance(k)
            if stamp is not None and stamp != last.get(k):
                last[k] = stamp
                recent[k].append(d)
        near = lambda beams: min(min(recent[k], default=math.inf) for k in beams)
        left, right = near(left_beams), near(right_beams)
        heard = left < 1.0 and right < 1.0
        # m the robot is right of the middle, as it faces
        off_right = offset.update(lx * sign, (left - right) / JAMB_RANGE_PER_OFFSET if heard else None)
        if not trace or abs(ly - trace[-1][0]) >= 0.1:
            trace.append((ly, lx, off_right if heard else None))
        target = heading + max(-0.3, min(0.3, 1.5 * off_right))
        error = wrap(target - yaw)
        robot.command(0.2 * max(0.0, 1.0 - abs(error) / 0.6), max(-0.6, min(0.6, 2.0 * error)))
        robot.step()
    robot.command(0.0, 0.0)
    robot.debug("doorway pass, depth: frame offset / jambs' offset: %s", shown())


def jamb_fix(robot, door, way):
    """Where the robot stands by the echoes of the doorway's jambs' edges, standing still (in front of the
    doorway or beyond it, facing either way: each jamb's echo is taken from the sonars facing where the
    door frame puts it). Returns (where odometry has the robot, where the jambs put it in the door's
    frame), or None when the jambs are not heard plainly."""
    ranges = robot.sonar_ranges(robot.p.settle)
    px, py, yaw = robot.pose()
    here = local_point(door, px, py)
    heading = wrap(yaw - door[2])
    half = robot.p.door_width / 2
    beams = [robot.sensors.beams_towards(wrap(math.atan2(-here[1], jamb - here[0]) - heading))
             for jamb in (half, -half)]
    plus, minus = (min((ranges[k] for k in b), default=math.inf) for b in beams)
    place = place_by_jambs(plus, minus, half, side=here[1])
    if place is None or math.dist(place, here) > MAX_FIX_SHIFT:
        robot.info("%s: the jambs' echoes (%.2f m at +x, %.2f m at -x) fit no place near (%.2f, %.2f)", way, plus,
                   minus, here[0], here[1])
        return None
    robot.info("%s: %s the doorway at (%.2f, %.2f) by the jambs, (%.2f, %.2f) by the door frame", way,
               "in front of" if (here[1] > 0) != (way == "entering") else "beyond", place[0], place[1], here[0],
               here[1])
    return (px, py), place


def recentre_on_doorway(robot, door, inward):
    """Standing in front of the doorway (inside the room facing out, or in the corridor facing in when
    `inward`), the jambs' echoes (jamb_fix) tell where the robot stands to a centimetre or two. It takes a
    fix at each of fix_depths (1.1 m and 0.6 m in front) and the frame is turned as well as moved to agree
    with them: a room's loop turns the odometry by up to 10 degrees, and the passes' steering by the jambs
    makes up only half of it. Fixes half a metre apart tell the heading only to a few degrees (2 cm across
    is 2.5 degrees): enough for the pass; fix_beyond_doorway then fits it across the doorway. Returns the
    door frame to pass by (the old one when the jambs are not heard plainly) and the fixes taken."""
    p = robot.p
    side = -1.0 if inward else 1.0  # the door frame's y of the side the robot stands on
    facing = door[2] + (math.pi / 2 if inward else -math.pi / 2)
    way = "entering" if inward else "leaving"
    fixes = DoorwayFixes(door, way)
    for depth in p.fix_depths:
        if not robot.drive_to(door, 0.0, side * depth, careful=depth > 1.0):
            continue  # something in the way of the farther place: the near one alone
        robot.turn_to(facing)
        fix = jamb_fix(robot, door, way)
        if fix is not None:
            fixes.add(*fix)
    if not fixes.true:
        robot.info("%s: the door frame stays", way)
        return door, fixes
    believed, true = fixes.believed(), fixes.true
    correction = (believed[-1][0] - true[-1][0], believed[-1][1] - true[-1][1], 0.0)
    if len(true) >= 2:
        turned = frame_correction(believed, true)
        # The fixes must agree with odometry on how far the robot moved between them (it is good to a
        # percent over half a metre): a jamb misheard in one of them moves that fix, not the robot.
        stretch = math.dist(true[0], true[-1]) - math.dist(believed[0], believed[-1])
        if abs(turned[2]) < math.radians(p.max_heading_fix) and abs(stretch) < 0.1:
            correction = turned
        else:
            robot.info("%s: the fixes say the frame is %.0f deg off and %.2f m longer between them than odometry: "
                       "a jamb misheard, its position alone moves", way, math.degrees(turned[2]), stretch)
    robot.info("%s: the door frame moves (%.2f, %.2f) m and turns %.1f deg to agree", way, correction[0],
               correction[1], math.degrees(correction[2]))
    return compose(door, correction), fixes


def fix_beyond_doorway(robot, door, fixes):
    """Through the doorway, the robot stands still once more and the jambs, now behind it, fix where it is
    (the rear sonars hear them: no turn, so odometry hardly drifts between the fixes); with the fixes in
    front, 1.8 m or more apart, the door frame's heading is fitted to a degree or so (on a room's route 5
    degrees puts a leg 0.3 m off at 3.5 m). Returns the door frame refitted on all the fixes, or `door`
    (the one fitted in front) when the jambs are not heard plainly or the fixes fit no rigid frame within
    fix_tolerance (a misheard jamb)."""
    p = robot.p
    fix = jamb_fix(robot, door, fixes.way)
    if fix is None or not fixes.true:
        return door
    fixes.add(*fix)
    believed, true = fixes.believed(), fixes.true
    correction = frame_correction(believed, true)
    residual = fit_residual(believed, true, correction)
    if abs(correction[2]) >= math.radians(p.max_heading_fix) or residual > p.fix_tolerance:
        robot.info("%s: the fixes across the doorway fit no frame (%.0f deg off, %.2f m apart from it): the door "
                   "frame fitted in front stays", fixes.way, math.degrees(correction[2]), residual)
        return door
    refitted = compose(fixes.door, correction)
    robot.info("%s: across the doorway the door frame is %.1f deg off the frame it believed (%.1f deg off the one "
               "fitted in front), fixes within %.3f m", fixes.way, math.degrees(correction[2]),
               math.degrees(wrap(refitted[2] - door[2])), residual)
    return refitted
