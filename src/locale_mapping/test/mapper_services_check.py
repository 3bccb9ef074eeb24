#!/usr/bin/python3
"""rostest: set_scanning, save_locale_maps (files checked against the published grid) and reset."""

import os
import shutil
import time
import unittest

import numpy as np
import rospy
import rostest
import yaml
from PIL import Image
from locale_msgs.srv import GetLocaleFeatures, SaveLocaleMaps
from std_srvs.srv import SetBool, Trigger

from locale_test_support import wait_until
from mapper_test_support import MAPPER, TestRobot, occupancy, sensed_cells


class MapperServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mapper_services_check")
        cls.robot = TestRobot()
        cls.robot.publish_tf()
        assert cls.robot.wait_for_mapper(), "himm_mapper did not subscribe"
        for name in ("set_scanning", "save_locale_maps", "reset", "locale_features"):
            rospy.wait_for_service(MAPPER + "/" + name, timeout=10.0)
        cls.set_scanning = rospy.ServiceProxy(MAPPER + "/set_scanning", SetBool)
        cls.save = rospy.ServiceProxy(MAPPER + "/save_locale_maps", SaveLocaleMaps)
        cls.reset = rospy.ServiceProxy(MAPPER + "/reset", Trigger)
        cls.features = rospy.ServiceProxy(MAPPER + "/locale_features", GetLocaleFeatures)
        cls.directory = rospy.get_param(MAPPER + "/save_directory")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.directory, ignore_errors=True)

    def test_scan_save_reset(self):
        r = self.robot
        # Scan off: readings are counted as ignored and change nothing.
        self.assertTrue(self.set_scanning(False).success)
        for _ in range(3):
            r.sonar(0, 0.6)
        self.assertTrue(wait_until(lambda: r.sensor_status("sonar").ignored_not_scanning == 3))
        self.assertFalse(r.status.scanning)
        self.assertEqual(sensed_cells(r.grids.get("sonar")), {})

        # Scan on: two readings give 3 + 3 = 6 on cell (55, 50).
        self.assertTrue(self.set_scanning(True).success)
        r.sonar(0, 0.6)
        time.sleep(0.05)
        r.sonar(0, 0.6)
        self.assertTrue(wait_until(lambda: sensed_cells(r.grids.get("sonar")).get((55, 50)) == occupancy(6)))
        published = r.grids["sonar"]

        result = self.save("room_a")
        self.assertTrue(result.success, result.message)
        self.assertEqual(len(result.files), 8)
        self.assertTrue(result.files[-1].endswith("room_a.yaml"), "manifest last")
        for path in result.files:
            self.assertTrue(os.path.isfile(path), path)
        self.assertFalse([f for f in os.listdir(self.directory) if ".partial-" in f], "temporary files left")

        manifest = yaml.safe_load(open(os.path.join(self.directory, "room_a.yaml")))
        self.assertEqual([f["sensor"] for f in manifest["frames"]], ["sonar", "infrared", "bumper"])
        self.assertEqual((manifest["width"], manifest["height"], manifest["resolution"]), (100, 100, 0.2))

        # The map_server frame holds the published occupancy values, row 0 at the top (255: never sensed).
        pgm = np.array(Image.open(os.path.join(self.directory, "room_a_sonar.pgm")), dtype=np.int16)
        expected = np.flipud(np.array(published.data, dtype=np.int16).reshape(100, 100))
        expected[expected < 0] = 255
        np.testing.assert_array_equal(pgm, expected)
        frame_yaml = yaml.safe_load(open(os.path.join(self.directory, "room_a_sonar.yaml")))
        self.assertEqual(frame_yaml["mode"], "raw")
        self.assertEqual(frame_yaml["origin"], [-10, -10, 0])

        # The multi-frame image holds raw certainty values.
        tiff = Image.open(os.path.join(self.directory, "room_a.tiff"))
        self.assertEqual(tiff.n_frames, 3)
        sonar_frame = np.array(tiff)
        self.assertEqual(sonar_frame[99 - 50, 55], 6)
        self.assertEqual(sonar_frame[99 - 50, 54], 1)
        self.assertEqual(int((sonar_frame > 0).sum()), 4)

        # The feature vector of the current grids and of the saved set are the same; this test robot
        # has no vision plugin, so its vision features are 0 and flagged.
        current = self.features("", "", [], False)
        self.assertTrue(current.success, current.message)
        self.assertEqual(len(current.names), 24)
        self.assertEqual(current.names[0], "mu00_S")
        self.assertEqual(current.values[0], 9, "mu00_S: three cleared cells at CV 1 and the hit cell at CV 6")
        self.assertEqual(list(current.empty_sensors), ["vision", "infrared"])
        saved_features = self.features("room_a", "", [], False)
        self.assertTrue(saved_features.success, saved_features.message)
        self.assertEqual(list(saved_features.values), list(current.values))
        missing = self.features("no_such_map", "", [], False)
        self.assertFalse(missing.success)
        self.assertIn("no_such_map.yaml", missing.message)

        # A bad name is refused with a message naming it, and nothing is written.
        bad = self.save("../escape")
        self.assertFalse(bad.success)
        self.assertIn("../escape", bad.message)
        self.assertFalse(os.path.exists(os.path.join(os.path.dirname(self.directory), "escape.yaml")))

        # Reset clears grids and counters; saving again replaces the earlier maps whole.
        self.assertTrue(self.reset().success)
        self.assertTrue(wait_until(lambda: sensed_cells(r.grids.get("sonar")) == {} and
                                     r.sensor_status("sonar").readings_used == 0))
        self.assertTrue(self.save("room_a").success)
        self.assertEqual(int((np.array(Image.open(os.path.join(self.directory, "room_a.tiff"))) > 0).sum()), 0)


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_services", MapperServices)
