#!/usr/bin/python3
"""rostest: ROS time going back, as `rosbag play --clock --loop` makes it at every loop. The test writes a
bag of 3 s (the test robot's tf, 10 sonar readings a second, stamped from 100 s) and plays it looping;
the mapper counts each jump (status and /diagnostics), keeps its grid, and uses the readings of every
loop: none refused as a duplicate of the loop before, none left without a transform (tf2's listener
clears its buffer at the jump), the hit cell at the HIMM ceiling."""

import math
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rosbag
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import Range
from tf2_msgs.msg import TFMessage

from locale_test_support import wait_until
from mapper_test_support import MAPPER, TestRobot, occupancy, sensed_cells, transform

BAG_START = 100.0
BAG_SECONDS = 3.0


def write_bag(path):
    """The test robot standing still, sonar_0 hearing a wall 0.6 m ahead: tf at 20 Hz, sonar at 10 Hz."""
    mounts = [("base_link", "sonar_0", 0.4, 0.0, 0.0), ("base_link", "sonar_1", 0.0, 0.4, math.pi / 2),
              ("base_link", "ir_0", -0.4, 0.0, math.pi), ("base_link", "bumper_front", 0.0, -0.32, -math.pi / 2)]
    with rosbag.Bag(path, "w") as bag:
        start = rospy.Time.from_sec(BAG_START)
        statics = [transform(*m, stamp=start) for m in mounts]
        bag.write("/tf_static", TFMessage(transforms=statics), start)
        for k in range(int(BAG_SECONDS * 20)):
            stamp = start + rospy.Duration(k * 0.05)
            odom = transform("odom", "base_link", 0.1, 0.1, 0.0, stamp=stamp)
            bag.write("/tf", TFMessage(transforms=[odom]), stamp)
            if k % 2 == 1:
                msg = Range(radiation_type=Range.ULTRASOUND, field_of_view=math.radians(30), min_range=0.15,
                            max_range=10.0, range=0.6)
                msg.header.frame_id, msg.header.stamp = "sonar_0", stamp
                bag.write("/sonar/0", msg, stamp)


class MapperClockJump(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mapper_clock_jump_check")
        cls.tmp = tempfile.mkdtemp(prefix="mapper_clock_jump_")
        cls.bag = os.path.join(cls.tmp, "standing.bag")
        write_bag(cls.bag)
        cls.robot = TestRobot()
        cls.diagnostics = []
        cls.lock = threading.Lock()
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.lock:
            cls.diagnostics += [s for s in msg.status if s.name == "himm_mapper: sonar"]

    def test_every_loop_mapped_and_each_jump_counted(self):
        self.assertTrue(wait_until(lambda: self.robot.status is not None, 30.0), "no mapper status")
        play = subprocess.Popen(["rosbag", "play", "--clock", "--loop", "-q", self.bag],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        try:
            s = lambda: self.robot.sensor_status("sonar")
            self.assertTrue(wait_until(lambda: s() is not None and s().clock_jumps >= 2, 60.0),
                            "status: %s" % s())
            used = s().readings_used
            # Each loop of 3 s gives 30 readings; the ones of a loop cut by the jump may be dropped.
            self.assertGreaterEqual(used, 40, s())
            self.assertTrue(wait_until(lambda: s().readings_used >= used + 20, 30.0), "the next loop's readings: %s" % s())
        finally:
            play.terminate()
            play.wait(timeout=10)
        status = s()
        self.assertEqual(status.rejected_duplicate, 0, "a loop's readings are not the last loop's duplicates")
        self.assertEqual(status.rejected_no_transform, 0, status)
        self.assertEqual(status.rejected_unknown_frame, 0, status)
        # A reading of the loop before can arrive just after the jump, stamped ahead of the clock: stale.
        self.assertLessEqual(status.rejected_stale, 2 * status.clock_jumps, status)
        self.assertEqual(sensed_cells(self.robot.grids.get("sonar")).get((55, 50)), occupancy(15),
                         "the grid kept over the jumps")
        with self.lock:
            said = [{v.key: v.value for v in d.values} for d in self.diagnostics]
        self.assertTrue(any(int(v.get("ROS time went back, since reset", 0)) >= 1 for v in said),
                        "the jumps on /diagnostics: %s" % said[-1:])


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_clock_jump", MapperClockJump)
