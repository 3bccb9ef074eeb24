"""The teaching geometry: frames from a pose facing into a room, the mapping frame, map set names."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "locale_delivery", "src"))

from locale_delivery.geometry import compose, wrap  # noqa: E402
from locale_teach.frames import RouteRecorder, locale_frame_facing, mapping_frame, nearest, next_map_set  # noqa: E402


class Frames(unittest.TestCase):
    def assert_pose(self, got, want):
        self.assertAlmostEqual(got[0], want[0], places=9)
        self.assertAlmostEqual(got[1], want[1], places=9)
        self.assertAlmostEqual(wrap(got[2] - want[2]), 0.0, places=9)

    def test_a_robot_facing_north_into_a_room(self):
        frame = locale_frame_facing((12.45, 2.4, math.pi / 2))
        self.assert_pose(frame, (12.45, 2.4, 0.0))  # the default world's door_d330
        self.assert_pose(locale_frame_facing((4.05, 0.0, -math.pi / 2)), (4.05, 0.0, math.pi))  # south side

    def test_a_rooms_grid_lies_into_the_room(self):
        self.assert_pose(mapping_frame((12.45, 2.4, 0.0), "door", 8.0), (12.45, 2.4, 0.0))
        self.assert_pose(mapping_frame((12.45, 2.4, 0.0), "room", 8.0), (12.45, 10.4, 0.0))
        self.assert_pose(mapping_frame((4.05, 0.0, math.pi), "room", 8.0), (4.05, -8.0, math.pi))
        with self.assertRaises(ValueError):
            mapping_frame((0, 0, 0), "hall", 8.0)
        self.assert_pose(compose((1, 1, math.pi / 2), (1, 0, 0)), (1, 2, math.pi / 2))

    def test_map_set_names_and_the_nearest_door(self):
        self.assertEqual(next_map_set("door_a", []), "door_a_taught01")
        self.assertEqual(next_map_set("door_a", ["taught/door_a_taught01", "taught/door_a_taught07", "x/door_a_run3",
                                                 "taught/door_ab_taught09"]), "door_a_taught08")
        self.assertEqual(nearest((0, 0, 0), {"door_a": (5, 0, 0), "door_b": (1, 1, 0)}), "door_b")
        self.assertIsNone(nearest((0, 0, 0), {}))

    def test_the_route_driven_in_the_locales_frame(self):
        # EB 340's door (25.35, 2.4), facing north: in 1.5 m, 3 m east, back to the doorway.
        recorder = RouteRecorder((25.35, 2.4, 0.0), spacing=0.2)
        path = [(25.35, 2.4 + 0.05 * i) for i in range(31)] + [(25.35 + 0.05 * i, 3.9) for i in range(1, 61)]
        path += [(28.35 - 0.05 * i, 3.9 - 0.025 * i) for i in range(1, 61)]
        for x, y in path:
            recorder.add((x, y, 0.0))
            recorder.add((x, y, 1.0))  # standing still: no point
        recorder.add((float("nan"), 3.0, 0.0))
        route = recorder.route()
        self.assertEqual(len(route), 4, route)
        for got, want in zip(route, [(0.0, 0.0), (0.0, 1.5), (3.0, 1.5), (0.0, 0.0)]):
            self.assertAlmostEqual(got[0], want[0], delta=0.21)  # within a spacing: the last point kept
            self.assertAlmostEqual(got[1], want[1], delta=0.21)
        self.assertTrue(all(math.hypot(b[0] - a[0], b[1] - a[1]) >= 0.2 - 1e-9
                            for a, b in zip(recorder.points, recorder.points[1:])))
        south = RouteRecorder((21.85, 0.0, math.pi))  # a south-side door: into the room is -y
        south.add((21.85, -1.0, 0.0))
        self.assertAlmostEqual(south.points[0][1], 1.0, places=9)


if __name__ == "__main__":
    unittest.main()
