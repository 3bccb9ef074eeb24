"""The room loop's waypoints (locale_delivery.room), from sonar scans ray-cast in known rooms."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))

from locale_delivery.geometry import compose, inverse, local_point  # noqa: E402
from locale_delivery.room import (  # noqa: E402
    PassOffset, WallFix, fit_residual, frame_correction, loop_points, place_by_jambs, rejoin_point, route_corners,
    within_route)

ENTRY = (0.0, 0.75)
YAWS = [2 * math.pi * k / 24 for k in range(24)]  # the ring, counter-clockwise from ahead


def box(x0, y0, x1, y1):
    return [((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))]


def scan(segments):
    """Each sonar's range from the entry (facing +y of the door frame) to the nearest segment, inf if none."""
    ranges = []
    for yaw in YAWS:
        dx, dy = -math.sin(yaw), math.cos(yaw)  # bearing counter-clockwise from +y
        best = math.inf
        for (ax, ay), (bx, by) in segments:
            ex, ey = bx - ax, by - ay
            det = ex * dy - ey * dx
            if abs(det) < 1e-12:
                continue
            t = (ex * (ay - ENTRY[1]) - ey * (ax - ENTRY[0])) / det   # along the beam
            u = (dx * (ay - ENTRY[1]) - dy * (ax - ENTRY[0])) / det   # along the segment
            if t > 0 and 0 <= u <= 1:
                best = min(best, t)
        ranges.append(best)
    return ranges


def distance_to_box(p, b):
    x0, y0, x1, y1 = b
    dx = max(x0 - p[0], 0.0, p[0] - x1)
    dy = max(y0 - p[1], 0.0, p[1] - y1)
    return math.hypot(dx, dy)


def leg_clearance(a, b, obstacle):
    return min(distance_to_box((a[0] + (b[0] - a[0]) * i / 50, a[1] + (b[1] - a[1]) * i / 50), obstacle)
               for i in range(51))


class RoomLoopTest(unittest.TestCase):
    room = box(-2.5, 0.0, 2.5, 4.0)  # a 5 x 4 m office, its door in the middle of the near wall

    def test_an_empty_office_gives_seven_points_swept_right_to_left_inside(self):
        points = loop_points(scan(self.room), YAWS, margin=1.0)
        self.assertEqual(len(points), 7)
        bearings = [math.atan2(y - ENTRY[1], x - ENTRY[0]) for x, y in points]  # from the robot's right (+x)
        self.assertEqual(bearings, sorted(bearings))
        for x, y in points:
            self.assertLessEqual(abs(x), 2.5 - 0.5)
            self.assertTrue(0.75 - 1e-9 <= y <= 4.0 - 0.9, (x, y))

    def test_a_bench_in_front_of_the_door_gives_no_leg_through_it(self):
        bench = (-0.45, 2.0, 1.95, 2.8)
        points = loop_points(scan(self.room + box(*bench)), YAWS, margin=1.0)
        self.assertTrue(points)
        for a, b in zip([ENTRY] + points, points + [ENTRY]):
            self.assertGreater(leg_clearance(a, b, bench), 0.3, (a, b))
        self.assertFalse(any(abs(x) < 0.3 for x, _ in points), points)  # the beam ahead gives none

    def test_no_echo_at_all_reaches_out_at_most_max_reach(self):
        points = loop_points([math.inf] * 24, YAWS, margin=1.0, max_reach=3.0)
        self.assertEqual(len(points), 7)
        for x, y in points:
            self.assertAlmostEqual(math.hypot(x - ENTRY[0], y - ENTRY[1]), 3.0)

    def test_walls_close_all_round_give_no_loop(self):
        self.assertEqual(loop_points(scan(box(-1.0, 0.0, 1.0, 1.9)), YAWS, margin=1.0), [])


