"""The memory of what the IR detectors saw below the sonar plane (locale_delivery.low_obstacles), fed by a
ring of 8 binary detectors ray-cast against a table: a robot stopped beside the table must not start a
leg through it, and may drive along or away from it."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))

from locale_delivery.geometry import segment_distance  # noqa: E402
from locale_delivery.low_obstacles import LowObstacles  # noqa: E402

NEAR, FAR, RADIUS = 0.4, 1.1, 0.3  # the detectors' reach from the centre (ring 0.3 m, 0.1 to 0.8 m beyond)


def ray_hits_box(x, y, a, near, far, box):
    """Whether the ray from (x, y) along angle a meets the box (x0, y0, x1, y1) between near and far."""
    x0, y0, x1, y1 = box
    c, s = math.cos(a), math.sin(a)
    t0, t1 = near, far
    for p, d, lo, hi in ((x, c, x0, x1), (y, s, y0, y1)):
        if abs(d) < 1e-12:
            if not lo <= p <= hi:
                return False
            continue
        ta, tb = sorted(((lo - p) / d, (hi - p) / d))
        t0, t1 = max(t0, ta), min(t1, tb)
    return t0 <= t1


def drive(low, start, end, box, step=0.05, still=3):
    """Drives from start to end (x, y), the ring reading at every step and `still` times more at the end."""
    yaw = math.atan2(end[1] - start[1], end[0] - start[0])
    n = max(1, int(round(math.dist(start, end) / step)))
    for k in range(n + 1 + still):
        k = min(k, n)
        pose = (start[0] + (end[0] - start[0]) * k / n, start[1] + (end[1] - start[1]) * k / n, yaw)
        low.add_footprint(pose, RADIUS)
        for j in range(8):
            bearing = 2 * math.pi * j / 8
            low.add(pose, bearing, NEAR, FAR, ray_hits_box(pose[0], pose[1], pose[2] + bearing, NEAR, FAR, box))


TABLE = (-1.0, 0.4, 3.0, 1.2)  # its near edge 0.4 m left of the robot's path along y = 0


class SegmentDistanceTest(unittest.TestCase):
    def test_distances(self):
        self.assertAlmostEqual(segment_distance((0.5, 1.0), (0.0, 0.0), (1.0, 0.0)), 1.0)
        self.assertAlmostEqual(segment_distance((2.0, 0.0), (0.0, 0.0), (1.0, 0.0)), 1.0)   # past the end
        self.assertAlmostEqual(segment_distance((-3.0, 4.0), (0.0, 0.0), (1.0, 0.0)), 5.0)  # before the start
        self.assertAlmostEqual(segment_distance((3.0, 4.0), (0.0, 0.0), (0.0, 0.0)), 5.0)   # a point


class LowObstaclesTest(unittest.TestCase):
    def setUp(self):
        self.low = LowObstacles()
        drive(self.low, (0.0, 0.0), (1.0, 0.0), TABLE)  # along the table, stopped at (1, 0)

    def test_obstacle_cells_lie_on_the_table_or_in_the_detectors_blind_band(self):
        points = self.low.points
        self.assertTrue(points)
        for x, y in points:
            self.assertGreaterEqual(y, RADIUS - 0.03, (x, y))  # never inside where the footprint was
        self.assertTrue(any(y > TABLE[1] for _, y in points))  # the table itself

    def test_a_leg_into_the_table_is_blocked(self):
        for goal in ((1.5, 2.0), (0.5, 2.0), (2.0, 1.0)):  # up through the table, up-left, up-right across it
            self.assertIsNotNone(self.low.blocking((1.0, 0.0), goal, 0.2, reach=0.5), goal)

    def test_legs_along_or_away_from_the_table_are_clear(self):
        for goal in ((2.5, 0.0), (-1.5, -0.05), (1.0, -2.0), (2.0, -1.0)):  # on, back along it, away
            self.assertIsNone(self.low.blocking((1.0, 0.0), goal, 0.2, reach=0.5), goal)

    def test_space_seen_clear_before_a_table_came_into_reach_is_free(self):
        low = LowObstacles()
        drive(low, (0.0, 0.0), (1.2, 0.0), (2.0, -1.0, 3.0, 1.0))  # straight at a table, stopped 0.8 m short
        self.assertTrue(low.points)
        self.assertTrue(all(x > 1.75 for x, _ in low.points), min(low.points))  # not the 0.55 m before it
        self.assertIsNotNone(low.blocking((1.2, 0.0), (4.0, 0.0), 0.2))
        self.assertIsNone(low.blocking((1.2, 0.0), (4.0, 0.0), 0.2, reach=0.5))  # the table beyond the reach
        self.assertIsNone(low.blocking((1.2, 0.0), (1.2, 3.0), 0.2, reach=0.5))  # to the side: clear

    def test_a_lone_detection_is_not_an_obstacle(self):
        low = LowObstacles()
        low.add((0.0, 0.0, 0.0), 0.0, NEAR, FAR, True)  # a false detection: one reading
        self.assertEqual(low.points, [])
        low.add((0.0, 0.0, 0.0), 0.0, NEAR, FAR, True)
        self.assertTrue(low.points)
        low.clear()
        self.assertIsNone(low.blocking((0.0, 0.0), (5.0, 5.0), 1.0))


if __name__ == "__main__":
    unittest.main()
