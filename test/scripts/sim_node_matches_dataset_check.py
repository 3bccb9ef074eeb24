#!/usr/bin/python3
"""rostest: the same run through the ROS nodes and through build_dataset gives the same maps."""

import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
import yaml
import rospy
import rostest
from PIL import Image
from locale_msgs.msg import MapperStatus
from locale_msgs.srv import SaveLocaleMaps
from std_msgs.msg import Bool

from locale_test_support import tool as locale_tool, wait_until


def frames(directory, name):
    """{sensor: frame} of a saved locale map, by its manifest."""
    manifest = yaml.safe_load(open(os.path.join(directory, name + ".yaml")))
    image = Image.open(os.path.join(directory, manifest["multi_frame_image"]))
    out = {}
    for k, frame in enumerate(manifest["frames"]):
        image.seek(k)
        out[frame["sensor"]] = np.array(image)
    return out


class SimNodeMatchesDataset(unittest.TestCase):
    def test_same_maps(self):
        rospy.init_node("sim_node_matches_dataset_check")
        locale, run, seed = rospy.get_param("~locale"), rospy.get_param("~run"), rospy.get_param("~seed")
        used, done = [], []
        rospy.Subscriber("/himm_mapper/status", MapperStatus,
                         lambda m: used.append(sum(s.readings_used for s in m.sensors)))
        rospy.Subscriber("/rome_simulator/exploration_done", Bool, lambda m: done.append(m.data))
        self.assertTrue(wait_until(lambda: done, 200.0, period=0.2), "the exploration did not finish")
        # Wait until the mapper has inserted everything (its count stops changing).
        wait_until(lambda: len(used) >= 3 and used[-1] == used[-3] and used[-1] > 0, 60.0, period=0.5)
        rospy.wait_for_service("/himm_mapper/save_locale_maps", timeout=10)
        saved = rospy.ServiceProxy("/himm_mapper/save_locale_maps", SaveLocaleMaps)("node_run")
        self.assertTrue(saved.success, saved.message)

        out = tempfile.mkdtemp(prefix="sim_node_matches_dataset_")
        try:
            tool = locale_tool("locale_sim", "build_dataset")
            subprocess.run([tool, "--world", rospy.get_param("~world"), "--robot", rospy.get_param("~robot_description"),
                            "--out", out, "--runs", str(run + 1), "--seed", str(seed), "--jobs", "1",
                            "--locales", locale], check=True, capture_output=True)
            node_frames = frames(os.path.dirname(saved.files[-1]), "node_run")
            dataset_frames = frames(os.path.join(out, locale), "%s_run%02d" % (locale, run))
            # Sonar, IR and bumper must be identical. The vision map takes its speed from the 50 Hz odom
            # topic rather than from the simulator's step, so it is not identical (see the README).
            self.assertTrue({"sonar", "infrared", "bumper"} <= set(node_frames), sorted(node_frames))
            for name in ("sonar", "infrared", "bumper"):
                a, b = node_frames[name], dataset_frames[name]
                differing = int((a != b).sum())
                self.assertGreater(int((b > 0).sum()) if name != "bumper" else 1, 0)
                self.assertEqual(differing, 0, "%s: %d of %d cells differ (node %d sensed, dataset %d sensed)" % (
                    name, differing, a.size, int((a > 0).sum()), int((b > 0).sum())))
        finally:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "sim_node_matches_dataset", SimNodeMatchesDataset)