class RouteCornersTest(unittest.TestCase):
    def test_lattice_steps_become_one_leg_per_straight_stretch(self):
        # An L of 0.25 m lattice steps, out and back along itself (a loop ends where it started).
        out = [(0.0, 0.75 + 0.25 * k) for k in range(9)] + [(-0.25 * k, 2.75) for k in range(1, 9)]
        route = out + list(reversed(out[:-1]))
        self.assertEqual(route_corners(route), [(0.0, 0.75), (0.0, 2.75), (-2.0, 2.75), (0.0, 2.75), (0.0, 0.75)])

    def test_a_slight_wobble_stays_one_leg_and_a_real_turn_does_not(self):
        self.assertEqual(route_corners([(0, 0), (1, 0.05), (2, 0)]), [(0, 0), (2, 0)])
        self.assertEqual(route_corners([(0, 0), (1, 0.3), (2, 0)]), [(0, 0), (1, 0.3), (2, 0)])
        self.assertEqual(route_corners([(0, 0), (0, 0), (1, 1)]), [(0, 0), (1, 1)], "repeats dropped")


class PlaceByJambsTest(unittest.TestCase):
    def test_the_jambs_ranges_give_the_place_on_either_side_of_the_doorway(self):
        for x, y in ((0.0, 0.75), (0.2, 0.7), (-0.3, 1.1), (0.1, -1.1), (-0.05, -0.6)):
            plus, minus = math.hypot(0.45 - x, y), math.hypot(0.45 + x, y)
            px, py = place_by_jambs(plus, minus, 0.45, side=y)
            self.assertAlmostEqual(px, x, places=9)
            self.assertAlmostEqual(py, y, places=9)

    def test_ranges_that_fit_no_doorway_give_nothing(self):
        self.assertIsNone(place_by_jambs(math.inf, 0.8))
        self.assertIsNone(place_by_jambs(0.2, 2.0), "off to the side of the doorway")


def believed_places(door, truth, places):
    """The places (true door frame) as the robot believes them: in the frame `door` it believed, when the
    doorway truly is at `truth` (both in odometry)."""
    return [tuple(compose(inverse(door), compose(truth, (x, y, 0.0)))[:2]) for x, y in places]


class FrameCorrectionTest(unittest.TestCase):
    DOOR = (3.0, -2.0, 0.4)   # the door frame the robot believed, in odometry
    TRUTH = (3.08, -2.05, 0.4 + math.radians(4))  # where the doorway truly is, in odometry

    def test_two_fixes_recover_the_frames_heading_and_position(self):
        fixes = [(0.02, 1.3), (-0.03, 0.7)]  # where the robot truly stood, by the jambs (true door frame)
        corrected = compose(self.DOOR, frame_correction(believed_places(self.DOOR, self.TRUTH, fixes), fixes))
        for a, b in zip(corrected, self.TRUTH):
            self.assertAlmostEqual(a, b, places=9)

    def test_fixes_on_both_sides_of_the_doorway_fit_in_least_squares(self):
        fixes = [(0.02, -1.1), (-0.03, -0.6), (0.05, 0.75)]
        believed = believed_places(self.DOOR, self.TRUTH, fixes)
        correction = frame_correction(believed, fixes)
        for a, b in zip(compose(self.DOOR, correction), self.TRUTH):
            self.assertAlmostEqual(a, b, places=9)
        self.assertAlmostEqual(fit_residual(believed, fixes, correction), 0.0, places=9)
        # A fix 2 cm off turns a frame fitted across 1.85 m by about a degree, one across 0.5 m by four.
        misheard = [fixes[0], fixes[1], (fixes[2][0] + 0.02, fixes[2][1])]
        wide = frame_correction(believed, misheard)[2] - correction[2]
        narrow = frame_correction(believed[:2], [fixes[0], (fixes[1][0] + 0.02, fixes[1][1])])[2] - correction[2]
        self.assertLess(abs(math.degrees(wide)), 1.0)
        self.assertGreater(abs(math.degrees(narrow)), 2.0)
        # One 0.1 m off in depth fits no rigid frame: odometry and the jambs disagree on the distance.
        misheard = [fixes[0], fixes[1], (fixes[2][0], fixes[2][1] + 0.1)]
        self.assertGreater(fit_residual(believed, misheard, frame_correction(believed, misheard)), 0.03)

    def test_no_error_no_correction(self):
        fixes = [(0.0, 1.3), (0.1, 0.7)]
        for a in frame_correction(fixes, fixes):
            self.assertAlmostEqual(a, 0.0, places=12)


