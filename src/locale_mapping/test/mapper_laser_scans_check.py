#!/usr/bin/python3
"""rostest: the laser plugin takes every beam_step-th beam of a LaserScan as a narrow range reading on
its own axis (the sonar's HIMM rule), places it with tf at the beam's own time, and counts bad beams."""

import math
import unittest

import rospy
import rostest
import tf2_ros
from locale_msgs.msg import MapperStatus
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan

from locale_test_support import wait_until
from mapper_test_support import MAPPER, occupancy, sensed_cells, transform


class MapperLaserScans(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mapper_laser_scans_check")
        cls.grid, cls.status = None, None
        rospy.Subscriber(MAPPER + "/laser/grid", OccupancyGrid, lambda m: setattr(cls, "grid", m))
        rospy.Subscriber(MAPPER + "/status", MapperStatus, lambda m: setattr(cls, "status", m))
        cls.scans = rospy.Publisher("/front_laser/scan", LaserScan, queue_size=10)  # the launch renames scan
        # The robot at (0.1, 0.1) of odom (cell 50, 50), the scanner at its centre facing +x.
        cls.static_tf = tf2_ros.StaticTransformBroadcaster()
        cls.static_tf.sendTransform([transform("odom", "base_link", 0.1, 0.1, 0.0),
                                     transform("base_link", "laser", 0.0, 0.0, 0.0)])
        wait_until(lambda: cls.scans.get_num_connections() > 0 and cls.status is not None, 30.0)

    def laser_status(self):
        return next((s for s in self.status.sensors if s.name == "laser"), None) if self.status else None

    def test_every_second_beam_on_its_own_axis(self):
        # Beams every 45 degrees from -90; beam_step 2 takes -90 (0.6 m), 0 (1.0 m), 90 (0.4 m) and 180
        # (NaN: rejected, counted). The beams between (1.5 m each) would mark diagonal cells if taken.
        scan = LaserScan(angle_min=-math.pi / 2, angle_max=math.pi, angle_increment=math.pi / 4,
                         range_min=0.05, range_max=8.0,
                         ranges=[0.6, 1.5, 1.0, 1.5, 0.4, 1.5, float("nan")])
        scan.header.frame_id, scan.header.stamp = "laser", rospy.Time.now()
        self.scans.publish(scan)
        # Each ray's cells from the scanner's own (50, 50) on: -1 each (sensed: 1), +3 at its end.
        expected = {(50, 50): 1, (50, 49): 1, (50, 48): 1, (50, 47): 3,
                    (51, 50): 1, (52, 50): 1, (53, 50): 1, (54, 50): 1, (55, 50): 3,
                    (50, 51): 1, (50, 52): 3}
        expected = {k: occupancy(v) for k, v in expected.items()}
        self.assertTrue(wait_until(lambda: sensed_cells(self.grid) == expected),
                        "laser grid holds %s" % sensed_cells(self.grid))
        self.assertTrue(wait_until(lambda: self.laser_status() is not None and
                                        self.laser_status().readings_used == 3 and
                                        self.laser_status().rejected_nan == 1),
                        "status %s" % self.laser_status())

    def test_a_scan_without_angles_is_refused_by_frame(self):
        scan = LaserScan(angle_min=0.0, angle_increment=float("nan"), range_min=0.05, range_max=8.0,
                         ranges=[1.0, 1.0])
        scan.header.frame_id, scan.header.stamp = "laser", rospy.Time.now()
        self.scans.publish(scan)
        self.assertTrue(wait_until(lambda: self.laser_status() is not None and
                                        self.laser_status().rejected_bad_input >= 1))


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_laser_scans", MapperLaserScans)
