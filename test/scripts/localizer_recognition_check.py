#!/usr/bin/python3
"""rostest: the locale localizer trained on 3 simulated runs per locale (build_dataset, seed 5) recognises
runs it never saw (seed 9); the belief follows the robot's motion along the corridor, the recognised
locale's frame appears under odom, a map set of nowhere is unknown, a kidnapped robot is found again
within two recognitions, bad requests are refused by name, and an edit through the locale manager
retrains the localizer, the end of a mapping (the mapper's Scan off) triggers a recognition, and a pose on
/initialpose seeds the belief, the pose estimate following on ~pose; the rejection quantile tuned live
(dynamic_reconfigure) rejects more known doors when lowered; the belief's health is on /diagnostics."""

import os
import shutil
import tempfile
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseWithCovarianceStamped
from locale_msgs.msg import LocaleBelief
from locale_msgs.srv import EditLocale, RecogniseLocale
from std_srvs.srv import Trigger

from locale_test_support import start_node, stop_node, wait_until
from locale_test_support.transforms import planar_transform as static
from localization_test_support import build_dataset, trained_database

NODE = "/locale_localizer"


class LocalizerRecognition(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("localizer_recognition_check")
        cls.tmp = tempfile.mkdtemp(prefix="localizer_test_")
        world, robot = rospy.get_param("~world"), rospy.get_param("~robot")
        cls.database = trained_database(cls.tmp, world, robot, runs=3, seed=5)
        test = os.path.join(cls.tmp, "test")
        build_dataset(world, robot, test, runs=1, seed=9)
        with open(cls.database) as f:
            cls.locales = {l["id"]: l for l in yaml.safe_load(f)["locales"]}
        cls.test_sets = os.path.join(test, "%s/%s_run00")
        # The robot: world -> odom (the odometry's origin, 1 m east of the world's) -> base_link.
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        cls.odom = static("world", "odom", 1.0, 0.0)
        cls.place(1.85, 1.2)
        cls.node = start_node("locale_localization", "locale_localizer", "locale_localizer",
                              {"database": cls.database, "frame_id": "world", "publish_pose": True})
        rospy.wait_for_service(NODE + "/recognise", timeout=120.0)
        cls.recognise = rospy.ServiceProxy(NODE + "/recognise", RecogniseLocale)
        cls.reset = rospy.ServiceProxy(NODE + "/reset_belief", Trigger)
        cls.buffer = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buffer)
        cls.beliefs = []
        cls.lock = threading.Lock()
        rospy.Subscriber(NODE + "/belief", LocaleBelief, cls.on_belief)
        cls.poses = []
        rospy.Subscriber(NODE + "/pose", PoseWithCovarianceStamped, lambda m: cls.poses.append(m))
        cls.diagnostics = []
        rospy.Subscriber("/diagnostics", DiagnosticArray,
                         lambda m: cls.diagnostics.extend(s for s in m.status if s.name == "locale_localizer: belief"))
        cls.initial_pose = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=5)

    @classmethod
    def tearDownClass(cls):
        stop_node(cls.node)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def on_belief(cls, msg):
        with cls.lock:
            cls.beliefs.append(msg)

    @classmethod
    def place(cls, x, y):
        """The robot at (x, y) of the world: odom -> base_link, since world -> odom is 1 m east."""
        cls.tf.sendTransform([cls.odom, static("odom", "base_link", x - 1.0, y)])
        time.sleep(0.3)

    def at_door(self, door_id):
        frame = self.locales[door_id]["frame"]
        self.place(frame[0], frame[1] - 1.2 if frame[2] == 0 else frame[1] + 1.2)

    def ask(self, locale_id, hint):
        return self.recognise(type_hint=hint, map_set=self.test_sets % (locale_id, locale_id))

    def test_1_tour_along_the_corridor(self):
        self.assertTrue(self.reset().success)
        doors = [l for l in self.locales if l.startswith("door_")]  # the database's order: west to east
        nearest_right = belief_right = 0
        for door in doors:
            self.at_door(door)
            r = self.ask(door, "door")
            self.assertTrue(r.success, r.message)
            self.assertAlmostEqual(sum(r.belief.probabilities), 1.0, places=6)
            nearest_right += r.nearest == door
            belief_right += r.belief.most_likely == door
        rospy.loginfo("tour: nearest pattern right %d/10, belief right %d/10", nearest_right, belief_right)
        self.assertGreaterEqual(nearest_right, 8)
        self.assertGreaterEqual(belief_right, 9, "the motion prior helps, it never hurts much")
        # The last one recognised is EB 360's door: its frame is under odom, 1 m west of the world's. The
        # service answers before the listener has the new /tf_static message: wait for it, then compare.
        frame = self.locales["door_d360"]["frame"]

        def locale_at_last_door():
            try:
                t = self.buffer.lookup_transform("odom", "locale", rospy.Time(0), rospy.Duration(0.5))
            except tf2_ros.TransformException:
                return None
            return t if abs(t.transform.translation.x - (frame[0] - 1.0)) < 1e-3 else None

        t = wait_until(locale_at_last_door, 5.0, period=0.1) or \
            self.buffer.lookup_transform("odom", "locale", rospy.Time(0), rospy.Duration(5.0))
        self.assertAlmostEqual(t.transform.translation.x, frame[0] - 1.0, places=3)
        self.assertAlmostEqual(t.transform.translation.y, frame[1], places=3)
        with self.lock:
            self.assertTrue(any(b.source == "recognition" for b in self.beliefs))
        # /diagnostics: sure of EB 360's door, ten recognitions and more.
        seen = len(self.diagnostics)
        status = wait_until(lambda: self.diagnostics[seen:] and self.diagnostics[-1], 5.0, period=0.1)
        self.assertTrue(status, "no belief status on /diagnostics")
        values = {v.key: v.value for v in status.values}
        self.assertEqual(status.level, DiagnosticStatus.OK, status)
        self.assertEqual(status.message, "door_d360")
        self.assertGreaterEqual(int(values["recognitions"]), 10)
        self.assertLess(float(values["normalised entropy"]), 0.5)

    def test_2_room_after_its_door(self):
        self.assertTrue(self.reset().success)
        self.at_door("door_d335")
        self.assertTrue(self.ask("door_d335", "door").success)
        frame = self.locales["door_d335"]["frame"]
        self.place(frame[0], frame[1] - 2.0)  # into EB 335, south of the corridor
        r = self.ask("room_eb335", "room")
        self.assertTrue(r.success, r.message)
        self.assertEqual(r.belief.most_likely, "room_eb335", "the door's evidence settles the twin rooms")

    def test_3_unknown_and_kidnapped(self):
        self.assertTrue(self.reset().success)
        # A map set of nowhere: the door maps of EB 312 asked as a room: no room is like it.
        self.at_door("door_d312")
        r = self.ask("door_d312", "room")
        self.assertTrue(r.success, r.message)
        self.assertTrue(r.belief.unknown)
        self.assertEqual(r.belief.most_likely, "unknown")
        # Sure of EB 312's door, then carried to EB 350's without the odometry noticing.
        for _ in range(2):
            self.assertEqual(self.ask("door_d312", "door").belief.most_likely, "door_d312")
        for k in range(1, 4):
            r = self.ask("door_d350", "door")
            if r.belief.most_likely == "door_d350":
                break
        self.assertEqual(r.belief.most_likely, "door_d350")
        self.assertLessEqual(k, 2, "recovered within two recognitions")

    def test_5_follows_the_manager(self):
        # The manager edits the database (saved at once); the localizer retrains on it.
        manager = start_node("locale_manager", "locale_manager", "locale_manager",
                             {"database": self.database, "frame_id": "world"})
        try:
            rospy.wait_for_service("/locale_manager/edit_locale", timeout=20.0)
            edit = rospy.ServiceProxy("/locale_manager/edit_locale", EditLocale)
            r = edit(EditLocale._request_class(id="room_eb360", action="remove"))
            self.assertTrue(r.success, r.message)
            def retrained():
                with self.lock:
                    return self.beliefs and len(self.beliefs[-1].locale_ids) == 19

            wait_until(retrained, 60.0, period=0.2)
            with self.lock:
                self.assertEqual(len(self.beliefs[-1].locale_ids), 19)
                self.assertNotIn("room_eb360", self.beliefs[-1].locale_ids)
            r = self.ask("door_d360", "door")
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.belief.most_likely, "door_d360")
        finally:
            stop_node(manager)

    def test_6_recognises_when_the_mapper_finishes(self):
        # The mapper's grids of a locale (a saved map set, as the mapper would publish it), then Scan off.
        import numpy as np
        import locale_lab_py as lf
        from locale_msgs.msg import MapperStatus
        from nav_msgs.msg import OccupancyGrid
        self.assertTrue(self.reset().success)
        maps = lf.load_locale_maps(os.path.dirname(self.test_sets % ("door_d320", "door_d320")), "door_d320_run00")
        pubs = {}
        for sensor in ("sonar", "vision"):
            pubs[sensor] = rospy.Publisher("/himm_mapper/%s/grid" % sensor, OccupancyGrid, queue_size=1, latch=True)
            cv = maps[sensor].astype(int)
            grid = OccupancyGrid()
            grid.header.frame_id = "locale_map"
            grid.info.resolution, grid.info.width, grid.info.height = 0.2, cv.shape[1], cv.shape[0]
            grid.info.origin.position.x = grid.info.origin.position.y = -10.0
            grid.data = np.where(cv == 0, -1, np.round((cv - 1) * 100.0 / 14.0)).astype(int).ravel().tolist()
            pubs[sensor].publish(grid)
        status = rospy.Publisher("/himm_mapper/status", MapperStatus, queue_size=2, latch=True)
        time.sleep(1.0)
        with self.lock:
            seen = len(self.beliefs)
        status.publish(MapperStatus(scanning=True))
        time.sleep(0.5)
        status.publish(MapperStatus(scanning=False))
        def recognition():
            with self.lock:
                return next((b for b in self.beliefs[seen:] if b.source == "recognition"), None)

        found = wait_until(recognition, 20.0, period=0.1)
        self.assertIsNotNone(found, "no recognition when the Scan went off")
        self.assertEqual(found.most_likely, "door_d320")

    def seed(self, frame, x, y, variance=0.25):
        """A "2D Pose Estimate"; the belief it produces, or None."""
        with self.lock:
            seen = len(self.beliefs)
        msg = PoseWithCovarianceStamped()
        msg.header.stamp, msg.header.frame_id = rospy.Time.now(), frame
        msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
        msg.pose.pose.orientation.w = 1.0
        msg.pose.covariance[0] = msg.pose.covariance[7] = variance
        self.initial_pose.publish(msg)

        def seeded():
            with self.lock:
                return next((b for b in self.beliefs[seen:] if b.source == "initialpose"), None)

        return wait_until(seeded, 3.0, period=0.05)

    def test_7_initial_pose(self):
        wait_until(lambda: self.initial_pose.get_num_connections() > 0, 10.0, period=0.1)
        self.assertTrue(self.reset().success)
        d330 = self.locales["door_d330"]["frame"]
        b = self.seed("world", d330[0], d330[1])
        self.assertIsNotNone(b, "no belief from /initialpose")
        self.assertEqual(b.most_likely, "door_d330")
        self.assertGreater(b.most_likely_probability, 0.9)
        pose = wait_until(lambda: self.poses and self.poses[-1], 3.0, period=0.05)
        self.assertEqual(pose.header.frame_id, "world")
        self.assertLess(abs(pose.pose.pose.position.x - d330[0]) + abs(pose.pose.pose.position.y - d330[1]), 0.5)
        self.assertGreaterEqual(pose.pose.covariance[0], 0.25 - 1e-9)
        # In odom (1 m east of the world): transformed to the world first.
        d350 = self.locales["door_d350"]["frame"]
        b = self.seed("odom", d350[0] - 1.0, d350[1])
        self.assertIsNotNone(b)
        self.assertEqual(b.most_likely, "door_d350")
        # A frame nobody publishes, a NaN: ignored, the belief stays.
        self.assertIsNone(self.seed("nowhere", 0.0, 0.0))
        self.assertIsNone(self.seed("world", float("nan"), 0.0))
        # The recognition that follows starts from the seed; its pose estimate is published too.
        self.at_door("door_d350")
        poses = len(self.poses)
        r = self.ask("door_d350", "door")
        self.assertTrue(r.success, r.message)
        self.assertEqual(r.belief.most_likely, "door_d350")
        pose = wait_until(lambda: len(self.poses) > poses and self.poses[-1], 3.0, period=0.05)
        self.assertIsNotNone(pose, "no pose estimate after a recognition")
        self.assertLess(abs(pose.pose.pose.position.x - d350[0]), 2.0)

    def test_8_reconfigured_live(self):
        from dynamic_reconfigure.client import Client
        client = Client(NODE, timeout=10.0)
        self.assertAlmostEqual(client.get_configuration(timeout=5.0)["rejection_quantile"], 0.95)
        doors = ["door_d315", "door_d330", "door_d340", "door_d355"]

        def rejected():
            self.assertTrue(self.reset().success)
            return sum(self.ask(d, "door").belief.unknown for d in doors)

        lenient = rejected()
        config = client.update_configuration({"rejection_quantile": 0.0, "temperature": 0.2})
        self.assertEqual(config["rejection_quantile"], 0.0)
        strict = rejected()
        rospy.loginfo("reconfigure: known doors rejected %d/4 at quantile 0.95, %d/4 at 0.0", lenient, strict)
        self.assertGreater(strict, lenient, "a lower rejection quantile rejects more")
        client.update_configuration({"rejection_quantile": 0.95, "temperature": 0.05})
        self.assertEqual(rejected(), lenient, "restored")

    def test_4_bad_requests(self):
        r = self.recognise(type_hint="door", map_set=os.path.join(self.tmp, "nowhere/none_run00"))
        self.assertFalse(r.success)
        self.assertIn("none_run00", r.message)
        r = self.recognise(type_hint="hall", map_set=self.test_sets % ("door_d312", "door_d312"))
        self.assertFalse(r.success)
        self.assertIn("hall", r.message)
        r = self.recognise(type_hint="door", map_set="")
        self.assertFalse(r.success, "no live grids: no mapper is running")
        self.assertIn("grid", r.message)


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "localizer_recognition", LocalizerRecognition)
