#!/usr/bin/python3
"""rostest: rome_simulator refuses a bad world, robot or parameter at start and names it."""

import os
import tempfile
import unittest

import rospkg
import rospy
import rostest

from locale_test_support import run_node

ROOT = os.path.join(rospkg.RosPack().get_path("locale_integration_tests"), "..")
WORLD = os.path.join(ROOT, "maps", "eb_floor3.world.yaml")
ROBOT = os.path.join(rospkg.RosPack().get_path("locale_sim"), "config", "rome.yaml")


class SimBadConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_bad_config_check")

    def expect_refused(self, name, params, words):
        code, out = run_node("locale_sim_ros", "rome_simulator", name, params)
        self.assertEqual(code, 1, "rome_simulator %s should exit with 1; output:\n%s" % (name, out))
        for word in words:
            self.assertIn(word, out)

    def test_missing_world(self):
        self.expect_refused("no_world", {"robot_description": ROBOT}, ["/no_world/world", "missing"])

    def test_world_file_not_found(self):
        self.expect_refused("bad_world", {"world": "/nonexistent/floor.yaml", "robot_description": ROBOT},
                            ["/nonexistent/floor.yaml"])

    def test_corrupt_world(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("format_version: 1\nsurfaces: [{id: w, points: [[0, 0]]}]\n")
        try:
            self.expect_refused("corrupt_world", {"world": f.name, "robot_description": ROBOT}, [f.name, "'w'"])
        finally:
            os.unlink(f.name)

    def test_unknown_locale(self):
        self.expect_refused("unknown_locale", {"world": WORLD, "robot_description": ROBOT,
                                               "start_locale": "room_eb999"}, ["room_eb999", "known"])

    def test_negative_rate_factor(self):
        self.expect_refused("bad_rate", {"world": WORLD, "robot_description": ROBOT, "rate_factor": -1.0},
                            ["/bad_rate/rate_factor"])

    def test_start_inside_an_obstacle(self):
        self.expect_refused("in_wall", {"world": WORLD, "robot_description": ROBOT, "start_x": 1.0, "start_y": 2.4},
                            ["inside an obstacle"])


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "sim_bad_config", SimBadConfig)