class WithinRouteTest(unittest.TestCase):
    # A route round a row of tables (y 3 to 4, x -3 to 5): along the front, up the right end, back behind.
    ROUTE = [(0.0, 0.75), (5.8, 2.6), (5.8, 4.2), (-2.5, 5.8)]

    def test_a_short_cut_across_the_tables_is_refused(self):
        self.assertFalse(within_route((3.5, 2.3), (-2.5, 5.8), self.ROUTE, 0.6))

    def test_going_on_along_the_route_is_allowed(self):
        self.assertTrue(within_route((5.0, 2.3), (5.8, 4.2), self.ROUTE, 0.6))   # cut the corner a little
        self.assertTrue(within_route((5.8, 3.0), (5.8, 4.2), self.ROUTE, 0.6))

    def test_a_single_point_route(self):
        self.assertTrue(within_route((0.0, 0.0), (0.3, 0.0), [(0.0, 0.0)], 0.5))
        self.assertFalse(within_route((0.0, 0.0), (0.8, 0.0), [(0.0, 0.0)], 0.5))


class RejoinPointTest(unittest.TestCase):
    ROUTE = WithinRouteTest.ROUTE

    def test_a_leg_cut_short_gets_back_to_its_corner_first(self):
        # Cut at (3.5, 2.3) on the way to (5.8, 2.6): the next corner is a short cut, its own corner is not.
        self.assertFalse(within_route((3.5, 2.3), self.ROUTE[2], self.ROUTE, 0.6))
        self.assertEqual(rejoin_point((3.5, 2.3), self.ROUTE, 1, 0.6), (5.8, 2.6))

    def test_not_where_the_robot_stands(self):
        p = rejoin_point((5.8, 2.6), self.ROUTE, 1, 0.6)  # at the stretch's start: 0.25 m up it
        self.assertAlmostEqual(p[0], 5.8)
        self.assertAlmostEqual(p[1], 2.85)

    def test_none_when_the_route_is_out_of_reach(self):
        self.assertIsNone(rejoin_point((-2.0, 2.0), self.ROUTE, 1, 0.6))



