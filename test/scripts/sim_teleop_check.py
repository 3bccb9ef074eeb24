#!/usr/bin/python3
"""rostest: rome_teleop's keys drive the simulated robot and work the mapper's services."""

import math
import os
import sys
import time
import unittest

import rospkg
import rospy
import rostest
from locale_msgs.msg import MapperStatus
from nav_msgs.msg import Odometry

from locale_test_support import wait_until

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("locale_sim_ros"), "scripts"))
from rome_teleop import Teleop  # noqa: E402  (the program under test)


def yaw(msg):
    q = msg.pose.pose.orientation
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class SimTeleop(unittest.TestCase):
    def drive(self, teleop, seconds):
        """Keeps the held command alive for `seconds` of simulated time."""
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            teleop.publish()
            time.sleep(0.05)

    def test_keys(self):
        rospy.init_node("sim_teleop_check")
        truth, status = [None], [None]
        rospy.Subscriber("/ground_truth", Odometry, lambda m: truth.__setitem__(0, m))
        rospy.Subscriber("/himm_mapper/status", MapperStatus, lambda m: status.__setitem__(0, m))
        teleop = Teleop()
        wait_until(lambda: truth[0] is not None and teleop.pose is not None, 30.0, period=0.1)
        self.assertIsNotNone(truth[0])
        start = truth[0].pose.pose.position
        start_yaw = yaw(truth[0])

        self.assertEqual(teleop.handle_key("w"), "forward")
        self.drive(teleop, 3.0)
        self.assertEqual(teleop.handle_key(" "), "stop")
        self.drive(teleop, 1.0)
        moved = truth[0].pose.pose.position
        travelled = math.hypot(moved.x - start.x, moved.y - start.y)
        self.assertGreater(travelled, 0.5, "0.3 m/s for 3 s")
        self.assertLess(travelled, 1.2)

        self.assertTrue(teleop.handle_key("q").startswith("90 degrees left"))
        self.drive(teleop, 4.0)
        turned = math.atan2(math.sin(yaw(truth[0]) - start_yaw), math.cos(yaw(truth[0]) - start_yaw))
        self.assertAlmostEqual(turned, math.pi / 2, delta=0.25)

        self.assertIn("drive speed 0.35", teleop.handle_key("+"))
        self.assertIn("23 active", teleop.handle_key("n"))
        self.assertIn("IR off", teleop.handle_key("i"))
        self.assertEqual(teleop.handle_key("m"), "Scan off")
        time.sleep(2.0)
        self.assertFalse(status[0].scanning)
        self.assertEqual(teleop.handle_key("m"), "Scan on")
        message = teleop.handle_key("k", ask=lambda prompt: "teleop_room")
        self.assertRegex(message, r"saved \d+ sensor maps of 'teleop_room'")
        self.assertIn("cleared", teleop.handle_key("r"))
        time.sleep(2.0)
        back = truth[0].pose.pose.position
        self.assertAlmostEqual(back.x, start.x, delta=0.05)
        self.assertAlmostEqual(back.y, start.y, delta=0.05)
        self.assertIn("unknown key", teleop.handle_key("Z"))
        self.assertIn(" | Scan on |", teleop.status())


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "sim_teleop", SimTeleop)
