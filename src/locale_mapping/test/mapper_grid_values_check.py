#!/usr/bin/python3
"""rostest: readings of known geometry give hand-computed cells in the mapper's published grids."""

import math
import time
import unittest

import rospy
import rostest

from locale_test_support import wait_until
from mapper_test_support import TestRobot, cell, occupancy, sensed_cells


class MapperGridValues(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mapper_grid_values_check")
        cls.robot = TestRobot()
        cls.robot.publish_tf()
        assert cls.robot.wait_for_mapper(), "himm_mapper did not subscribe"

    def test_sonar_ray_starts_at_the_transducer(self):
        # sonar_0 at (0.5, 0.1) facing +x, range 0.6: ends at (1.1, 0.1) = cell 55.
        # Three readings: cells 52..54 stay at 1, cell 55 gets 3 + 3 + 3 = 9.
        # sonar_1 at (0.1, 0.5) facing +y, range 1.0: ends at (0.1, 1.5) = row 57; cells 52..56 at 1, 57 at 3.
        for _ in range(3):
            self.robot.sonar(0, 0.6)
            time.sleep(0.02)
        self.robot.sonar(1, 1.0)
        expected = {(52, 50): 1, (53, 50): 1, (54, 50): 1, (55, 50): 9,
                    (50, 52): 1, (50, 53): 1, (50, 54): 1, (50, 55): 1, (50, 56): 1, (50, 57): 3}
        expected = {k: occupancy(v) for k, v in expected.items()}
        ok = wait_until(lambda: sensed_cells(self.robot.grids.get("sonar")) == expected)
        self.assertTrue(ok, "sonar grid holds %s" % sensed_cells(self.robot.grids.get("sonar")))
        grid = self.robot.grids["sonar"]
        self.assertEqual(cell(grid, 50, 50), -1, "the robot centre is not on any ray")
        self.assertEqual(grid.header.frame_id, "odom")
        self.assertAlmostEqual(grid.info.resolution, 0.2, places=6)

    def test_infrared_line_and_bumper_contact(self):
        # ir_0 at (-0.3, 0.1) facing -x, line from 0.05 m to 0.45 m: (-0.35, 0.1) .. (-0.75, 0.1),
        # cells 48, 47, 46 of row 50. Two detections (-Inf): each of them 1 + 1 = 2.
        self.robot.infrared(-math.inf)
        self.robot.infrared(-math.inf)
        # bumper_front contact point (0.1, -0.22) = cell (50, 48): two contacts give 6, a release nothing.
        self.robot.bumper(True)
        self.robot.bumper(True)
        self.robot.bumper(False)
        ir_expected = {(46, 50): occupancy(2), (47, 50): occupancy(2), (48, 50): occupancy(2)}
        bumper_expected = {(50, 48): occupancy(6)}
        grids = self.robot.grids
        ok = wait_until(lambda: sensed_cells(grids.get("infrared")) == ir_expected and
                                   sensed_cells(grids.get("bumper")) == bumper_expected)
        self.assertTrue(ok, "infrared holds %s, bumper %s" % (sensed_cells(grids.get("infrared")),
                                                               sensed_cells(grids.get("bumper"))))
        self.assertTrue(wait_until(
            lambda: self.robot.sensor_status("bumper") is not None and
            self.robot.sensor_status("bumper").readings_used == 3))


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_grid_values", MapperGridValues)
