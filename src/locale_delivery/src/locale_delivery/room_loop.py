"""Mapping a room from its entry: a loop of straight legs through the room and back (the route its training
run drove, else one planned from a sonar scan at the entry), or left-hand wall following where furniture
stands right in front of the door. They take the robot (locale_delivery.motion.Robot); no ROS here.

The loop keeps the door frame on the room's walls as it goes (WallFix) and turns it as odometry's heading
drifts (HeadingDrift); it remembers what the IR detectors see below the sonar plane (LowObstacles) and
leaves out a leg that would start through it, and after a leg cut short it keeps to the route."""

import math

from locale_delivery.geometry import compose, local_point, point_in, segment_distance, turned_about, wrap
from locale_delivery.legs import LOW_ASIDE_RULES, Aborted
from locale_delivery.low_obstacles import LowObstacles
from locale_delivery.room import WallFix, loop_points, rejoin_point, route_corners, within_route

ENTRY = (0.0, 0.75)  # where a room's loop starts and ends, in the door frame
LOOP_SPEED = 0.3     # m/s of the careful room legs
# m: a last leg cut this close to the entry got there (an IR 45 degrees aside on a jamb).
AT_ENTRY = 0.15
# m: from farther than this the last stretch to the entry is not driven blind (facing the door's wall the
# sonar ahead ends a careful leg 0.1 m short of the entry).
BLIND_TO_ENTRY = 0.5
# m of the first stretch of a leg that must keep low_clearance of what the IR saw below the sonar plane.
LOW_REACH = 0.5