class WallFixTest(unittest.TestCase):
    """A leg along the door's wall with the door frame believed off the true one (odometry's drift)."""
    TRUE = (25.35, 2.4, 0.03)  # the door frame in odometry

    def drive(self, fix, believed, y=1.6, xs=None, heading=0.0, echo=None):
        """Drives the leg at y (true door frame) over xs, feeding the wall's echoes; returns the last pose."""
        pose = None
        for x in xs or [-4.0 + 0.05 * i for i in range(120)]:
            p = compose(self.TRUE, (x, y, heading))
            pose = p
            bearing = -math.pi / 2 if abs(heading) < 1 else math.pi / 2  # the sonar towards the door's wall
            self.assertIn(bearing, fix.wall_bearings(believed, pose))
            distance = echo(x, y) if echo else y
            fix.add(believed, pose, bearing, distance)
        return pose

    def test_a_frame_off_and_turned_is_put_back_on_the_wall_where_the_robot_is(self):
        believed = compose(self.TRUE, (0.2, 0.15, math.radians(1.5)))
        fix = WallFix()
        pose = self.drive(fix, believed)
        corrected = compose(believed, fix.correction(believed, pose))
        here_true, here_before, here_after = (local_point(f, pose[0], pose[1]) for f in (self.TRUE, believed, corrected))
        self.assertAlmostEqual(here_after[1], here_true[1], delta=0.005)   # across the wall: fixed
        self.assertAlmostEqual(corrected[2], self.TRUE[2], delta=math.radians(0.1))
        self.assertAlmostEqual(here_after[0], here_before[0], delta=0.01)  # along it: nothing to tell

    def test_noisy_echoes_a_doorway_and_long_echoes_still_give_the_wall(self):
        random = __import__("random").Random(3)
        believed = compose(self.TRUE, (0.0, -0.12, math.radians(-1.0)))

        def echo(x, y):
            if abs(x) < 0.45:
                return y + 2.4  # through the doorway: the corridor's far wall
            if random.random() < 0.1:
                return y + 1.0 + random.random()  # multipath
            return y + random.gauss(0.0, 0.01)

        fix = WallFix()
        pose = self.drive(fix, believed, xs=[-2.0 + 0.05 * i for i in range(100)], echo=echo)
        corrected = compose(believed, fix.correction(believed, pose))
        self.assertAlmostEqual(local_point(corrected, *pose[:2])[1], local_point(self.TRUE, *pose[:2])[1], delta=0.02)

    def test_noise_alone_does_not_turn_the_frame(self):
        random = __import__("random").Random(5)
        believed = compose(self.TRUE, (0.0, 0.1, 0.0))  # off across the wall, not turned
        turns = []
        for trial in range(20):
            fix = WallFix()
            pose = self.drive(fix, believed, xs=[1.0 + 0.06 * i for i in range(40)],
                              echo=lambda x, y: y + random.gauss(0.0, 0.01))
            correction = fix.correction(believed, pose)
            self.assertAlmostEqual(local_point(compose(believed, correction), *pose[:2])[1], 1.6, delta=0.02)
            turns.append(correction[2] != 0.0)
        self.assertLessEqual(sum(turns), 2)  # about 5 % of stretches: twice the slope's standard error

    def test_the_other_way_the_wall_is_on_the_left(self):
        believed = compose(self.TRUE, (0.0, 0.1, 0.0))
        fix = WallFix()
        pose = self.drive(fix, believed, xs=[4.0 - 0.05 * i for i in range(60)], heading=math.pi)
        corrected = compose(believed, fix.correction(believed, pose))
        self.assertAlmostEqual(local_point(corrected, *pose[:2])[1], 1.6, delta=0.005)

    def test_a_side_wall_turns_the_frame_back_about_the_robot(self):
        believed = compose(self.TRUE, (0.3, -0.2, math.radians(1.5)))
        for square in (True, False):
            fix = WallFix(square=square)
            pose = None
            for i in range(50):  # up the room's east side, its wall 0.75 m to the right
                pose = compose(self.TRUE, (6.7, 3.4 + 0.06 * i, math.pi / 2))
                if square:
                    self.assertEqual(sorted(fix.wall_bearings(believed, pose)), [-math.pi / 2, math.pi / 2])
                else:
                    self.assertEqual(fix.wall_bearings(believed, pose), [])
                fix.add(believed, pose, -math.pi / 2, 0.75)
                fix.add(believed, pose, math.pi / 2, math.inf)  # nothing heard on the left
            correction = fix.correction(believed, pose)
            if not square:
                self.assertIsNone(correction)
                continue
            corrected = compose(believed, correction)
            self.assertAlmostEqual(corrected[2], self.TRUE[2], delta=math.radians(0.1))
            for a, b in zip(local_point(corrected, *pose[:2]), local_point(believed, *pose[:2])):
                self.assertAlmostEqual(a, b, delta=0.001)  # turned about the robot: a side wall's place is unknown

    def test_a_wall_heard_again_puts_the_robot_back_where_it_was_across_it(self):
        fix = WallFix()
        up = [(6.7, 3.4 + 0.06 * i, math.pi / 2) for i in range(40)]    # up the east side, its wall at x 7.45
        down = [(6.7, 5.8 - 0.06 * i, -math.pi / 2) for i in range(40)]  # and down again, later
        believed = self.TRUE
        for x, y, heading in up:
            pose = compose(self.TRUE, (x, y, heading))
            fix.add(believed, pose, -math.pi / 2, 7.45 - x)
        self.assertIsNotNone(fix.correction(believed, pose))
        self.assertEqual(fix.walls.get(0), None)  # remembered when the stretch ends
        fix.add(believed, compose(pose, (0.0, 0.0, math.pi / 4)), None, math.inf)  # it turns off the axis
        self.assertAlmostEqual(fix.walls[0][0], -7.45, delta=0.01)
        # Odometry has since drifted 0.3 m towards the wall (the frame believed 0.3 m off along x).
        believed = compose(self.TRUE, (-0.3, 0.0, 0.0))
        for x, y, heading in down:
            pose = compose(self.TRUE, (x, y, heading))
            fix.add(believed, pose, math.pi / 2, 7.45 - x)
        corrected = compose(believed, fix.correction(believed, pose))
        self.assertAlmostEqual(local_point(corrected, *pose[:2])[0], 6.7, delta=0.01)
        self.assertAlmostEqual(local_point(believed, *pose[:2])[0], 7.0, delta=0.01)

    def test_no_wall_no_correction(self):
        believed = compose(self.TRUE, (0.0, 0.1, 0.0))
        # Something ragged by the wall (chairs): echoes 0.0 and 0.25 m off it in turn.
        fix = WallFix()
        pose = self.drive(fix, believed, echo=lambda x, y: y - (0.25 if int(x / 0.3) % 2 else 0.0))
        self.assertIsNone(fix.correction(believed, pose))
        # Too short a stretch.
        fix = WallFix()
        pose = self.drive(fix, believed, xs=[2.0 + 0.05 * i for i in range(20)])
        self.assertIsNone(fix.correction(believed, pose))
        # Across the wall's direction: nothing heard counts, and a turn starts a new stretch.
        fix = WallFix()
        pose = self.drive(fix, believed)
        self.assertEqual(fix.wall_bearings(believed, compose(pose, (0.0, 0.0, math.pi / 4))), [])
        fix.add(believed, compose(pose, (0.0, 0.0, math.pi / 2)), None, 1.6)
        self.assertIsNone(fix.correction(believed, pose))


