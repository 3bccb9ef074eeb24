"""The delivery planner's ROS-free parts: the corridor tracker, the doorway detector and the route geometry,
on readings computed from a known corridor."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))

from locale_delivery.corridor import CorridorTracker, Opening, OpeningDetector  # noqa: E402
from locale_delivery.geometry import compose, inside_polygon, inverse, wrap  # noqa: E402
from locale_delivery.route import (along, anchor_from_door, door_frame_from_opening, door_side,  # noqa: E402
                                   in_odom, travel_sign)


def close(a, b, tol=1e-9):
    return all(abs(wrap(x - y) if i == 2 else x - y) < tol for i, (x, y) in enumerate(zip(a, b)))


class CorridorTrackerTest(unittest.TestCase):
    def walls(self, axis, offset, yaw, half_width=1.2):
        """Beam lengths from the robot centre to the left and right walls of a corridor along `axis`."""
        c = math.cos(wrap(yaw - axis))
        return (half_width - offset) / c, (half_width + offset) / c

    def test_learns_the_axis_odometry_got_wrong(self):
        axis, true_offset = 0.1, 0.2  # the corridor runs 0.1 rad off what the robot believes is ahead
        tracker = CorridorTracker(heading=0.0)
        x = y = 0.0
        heading = 0.02  # the robot drives a little across the corridor
        for _ in range(300):
            x += 0.05 * math.cos(heading)
            y += 0.05 * math.sin(heading)
            # Its offset from the centre line grows as it drifts across.
            offset = true_offset + (-(x * math.sin(axis)) + y * math.cos(axis))
            left, right = self.walls(axis, offset, heading)
            tracker.update((x, y, heading), left, right)
        self.assertAlmostEqual(tracker.axis, axis, delta=0.01)
        self.assertAlmostEqual(tracker.offset, offset, delta=0.05)
        self.assertAlmostEqual(tracker.half_width, 1.2, delta=0.02)

    def test_one_wall_is_enough_and_none_says_so(self):
        tracker = CorridorTracker(heading=0.0)
        self.assertAlmostEqual(tracker.update((0.0, 0.0, 0.0), None, 1.5), 0.3)   # right wall far: left of centre
        self.assertAlmostEqual(tracker.update((0.1, 0.0, 0.0), 0.9, None), 0.3)
        self.assertIsNone(tracker.update((0.2, 0.0, 0.0), None, None))

    def test_reverse_swaps_left_and_right(self):
        tracker = CorridorTracker(heading=0.5)
        tracker.update((0.0, 0.0, 0.5), 1.0, 1.4)
        offset = tracker.offset
        tracker.reverse()
        self.assertAlmostEqual(tracker.axis, wrap(0.5 + math.pi))
        self.assertAlmostEqual(tracker.offset, -offset)


class OpeningDetectorTest(unittest.TestCase):
    def drive(self, detector, ranges, step=0.08):
        found = []
        for k, r in enumerate(ranges):
            o = detector.update((k * step, 0.0), r, 1.2)
            if o is not None:
                found.append(o)
        return found

    def test_the_middle_of_the_long_echoes_is_the_doorway(self):
        ranges = [1.2] * 20 + [4.0] * 6 + [1.2] * 10
        found = self.drive(OpeningDetector(1), ranges)
        self.assertEqual(len(found), 1)
        self.assertAlmostEqual(found[0].centre[0], (20 + 25) / 2 * 0.08)
        self.assertAlmostEqual(found[0].wall_distance, 1.2)
        self.assertEqual(found[0].side, 1)

    def test_a_missed_echo_is_not_a_doorway(self):
        ranges = [1.2] * 10 + [math.inf] * 2 + [1.2] * 10 + [math.inf] + [1.2] * 5
        self.assertEqual(self.drive(OpeningDetector(-1), ranges), [])

    def test_a_doorway_the_robot_starts_in_is_not_measured(self):
        ranges = [4.0] * 6 + [1.2] * 10 + [4.0] * 5 + [1.2] * 4
        found = self.drive(OpeningDetector(1), ranges)
        self.assertEqual(len(found), 1)  # only the second, which has a wall before it
        self.assertAlmostEqual(found[0].centre[0], (16 + 20) / 2 * 0.08)


class RouteGeometryTest(unittest.TestCase):
    def test_door_frames_from_either_side(self):
        # Travelling east (+x) along a corridor whose centre line is y = 1.2: a north door on the left,
        # a south door on the right; a door frame's y axis points into its room.
        north = door_frame_from_opening(Opening(1, (5.0, 1.2), (5.4, 1.2), 1.2), 0.0)
        south = door_frame_from_opening(Opening(-1, (5.0, 1.2), (5.4, 1.2), 1.2), 0.0)
        self.assertTrue(close(north, (5.2, 2.4, 0.0)))
        self.assertTrue(close(south, (5.2, 0.0, -math.pi)))
        self.assertEqual(door_side(north, 0.0), 1.0)
        self.assertEqual(door_side(south, 0.0), -1.0)
        self.assertEqual(door_side(north, math.pi), -1.0)
        self.assertEqual(travel_sign(north, 0.0), 1.0)
        self.assertEqual(travel_sign(south, 0.0), -1.0)

    def test_anchor_puts_every_door_where_the_building_has_it(self):
        odom_in_building = (3.0, -1.0, 0.4)
        door_building = (12.45, 2.4, 0.0)
        door_odom = compose(inverse(odom_in_building), door_building)
        anchor = anchor_from_door(door_building, door_odom)
        self.assertTrue(close(anchor, odom_in_building))
        other = (25.35, 2.4, 0.0)
        self.assertTrue(close(compose(anchor, in_odom(anchor, other)), other))

    def test_inside_polygon(self):
        room = [(4.6, 2.4), (10.6, 2.4), (10.6, 7.4), (4.6, 7.4)]
        self.assertTrue(inside_polygon(room, 7.5, 3.0))
        self.assertFalse(inside_polygon(room, 7.5, 2.0))  # the corridor in front of it
        self.assertFalse(inside_polygon(room, 11.0, 5.0))

    def test_along_is_signed_distance_on_the_axis(self):
        self.assertAlmostEqual(along((1.0, 1.0), (4.0, 5.0), 0.0), 3.0)
        self.assertAlmostEqual(along((1.0, 1.0), (4.0, 5.0), math.pi), -3.0)


if __name__ == "__main__":
    unittest.main()
