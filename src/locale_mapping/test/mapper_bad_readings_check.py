#!/usr/bin/python3
"""rostest: NaN, negative, out-of-limits, unknown-frame, stale and duplicated readings are dropped and
counted, a late one (out of order) counted and used; each
plugin's health is on /diagnostics (a silent sensor warns, one whose readings are all NaN is an error); the
staleness rule and the sonar's range limit tuned live (dynamic_reconfigure) act on the next readings."""

import math
import time
import unittest

import threading

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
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
        cls.diagnostics = {}  # status name -> [(receive time, DiagnosticStatus)]
        cls.lock = threading.Lock()
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.lock:
            for status in msg.status:
                cls.diagnostics.setdefault(status.name, []).append((time.time(), status))

    def latest(self, name, since):
        with self.lock:
            after = [s for t, s in self.diagnostics.get(name, []) if t > since]
        return after[-1] if after else None

    def test_reconfigured_live(self):
        from dynamic_reconfigure.client import Client
        r = self.robot
        rospy.ServiceProxy(MAPPER + "/reset", Trigger)()
        timing = Client(MAPPER, timeout=10.0)
        self.assertAlmostEqual(timing.get_configuration(timeout=5.0)["max_reading_age"], 1.0)
        timing.update_configuration({"max_reading_age": 10.0})
        r.sonar(0, 1.0, stamp=rospy.Time.now() - rospy.Duration(5.0))  # stale at 1 s, fresh at 10 s
        self.assertTrue(wait_until(lambda: r.sensor_status("sonar").readings_used == 1),
                        "status: %s" % r.sensor_status("sonar"))
        timing.update_configuration({"max_reading_age": 1.0})
        r.sonar(0, 1.0, stamp=rospy.Time.now() - rospy.Duration(5.0))
        self.assertTrue(wait_until(lambda: r.sensor_status("sonar").rejected_stale == 1))
        # The sonar's range limit: an echo beyond it only clears.
        rospy.ServiceProxy(MAPPER + "/reset", Trigger)()
        limits = Client(MAPPER + "/sonar", timeout=10.0)
        limits.update_configuration({"range_limit": 0.4})
        for _ in range(3):
            r.sonar(0, 0.6)
            time.sleep(0.02)
        self.assertTrue(wait_until(lambda: r.sensor_status("sonar").readings_used == 3))
        self.assertTrue(wait_until(lambda: sensed_cells(r.grids.get("sonar")).get((53, 50)) == occupancy(1)))
        self.assertNotIn((55, 50), sensed_cells(r.grids["sonar"]), "no hit beyond the limit")
        limits.update_configuration({"range_limit": 0.0})
        r.sonar(0, 0.6)
        self.assertTrue(wait_until(lambda: sensed_cells(r.grids.get("sonar")).get((55, 50)) == occupancy(3)))
        rospy.ServiceProxy(MAPPER + "/reset", Trigger)()

    def test_diagnostics_say_which_sensor_is_unwell(self):
        r = self.robot
        start = time.time()
        while time.time() < start + 2.5:  # the sonar's readings all NaN for more than two periods
            r.sonar(0, float("nan"))
            time.sleep(0.05)
        sonar = self.latest("himm_mapper: sonar", start + 1.2)
        self.assertIsNotNone(sonar, "no sonar status on /diagnostics: %s" % list(self.diagnostics))
        self.assertEqual(sonar.level, DiagnosticStatus.ERROR, sonar)
        self.assertIn("NaN ranges", sonar.message)
        values = {v.key: v.value for v in sonar.values}
        self.assertGreater(int(values["rejected: NaN ranges"]), 5, values)
        self.assertEqual(values["type"], "locale_mapping::SonarPlugin")
        infrared = self.latest("himm_mapper: infrared", start + 1.2)
        self.assertEqual(infrared.level, DiagnosticStatus.WARN)
        self.assertEqual(infrared.message, "no readings")
        healthy = time.time()
        while time.time() < healthy + 2.5:  # good readings again
            r.sonar(0, 0.6)
            time.sleep(0.05)
        sonar = self.latest("himm_mapper: sonar", healthy + 1.2)
        self.assertEqual(sonar.level, DiagnosticStatus.OK, sonar)
        self.assertEqual(sonar.message, "readings arriving")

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


    def test_duplicates_dropped_and_late_messages_used(self):
        r = self.robot
        rospy.ServiceProxy(MAPPER + "/reset", Trigger)()
        self.assertTrue(wait_until(lambda: r.sensor_status("sonar").readings_used == 0))
        stamp = rospy.Time.now()
        r.sonar(0, 0.6, stamp=stamp)
        r.sonar(0, 0.6, stamp=stamp)  # the same message again: +3 once, not twice
        r.sonar(0, 0.6, stamp=stamp - rospy.Duration(0.2))  # late but fresh: placed where the robot was then
        r.sonar(1, 0.6, stamp=stamp)  # another frame may share the stamp

        def counted():
            s = r.sensor_status("sonar")
            return s.readings_used == 3 and s.rejected_duplicate == 1
        self.assertTrue(wait_until(counted), "status: %s" % r.sensor_status("sonar"))
        s = r.sensor_status("sonar")
        self.assertEqual(s.out_of_order, 1)
        self.assertEqual(s.clock_jumps, 0)
        self.assertTrue(wait_until(lambda: sensed_cells(r.grids.get("sonar")).get((55, 50)) == occupancy(6)),
                        "two readings on the hit cell: %s" % sensed_cells(r.grids.get("sonar")).get((55, 50)))
        rospy.ServiceProxy(MAPPER + "/reset", Trigger)()


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_bad_readings", MapperBadReadings)
