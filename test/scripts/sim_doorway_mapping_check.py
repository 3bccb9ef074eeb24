#!/usr/bin/python3
"""rostest: through a doorway with the mapper running, every grid grows and the robot enters the room."""

import time
import unittest

import rospy
import rostest
from locale_msgs.msg import MapperStatus
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

from locale_test_support import wait_until


class SimDoorwayMapping(unittest.TestCase):
    def test_grids_grow_through_the_doorway(self):
        rospy.init_node("sim_doorway_mapping_check")
        samples, deepest, done = [], [-1e9], []
        rospy.Subscriber("/himm_mapper/status", MapperStatus,
                         lambda m: samples.append({s.name: s.cells_sensed for s in m.sensors}))
        # EB 330's doorway lies on y = 2.4 (world frame); the room is north of it.
        rospy.Subscriber("/ground_truth", Odometry,
                         lambda m: deepest.__setitem__(0, max(deepest[0], m.pose.pose.position.y)))
        rospy.Subscriber("/rome_simulator/exploration_done", Bool, lambda m: done.append(m.data))
        self.assertTrue(wait_until(lambda: done, 150.0, period=0.2), "the exploration did not finish")
        time.sleep(2.0)
        self.assertGreater(len(samples), 5)
        sonar = [s.get("sonar", 0) for s in samples]
        growth_steps = sum(1 for a, b in zip(sonar, sonar[1:]) if b > a)
        self.assertGreaterEqual(growth_steps, 3, "sonar cells over time: %s" % sonar)
        self.assertGreater(sonar[-1], 500)
        self.assertGreater(samples[-1].get("infrared", 0), 30)
        self.assertGreater(deepest[0], 2.4 + 1.0, "the robot went more than 1 m into EB 330")


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "sim_doorway_mapping", SimDoorwayMapping)