class RoomLoop:
    """One loop through `corners` (door frame) and back to the entry, careful and slow. run() returns the
    door frame as corrected on the way; `deepest` is the time (s) the robot was farthest from the entry."""

    def __init__(self, robot, door, corners, drift):
        self.robot, self.p, self.sensors = robot, robot.p, robot.sensors
        self.door = door
        self.corners = list(corners)
        self.route = [ENTRY] + self.corners + [ENTRY]
        self.drift = drift
        self.entry = point_in(door, *ENTRY)
        self.end = robot.now() + self.p.room_time
        self.trail = [robot.pose()[:2]]
        self.farthest, self.deepest = 0.0, robot.now()
        self.low = LowObstacles()
        self.footprint_at = None  # where the footprint was last marked free
        self.walls, self.heard = WallFix(square=self.p.square_fix), {}  # sonar -> stamp of its last echo fed
        mounts = self.sensors.mounts
        # The sonar square to the heading either side (WallFix.wall_bearings).
        self.square_sonar = {b: min(mounts, key=lambda j: abs(wrap(mounts[j][2] - b))) for b in (math.pi / 2, -math.pi / 2)}
        self.last_pose = robot.pose()
        self.on_route = True  # the last leg got to its corner: the next leg is one the route drove

    # ---- what happens at every step -------------------------------------------------------------------------
    def predict_drift(self, pose):
        """Odometry's heading drift of the step since the last, as learned: the frame turns about the robot."""
        turn = self.drift.moved(math.hypot(pose[0] - self.last_pose[0], pose[1] - self.last_pose[1]),
                                wrap(pose[2] - self.last_pose[2]))
        self.last_pose = pose
        if turn:
            self.door = turned_about(self.door, pose[0], pose[1], turn)

    def keep_on_walls(self, pose):
        bearings = self.walls.wall_bearings(self.door, pose)
        if not bearings:
            self.walls.add(self.door, pose, None, math.inf)  # off the frame's axes: new stretches
            return
        for bearing in bearings:
            k = self.square_sonar[bearing]
            distance, stamp = self.sensors.centre_distance(k)
            if stamp is not None and stamp != self.heard.get(k):
                self.heard[k] = stamp
                self.walls.add(self.door, pose, bearing, distance)
        fix = self.walls.correction(self.door, pose)
        if fix is None:
            return
        corrected = compose(self.door, fix)
        before, after = local_point(self.door, *pose[:2]), local_point(corrected, *pose[:2])
        if math.dist(after, before) > 0.02 or abs(fix[2]) > math.radians(0.3):
            self.robot.info("the room's walls: the robot is at (%.2f, %.2f) of the door frame, not (%.2f, %.2f), and "
                            "the frame turns %.1f deg", after[0], after[1], before[0], before[1], math.degrees(fix[2]))
            self.door = corrected
            if fix[2] and self.p.learn_drift:
                self.drift.fixed(fix[2])
                self.robot.info("odometry's heading drift as learned: %.2f deg a metre, %.1f %% of each turn",
                                math.degrees(self.drift.per_metre), 100 * self.drift.per_radian)

    def note(self, pose):
        if self.p.wall_fix:
            if self.p.learn_drift:
                self.predict_drift(pose)
            self.keep_on_walls(pose)
        if math.hypot(pose[0] - self.trail[-1][0], pose[1] - self.trail[-1][1]) >= 0.25:
            self.trail.append(pose[:2])
        away = math.hypot(pose[0] - self.entry[0], pose[1] - self.entry[1])
        if away > self.farthest:
            self.farthest, self.deepest = away, self.robot.now()
        if self.footprint_at is None or math.dist(self.footprint_at, pose[:2]) >= self.low.cell:
            self.footprint_at = pose[:2]
            self.low.add_footprint(pose, self.p.robot_radius)
        for bearing, near, far, detected, below_sonar in self.sensors.ir_readings():
            if below_sonar or not detected:  # what the sonar sees too, the careful legs keep away from
                self.low.add(pose, bearing, near, far, detected)

    # ---- legs -----------------------------------------------------------------------------------------------
    def here(self):
        return local_point(self.door, *self.robot.pose()[:2])

    def leg(self, x, y):
        """Careful and slow, to (x, y) of the door frame as it is on the way."""
        return self.robot.leg_or_step_away(self.door, x, y, speed=LOOP_SPEED, on_the_way=self.note, low_beside=True,
                                           frame_of=lambda: self.door)

    def clear_to(self, x, y):
        """No low obstacle the IR saw within low_clearance of the leg's first LOW_REACH (farther on, the IR
        ahead sees it coming)."""
        here, there = self.robot.pose()[:2], point_in(self.door, x, y)
        p = self.low.blocking(here, there, self.p.low_clearance, reach=LOW_REACH)
        if p is not None:
            q = local_point(self.door, *p)
            self.robot.info("leg to (%.1f, %.1f) left out: something low at (%.2f, %.2f) of the door frame is in its "
                            "way", x, y, q[0], q[1])
        return p is None

    def taught(self, x, y):
        """After a leg cut short, the way from where it ended to the next corner was never driven: only one
        that keeps near the route (not a short cut across a row of tables it drove round)."""
        here = self.here()
        if self.on_route or within_route(here, (x, y), self.route, self.p.route_tolerance):
            return True
        self.robot.info("leg to (%.1f, %.1f) left out: from (%.1f, %.1f) it leaves the route", x, y, here[0], here[1])
        return False

    def rejoin(self, k):
        """Rather than a short cut to route[k] (left out) and every corner after it: back onto the route's
        stretch from the corner the cut leg was for on to route[k] (that corner first: what cut the leg may
        have been passing), then on along the route. Not beside a table (a leg an IR rule cut): the way back
        onto the route would run along its edge again."""
        here = self.here()
        if self.on_route or within_route(here, self.route[k], self.route, self.p.route_tolerance):
            return
        if self.robot.last_cut.by_low:
            self.robot.info("from (%.1f, %.1f) not back onto the route: the leg was cut by something low beside it",
                            here[0], here[1])
            return
        p = rejoin_point(here, self.route, k - 1, self.p.route_tolerance)
        if p is not None and self.clear_to(*p):
            self.robot.info("from (%.1f, %.1f) back onto the route at (%.1f, %.1f)", here[0], here[1], p[0], p[1])
            self.on_route = self.leg(*p)

    def on_to_corner(self, k):
        """A leg an IR rule aside cut while the robot still stands on it: on along it to its corner, once. The
        way there is the training run's, clear of furniture by 0.55 m; the straight way from here to the next
        corner need not be, and leaving out every later leg is a trail back round the room. What the IR sees
        from the start no longer ends the leg; the edge rule (from where it stands), the IR ahead and the
        sonar still do."""
        here = self.here()
        if (self.on_route or self.robot.last_cut.why not in LOW_ASIDE_RULES or
                segment_distance(here, self.route[k - 1], self.route[k]) > AT_ENTRY):
            return
        x, y = self.route[k]
        if self.clear_to(x, y):
            self.robot.info("from (%.1f, %.1f), on the leg an IR rule cut: on to its corner", here[0], here[1])
            self.on_route = self.leg(x, y)

    def at_entry(self):
        here = self.here()
        return math.hypot(here[0], here[1] - ENTRY[1]) < AT_ENTRY

    # ---- the loop -------------------------------------------------------------------------------------------
    def run(self):
        self.drift.restart()
        self.sensors.ir_readings()  # what came before the loop
        for k, (x, y) in enumerate(self.corners, start=1):
            if self.robot.now() > self.end:
                self.robot.info("room_time is up: the loop ends early")
                break
            self.rejoin(k)
            if self.taught(x, y) and self.clear_to(x, y):
                self.on_route = self.leg(x, y)
                self.on_to_corner(k)
        if self.robot.now() <= self.end:
            self.rejoin(len(self.route) - 1)
        if not (self.taught(*ENTRY) and self.clear_to(*ENTRY) and self.leg(*ENTRY) or self.at_entry()):
            self.back_on_trail()
        return self.door

    def back_on_trail(self):
        """The way back to the entry is blocked: the loop's own trail, carefully (odometry has drifted since,
        and the trail passes furniture close), then the last stretch blind when it is short."""
        self.robot.info("the way back to the entry is blocked: back on the loop's trail")
        for x, y in reversed(self.trail):
            self.robot.leg_or_step_away((0.0, 0.0, 0.0), x, y, speed=LOOP_SPEED, low_beside=True)
        if not self.robot.leg_or_step_away(self.door, *ENTRY, speed=LOOP_SPEED, low_beside=True):
            here = self.here()
            away = math.hypot(here[0], here[1] - ENTRY[1])
            if away > BLIND_TO_ENTRY:
                raise Aborted("the way back to the room's entry is blocked at (%.2f, %.2f) of the door frame, "
                              "%.1f m from it" % (here[0], here[1], away))
            self.robot.drive_to(self.door, *ENTRY, careful=False)


