#!/usr/bin/python3
"""rostest: the simulator's front laser on `scan` (181 beams over 180 degrees, frame `laser` on the
base at its mount), no return written as max_range through the open doorway and the windows, and the
HIMM mapper's laser plugin building a map from it."""

import math
import unittest

import rospy
import rostest
import tf2_ros
from locale_msgs.msg import MapperStatus
from sensor_msgs.msg import LaserScan

from locale_test_support import wait_until


class SimLaserMapping(unittest.TestCase):
    def test_scans_frames_and_map(self):
        rospy.init_node("sim_laser_mapping_check")
        scans, status = [], [None]
        rospy.Subscriber("/scan", LaserScan, lambda m: scans.append(m))
        rospy.Subscriber("/himm_mapper/status", MapperStatus, lambda m: status.__setitem__(0, m))
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        self.assertTrue(wait_until(lambda: len(scans) >= 10, 30.0, period=0.1), "no scans on /scan")
        scan = scans[-1]
        self.assertEqual(scan.header.frame_id, "laser")
        self.assertEqual(len(scan.ranges), 181)
        self.assertAlmostEqual(scan.angle_min, -math.pi / 2, places=5)
        self.assertAlmostEqual(scan.angle_max, math.pi / 2, places=5)
        self.assertAlmostEqual(scan.range_max, 30.0, places=3)
        finite = [r for r in scan.ranges if r < scan.range_max]
        self.assertGreater(len(finite), 60, "walls around the doorway")
        self.assertTrue(all(r >= scan.range_min for r in finite))
        # Along the corridor through the glass door at its east end: no return, written as max_range (in
        # some scans a person walking in the corridor stands in the way).
        self.assertTrue(any(r == m.range_max for m in scans for r in m.ranges),
                        "no beam left through the corridor's glass door")
        mount = buffer.lookup_transform("base_link", "laser", rospy.Time(0), rospy.Duration(10.0))
        self.assertAlmostEqual(mount.transform.translation.x, 0.25, places=6)
        self.assertAlmostEqual(mount.transform.translation.z, 0.3, places=6)

        def laser_status():
            s = status[0]
            return next((p for p in s.sensors if p.name == "laser"), None) if s else None

        # More than five scans' beams used, and the grid grown (three scans alone can sense 200 cells).
        self.assertTrue(wait_until(lambda: laser_status() is not None and laser_status().cells_sensed > 200 and
                                   laser_status().readings_used > 1000, 30.0, period=0.2),
                        "the mapper's laser grid did not grow: %s" % laser_status())


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "sim_laser_mapping", SimLaserMapping)
