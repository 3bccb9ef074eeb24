#!/usr/bin/python3
"""rostest: NaN, negative, out-of-limits, unknown-frame and stale readings are dropped and counted."""

import math
import time
import unittest

import rospy
import rostest
from std_srvs.srv import Trigger

from locale_test_support import wait_until
from mapper_test_support import MAPPER, TestRobot, cell, occupancy, sensed_cells


class MapperBadReadings(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mapper_bad_readings_check")
        cls.robot = TestRobot()
        cls.robot.publish_tf()
        assert cls.robot.wait_for_mapper(), "himm_mapper did not subscribe"

    def test_bad_readings_are_counted_and_good_ones_land(self):
        r = self.robot
        for _ in range(3):
            r.sonar(0, float("nan"))
        r.sonar(0, -0.5)
        r.sonar(0, -2.0)
        r.sonar(0, 0.01)    # below min_range 0.15
        r.sonar(0, 12.0)    # above max_range 10
        r.sonar(0, 1.0, frame="no_such_frame")
        r.sonar(0, 1.0, frame="")
        r.sonar(0, 1.0, stamp=rospy.Time.now() - rospy.Duration(5.0))
        r.sonar(0, 1.0, stamp=rospy.Time.now() + rospy.Duration(5.0))
        r.sonar(0, 1.0, stamp=rospy.Time(0))
        for _ in range(4):  # good: +3 four times on cell (55, 50)
            r.sonar(0, 0.6)
            time.sleep(0.02)
        r.sonar(1, math.inf)  # REP-117 no echo: accepted, only clears

        def counted():
            s = r.sensor_status("sonar")
            return s is not None and s.readings_used == 5 and s.rejected_unknown_frame == 2
        self.assertTrue(wait_until(counted), "status: %s" % r.sensor_status("sonar"))
        s = r.sensor_status("sonar")
        self.assertEqual(s.rejected_nan, 3)
        self.assertEqual(s.rejected_negative, 2)
        self.assertEqual(s.rejected_out_of_limits, 2)
        self.assertEqual(s.rejected_unknown_frame, 2)
        self.assertEqual(s.rejected_stale, 3)
        self.assertEqual(s.rejected_no_transform, 0)
        self.assertEqual(s.readings_used, 5)

        self.assertTrue(wait_until(lambda: sensed_cells(r.grids.get("sonar")).get((55, 50)) == occupancy(12)))
        grid = r.grids["sonar"]
        self.assertEqual(cell(grid, 54, 50), occupancy(1))
        self.assertEqual(cell(grid, 56, 50), -1, "no bad reading reached past the good hit cell")
        self.assertEqual(cell(grid, 50, 60), occupancy(1), "the +Inf reading cleared its axis")
        self.assertEqual(cell(grid, 50, 99), occupancy(1), "... up to the grid's edge")

        # The node is still alive and answering.
        rospy.wait_for_service(MAPPER + "/reset", timeout=5.0)
        self.assertTrue(rospy.ServiceProxy(MAPPER + "/reset", Trigger)().success)
        self.assertTrue(wait_until(lambda: r.sensor_status("sonar").rejected_nan == 0 and
                                     sensed_cells(r.grids.get("sonar")) == {}))


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_bad_readings", MapperBadReadings)