def explore_room(robot, door, room_id, route, drift):
    """From the entry, facing into the room: the loop of the room's training route (`route`, door frame,
    when repeat_route and the database has one: the map then resembles the training maps), else one planned
    from a sonar scan at the entry; wall following when furniture stands right in front of the door.
    Returns the door frame as the loop left it, and when the robot was deepest in (s)."""
    p = robot.p
    robot.turn_to(door[2] + math.pi / 2)  # facing into the room: the ring sees its walls
    corners = route_corners(route) if p.repeat_route else []
    if len(corners) >= 3:
        corners = corners[1:]  # from the entry on; a training route ends back at its start
        robot.info("room route of %s's training run (door frame): %s", room_id,
                   ", ".join("(%.1f, %.1f)" % c for c in corners))
    else:
        ranges = robot.sonar_ranges(p.settle)
        n = len(robot.sensors.mounts)
        corners = loop_points([ranges[k] for k in range(n)], [robot.sensors.mounts[k][2] for k in range(n)],
                              p.room_margin, p.room_loop_reach)
        robot.info("room loop (door frame): %s", ", ".join("(%.1f, %.1f)" % c for c in corners) or "none")
        if max((y for _, y in corners), default=0.0) < p.room_open_depth:
            # Furniture in front of the door (a bench row): straight legs would map a strip by the door.
            robot.info("the room is blocked ahead: following its walls instead")
            return door, follow_room_walls(robot, door)
    loop = RoomLoop(robot, door, corners, drift)
    return loop.run(), loop.deepest


