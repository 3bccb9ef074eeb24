#!/usr/bin/python3
"""rostest: himm_mapper refuses bad parameters at start, exits non-zero and names the parameter."""

import unittest

import rospy
import rostest

from locale_test_support import run_node

GOOD = {
    "plugins": [{"name": "sonar", "type": "locale_mapping::SonarPlugin"}],
    "sonar": {"topics": ["sonar/0"]},
}


def run_mapper(name, params, timeout=20.0):
    return run_node("locale_mapping", "himm_mapper", name, params, timeout)


class MapperBadConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mapper_bad_config_check")

    def expect_refused(self, name, params, words):
        code, out = run_mapper(name, params)
        self.assertEqual(code, 1, "mapper %s should exit with 1; output:\n%s" % (name, out))
        for word in words:
            self.assertIn(word, out)

    def test_negative_resolution(self):
        self.expect_refused("bad_resolution", dict(GOOD, resolution=-0.2), ["resolution"])

    def test_missing_plugins(self):
        self.expect_refused("no_plugins", {}, ["/no_plugins/plugins", "missing"])

    def test_unknown_plugin_type(self):
        self.expect_refused("unknown_type", {"plugins": [{"name": "x", "type": "locale_mapping::LidarPlugin"}],
                                             "x": {"topics": ["scan"]}}, ["locale_mapping::LidarPlugin"])

    def test_plugin_without_topics(self):
        self.expect_refused("no_topics", {"plugins": GOOD["plugins"]}, ["/no_topics/sonar/topics"])

    def test_increment_out_of_range(self):
        self.expect_refused("bad_increment", {
            "plugins": [{"name": "ir", "type": "locale_mapping::InfraredPlugin"}],
            "ir": {"topics": ["ir/0"], "detection_increment": 20}}, ["/bad_increment/ir/detection_increment"])

    def test_laser_beam_step_below_one(self):
        self.expect_refused("bad_beam_step", {
            "plugins": [{"name": "laser", "type": "locale_mapping::LaserPlugin"}],
            "laser": {"topics": ["scan"], "beam_step": 0}}, ["/bad_beam_step/laser/beam_step"])

    def test_good_config_keeps_running(self):
        code, out = run_mapper("good_mapper", GOOD, timeout=5.0)
        self.assertIsNone(code, "a good configuration must keep running; output:\n%s" % out)


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_bad_config", MapperBadConfig)
