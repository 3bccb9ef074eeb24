"""Learning odometry's heading drift from the walls' fixes (locale_delivery.odometry_drift)."""

import math
import os
import random
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))

from locale_delivery.geometry import local_point, turned_about  # noqa: E402
from locale_delivery.odometry_drift import HeadingDrift  # noqa: E402

PER_METRE, PER_RADIAN = math.radians(0.2), -0.01  # what the robot's odometry truly does


def loop(drift, legs, rng, noise=math.radians(0.3)):
    """Drives legs of (distance, turn before it); after each leg a wall fixes the heading (with noise).
    Returns the errors the fixes found (what the prediction missed)."""
    missed = []
    for distance, turn in legs:
        given = drift.moved(0.0, turn)
        for _ in range(10):
            given += drift.moved(distance / 10, 0.0)
        true = PER_METRE * distance + PER_RADIAN * turn
        residual = true - given + rng.gauss(0.0, noise)
        drift.fixed(residual)
        missed.append(abs(true - given))
    return missed


class HeadingDriftTest(unittest.TestCase):
    LEGS = [(9.5, math.pi / 2), (2.0, math.pi / 2), (7.0, -math.pi / 2), (3.0, math.pi), (4.0, -math.pi / 2)]

    def test_nothing_learned_nothing_predicted(self):
        drift = HeadingDrift()
        self.assertEqual(drift.moved(5.0, 1.0), 0.0)

    def test_the_rates_are_learned_from_a_few_rooms_of_fixes(self):
        rng = random.Random(2)
        drift = HeadingDrift()
        first = loop(drift, self.LEGS, rng)
        for _ in range(3):
            last = loop(drift, self.LEGS, rng)
        self.assertAlmostEqual(drift.per_metre, PER_METRE, delta=math.radians(0.05))
        self.assertAlmostEqual(drift.per_radian, PER_RADIAN, delta=0.004)
        self.assertLess(sum(last), 0.5 * sum(first))  # the fixes find less and less to put right

    def test_a_fix_after_too_little_motion_is_no_sample_and_rates_stay_bounded(self):
        drift = HeadingDrift()
        drift.moved(0.2, 0.1)
        drift.fixed(math.radians(3.0))
        self.assertEqual(drift.samples, [])
        for _ in range(10):  # a wall misread again and again: 20 degrees over 2 m
            drift.moved(2.0, 0.0)
            drift.fixed(math.radians(20.0))
        self.assertLessEqual(drift.per_metre, math.radians(1.0))

    def test_restart_forgets_the_stretch_not_the_rates(self):
        rng = random.Random(4)
        drift = HeadingDrift()
        for _ in range(4):
            loop(drift, self.LEGS, rng)
        rates = (drift.per_metre, drift.per_radian)
        drift.moved(3.0, 1.0)
        drift.restart()
        self.assertEqual((drift.distance, drift.turned, drift.predicted), (0.0, 0.0, 0.0))
        self.assertEqual((drift.per_metre, drift.per_radian), rates)


class TurnedAboutTest(unittest.TestCase):
    def test_the_point_keeps_its_place_in_the_frame_which_turns_about_it(self):
        frame, robot = (25.35, 2.4, 0.1), (30.1, 4.0)
        turned = turned_about(frame, robot[0], robot[1], math.radians(2.0))
        self.assertAlmostEqual(turned[2], 0.1 + math.radians(2.0))
        for a, b in zip(local_point(frame, *robot), local_point(turned, *robot)):
            self.assertAlmostEqual(a, b)
        self.assertAlmostEqual(math.dist(frame[:2], robot), math.dist(turned[:2], robot))
        self.assertGreater(math.dist(frame[:2], turned[:2]), 0.1)  # 5 m off, the origin moved round it

if __name__ == "__main__":
    unittest.main()