def follow_room_walls(robot, door):
    """Left-hand wall following from the entry until back near it: the left sonar keeps the wall at
    wall_distance, an obstacle ahead (sonar, or the front IR for furniture below the sonar plane) turns it
    right, the sonars and IR detectors beside veer it away from what is close; turns are gentle
    (lateral-motion vision restarts its EPI above 0.3 rad/s). Furniture standing free can make it circle
    (it follows the furniture round): when it comes back to where it was 6 m of driving ago, or room_time
    runs out, it drives its own trail back to the entry. Returns when it was deepest in (s)."""
    p, sensors = robot.p, robot.sensors
    entry = point_in(door, *ENTRY)
    robot.turn_to(door[2] + math.pi)  # along the door's wall, the wall on the left
    n = len(sensors.mounts)
    left_sonar = sensors.side_sonars()[0]
    left_front = n // 8  # the sonar 45 degrees left
    ahead_left = range(n // 8, n // 4 + 1)        # 45 .. 90 degrees: what it could drive into
    ahead_right = range(3 * n // 4, 7 * n // 8 + 1)  # -90 .. -45 degrees
    end = robot.now() + p.room_time
    travelled, farthest, deepest, last = 0.0, 0.0, robot.now(), robot.pose()
    trail = [(last[0], last[1], 0.0)]  # (x, y, distance driven) every 0.25 m
    closed = False
    while robot.now() < end and not closed:
        pose = robot.pose()
        travelled += math.hypot(pose[0] - last[0], pose[1] - last[1])
        last = pose
        away = math.hypot(pose[0] - entry[0], pose[1] - entry[1])
        if away > farthest:
            farthest, deepest = away, robot.now()
        if travelled > 4.0 and away < 0.8:
            closed = True
            break
        if travelled - trail[-1][2] >= 0.25:
            trail.append((pose[0], pose[1], travelled))
            circled = [k for k, (x, y, d) in enumerate(trail)
                       if travelled - d > 6.0 and math.hypot(pose[0] - x, pose[1] - y) < 0.5]
            if circled:
                del trail[circled[0] + 1:]  # the loop it drove round is left out of the way back
                break
        bumped = sensors.bumped()
        if bumped:
            robot.stop()
            raise Aborted("bumper contact (%s) while mapping the room" % bumped)
        ir = sensors.ir_raw()
        # The IR detectors 45 degrees either side see the low furniture (tables) the sonar misses.
        close_left = sensors.side_clearance(ahead_left[0], ahead_left[-1]) < 0.6 or ir.get(1, False)
        close_right = sensors.side_clearance(ahead_right[0], ahead_right[-1]) < 0.55 or ir.get(len(ir) - 1, False)
        if sensors.front_clearance() < 0.9 or ir.get(0, False) or close_left or close_right:
            # Blocked ahead or close beside: turn on the spot, away from the near side.
            robot.command(0.0, 0.6 if close_right and not close_left else -0.6)
            robot.step()
            continue
        left = sensors.centre_distance(left_sonar)[0]
        diagonal = sensors.centre_distance(left_front)[0] * math.cos(math.pi / 4)
        if not math.isfinite(left) and ir.get(2, False):
            left = p.wall_distance  # a smooth wall gives the sonar no echo; the IR beside sees it
        error = min(left, diagonal, 2.0) - p.wall_distance  # > 0: the wall is too far, turn left
        if ir.get(1, False):
            error = min(error, -0.4)  # something low (or smooth) close ahead on the left
        if ir.get(len(ir) - 1, False) or ir.get(len(ir) - 2, False):
            error = max(error, 0.3)  # and on the right: furniture below the sonar plane
        # Where the wall ends (an outside corner) it rounds it wide, not on the spot.
        robot.command(0.3, 0.25 if error > 0.7 else max(-0.25, min(0.25, 0.6 * error)))
        robot.step()
    robot.stop()
    if not closed:
        robot.info("the room loop did not close: back to the entry on its trail")
        for x, y, _ in reversed(trail[:-1]):
            robot.drive_to((0.0, 0.0, 0.0), x, y, careful=False)
    robot.drive_to(door, *ENTRY)
    return deepest
