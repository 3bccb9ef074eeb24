#!/usr/bin/python3
"""rostest: three deliveries in the simulated building, end to end. The localizer is trained on 6 runs per
locale (build_dataset, seed 5); the robot starts in the corridor not knowing where it is (goal relocalize),
then delivers to a second and a third room from where the last delivery left it. Each must end with the
planner reporting success, the robot truly inside the target room (ground truth), and no bumper contact; the
planner's /diagnostics count them."""

import shutil
import tempfile
import threading
import unittest

import actionlib
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from locale_msgs.msg import BumperState, DeliverAction, DeliverFeedback, DeliverGoal
from nav_msgs.msg import Odometry
from locale_delivery.geometry import inside_polygon
from locale_world import load_world

from locale_test_support import start_node, stop_node, wait_until
from localization_test_support import trained_database

DELIVERIES = [("EB 335", True), ("EB 345", False), ("EB 315", False)]


class DeliveryThreeRooms(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("delivery_three_rooms_check")
        cls.tmp = tempfile.mkdtemp(prefix="delivery_three_rooms_")
        world, robot = rospy.get_param("~world"), rospy.get_param("~robot")
        cls.rooms = {r.name: r for r in load_world(world).rooms}
        database = trained_database(cls.tmp, world, robot, runs=6, seed=5)
        cls.nodes = [
            start_node("locale_manager", "locale_manager", "locale_manager", {"database": database, "frame_id": "world"}),
            start_node("locale_localization", "locale_localizer", "locale_localizer",
                       {"database": database, "frame_id": "world", "recognise_when_mapped": False}),
            start_node("locale_delivery", "delivery_planner", "delivery_planner", {}),
        ]
        cls.lock = threading.Lock()
        cls.truth, cls.contacts = None, []
        rospy.Subscriber("/ground_truth", Odometry, cls.on_truth)
        for name in ("front", "left", "back", "right"):
            rospy.Subscriber("/bumper/" + name, BumperState, cls.on_bumper, name)
        cls.diagnostics = []
        rospy.Subscriber("/diagnostics", DiagnosticArray,
                         lambda m: cls.diagnostics.extend(s for s in m.status if s.name == "delivery_planner: delivery"))
        cls.client = actionlib.SimpleActionClient("/delivery_planner/deliver", DeliverAction)
        if not cls.client.wait_for_server(rospy.Duration(120.0)):
            raise RuntimeError("no /delivery_planner/deliver action server")
        # The server's status reaching us does not mean its goal subscriber has connected: a goal sent
        # before that is lost (actionlib), so wait for both ends of the goal and cancel topics.
        wait_until(lambda: cls.client.action_client.pub_goal.get_num_connections() > 0 and
                   cls.client.action_client.pub_cancel.get_num_connections() > 0, 30.0, period=0.1)

    @classmethod
    def tearDownClass(cls):
        for node in cls.nodes:
            stop_node(node)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def on_truth(cls, msg):
        with cls.lock:
            cls.truth = (msg.pose.pose.position.x, msg.pose.pose.position.y)

    @classmethod
    def on_bumper(cls, msg, name):
        if msg.contact:
            with cls.lock:
                cls.contacts.append((name, cls.truth))

    def test_three_deliveries_end_in_the_right_rooms(self):
        feedback_states = set()
        for room, relocalize in DELIVERIES:
            self.client.send_goal(DeliverGoal(room=room, relocalize=relocalize),
                                  feedback_cb=lambda f: feedback_states.add(f.state))
            self.assertTrue(self.client.wait_for_result(rospy.Duration(1200.0)), "no result for " + room)
            result = self.client.get_result()
            with self.lock:
                where, contacts = self.truth, list(self.contacts)
            rospy.loginfo("delivery to %s: %s; recognised %s (nearest %s); truly at %s", room, result.message,
                          result.recognised, result.nearest, where)
            self.assertTrue(result.delivered, "%s: %s" % (room, result.message))
            self.assertTrue(inside_polygon(self.rooms[room].polygon, *where),
                            "reported delivered to %s but the robot is at %s" % (room, where))
            self.assertEqual(contacts, [], "bumper contacts (bumper, where): %s" % contacts)
            self.assertIn("room_" + self.rooms[room].id, result.recognised)
        # The feedback went through the phases of a delivery.
        for state in (DeliverFeedback.LOCALIZING, DeliverFeedback.DRIVING, DeliverFeedback.MAPPING_DOOR,
                      DeliverFeedback.MAPPING_ROOM, DeliverFeedback.LEAVING):
            self.assertIn(state, feedback_states)
        # /diagnostics: idle again, the three counted, its inputs healthy.
        seen = len(self.diagnostics)
        status = wait_until(lambda: self.diagnostics[seen:] and self.diagnostics[-1], 10.0, period=0.1)
        self.assertTrue(status, "no planner status on /diagnostics")
        values = {v.key: v.value for v in status.values}
        self.assertEqual((status.level, status.message), (DiagnosticStatus.OK, "idle"), status)
        self.assertGreaterEqual(int(values["deliveries delivered"]), 3, values)
        self.assertIn("delivered to", values["last result"])

    def test_an_unknown_room_is_refused_by_name(self):
        self.client.send_goal(DeliverGoal(room="EB 999"))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)))
        result = self.client.get_result()
        self.assertFalse(result.delivered)
        self.assertIn("EB 999", result.message)
        self.assertIn("EB 312", result.message)  # the known rooms are listed


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "delivery_three_rooms", DeliveryThreeRooms)