class PassOffsetTest(unittest.TestCase):
    def test_jambs_heard_are_taken_as_they_are(self):
        offset = PassOffset()
        self.assertEqual(offset.update(0.02, -0.10), -0.10)

    def test_past_the_jambs_the_frame_keeps_their_correction(self):
        # The frame 0.12 m off to the right of the true middle: once the jambs pass out of the beams, the
        # frame's offset is moved by the median of what they said (one misheard reading left out).
        offset = PassOffset()
        for by_frame, by_jambs in ((0.02, -0.10), (0.03, -0.09), (0.03, 0.30), (0.04, -0.08), (0.04, -0.08)):
            offset.update(by_frame, by_jambs)
        self.assertAlmostEqual(offset.update(0.05), 0.05 - 0.12, places=6)

    def test_too_few_readings_leave_the_frame_alone(self):
        offset = PassOffset()
        offset.update(0.0, 0.3)
        offset.update(0.0, 0.3)
        self.assertEqual(offset.update(0.01), 0.01)

    def test_the_correction_is_limited(self):
        offset = PassOffset(limit=0.2)
        for _ in range(5):
            offset.update(0.0, -0.5)
        self.assertAlmostEqual(offset.update(0.0), -0.2)

    def test_only_recent_readings_count(self):
        offset = PassOffset(keep=3)
        for by_jambs in (0.2, 0.2, 0.2, -0.1, -0.1, -0.1):
            offset.update(0.0, by_jambs)
        self.assertAlmostEqual(offset.update(0.0), -0.1)


if __name__ == "__main__":
    unittest.main()
