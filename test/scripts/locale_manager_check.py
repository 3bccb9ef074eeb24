#!/usr/bin/python3
"""rostest: the locale manager's services, its graph and markers, and a corrupt database file refused
with the database in use kept (and the refused file set aside, never lost)."""

import os
import shutil
import threading
import unittest

import rospy
import rostest
import yaml
from locale_msgs.msg import LocaleGraph, LocaleNode
from locale_msgs.srv import AddLocale, EditLocale, PlanRoute, QueryLocale
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

NODE = "/locale_manager"


class LocaleManagerServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("locale_manager_check")
        for name in ("add_locale", "edit_locale", "query_locale", "reload", "plan_route"):
            rospy.wait_for_service(NODE + "/" + name, timeout=20.0)
        cls.add = rospy.ServiceProxy(NODE + "/add_locale", AddLocale)
        cls.edit = rospy.ServiceProxy(NODE + "/edit_locale", EditLocale)
        cls.query = rospy.ServiceProxy(NODE + "/query_locale", QueryLocale)
        cls.reload = rospy.ServiceProxy(NODE + "/reload", Trigger)
        cls.plan = rospy.ServiceProxy(NODE + "/plan_route", PlanRoute)
        cls.path = rospy.get_param(NODE + "/database")
        cls.lock = threading.Condition()
        cls.graph, cls.markers = None, None
        rospy.Subscriber(NODE + "/graph", LocaleGraph, cls.on_graph)
        rospy.Subscriber(NODE + "/graph_markers", MarkerArray, cls.on_markers)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(os.path.dirname(cls.path), ignore_errors=True)

    @classmethod
    def on_graph(cls, msg):
        with cls.lock:
            cls.graph = msg
            cls.lock.notify_all()

    @classmethod
    def on_markers(cls, msg):
        with cls.lock:
            cls.markers = msg
            cls.lock.notify_all()

    def wait_graph(self, predicate, timeout=10.0):
        with self.lock:
            return self.lock.wait_for(lambda: self.graph is not None and predicate(self.graph), timeout)

    def test_database_lifecycle(self):
        # No file yet: an empty database, and an unknown locale is named.
        self.assertTrue(self.wait_graph(lambda g: len(g.nodes) == 0))
        r = self.query("door_d312")
        self.assertFalse(r.success)
        self.assertIn("door_d312", r.message)

        # The built-in building's database, loaded on request.
        os.makedirs(os.path.dirname(self.path), exist_ok=True)
        shutil.copy(rospy.get_param("~default_database"), self.path)
        self.assertTrue(self.reload().success)
        self.assertTrue(self.wait_graph(lambda g: len(g.nodes) == 20))
        self.assertEqual(self.graph.header.frame_id, "world")
        corridor = [e for e in self.graph.edges if e.kind == "corridor"]
        self.assertEqual(len(corridor), 9)
        self.assertTrue(all(e.direction == "east" for e in corridor), "the tour runs west to east")
        with self.lock:
            self.assertTrue(self.lock.wait_for(lambda: self.markers is not None and len(self.markers.markers) > 40,
                                               10.0))
        r = self.query("room_eb330")
        self.assertTrue(r.success)
        self.assertEqual(r.locale.entered_through, "door_d330")
        self.assertEqual(r.neighbours, ["door_d330"])

        # A delivery route: from EB 325's door west along the corridor, into EB 312.
        r = self.plan("door_d325", "room_eb312")
        self.assertTrue(r.success, r.message)
        self.assertEqual(r.locales, ["door_d325", "door_d330", "door_d320", "door_d315", "door_d312", "room_eb312"])
        self.assertEqual(r.directions, ["", "west", "west", "west", "west", "enter"])
        r = self.plan("door_d325", "room_eb999")
        self.assertFalse(r.success)
        self.assertIn("room_eb999", r.message)

        # Add a door east of EB 360's and relate it: saved at once, on disk.
        door = LocaleNode(id="door_d370", name="EB 370 door", type="door", frame_x=44.0, frame_y=2.4)
        r = self.add(door)
        self.assertTrue(r.success, r.message)
        r = self.edit(EditLocale._request_class(id="door_d360", action="relate", other="door_d370", kind="corridor"))
        self.assertTrue(r.success, r.message)
        self.assertIn("door_d360", self.query("door_d370").neighbours)
        with open(self.path) as f:
            on_disk = yaml.safe_load(f)
        self.assertIn("door_d370", [l["id"] for l in on_disk["locales"]])
        self.assertTrue(os.path.exists(self.path + ".previous"), "the replaced file is kept one step back")

        # Rename and retrain; bad requests refused by name, nothing changed.
        self.assertTrue(self.edit(EditLocale._request_class(id="door_d370", action="rename", name="Lab door")).success)
        r = self.edit(EditLocale._request_class(id="door_d370", action="retrain", patterns=["a/run00"],
                                                rejection_distance=0.3))
        self.assertTrue(r.success, r.message)
        self.assertAlmostEqual(self.query("door_d370").locale.rejection_distance, 0.3)
        for request, expected in (
                (EditLocale._request_class(id="door_d999", action="rename", name="x"), "door_d999"),
                (EditLocale._request_class(id="door_d370", action="paint"), "paint"),
                (EditLocale._request_class(id="door_d370", action="relate", other="room_eb312", kind="corridor"),
                 "room_eb312")):
            r = self.edit(request)
            self.assertFalse(r.success)
            self.assertIn(expected, r.message)
        r = self.add(LocaleNode(id="door_d370", type="door"))
        self.assertFalse(r.success)
        self.assertIn("already exists", r.message)
        r = self.add(LocaleNode(id="hall_1", type="hall"))
        self.assertFalse(r.success)
        self.assertIn("hall", r.message)

        # A corrupt file: reload refuses it by name and keeps the database in use.
        with open(self.path, "w") as f:
            f.write("format_version: 1\nlocales: [ {id: broken\n")
        r = self.reload()
        self.assertFalse(r.success)
        self.assertIn("not valid YAML", r.message)
        self.assertEqual(self.query("door_d370").locale.name, "Lab door")
        # The next edit saves: the refused file is set aside, the good previous one stays.
        self.assertTrue(self.edit(EditLocale._request_class(id="door_d370", action="remove")).success)
        self.assertTrue(self.wait_graph(lambda g: len(g.nodes) == 20))
        with open(self.path + ".refused") as f:
            self.assertIn("broken", f.read())
        with open(self.path + ".previous") as f:
            self.assertIn("Lab door", f.read())
        self.assertTrue(self.reload().success)

        # A newer format version is refused, not guessed at.
        with open(self.path, "w") as f:
            f.write("format_version: 7\nlocales: []\n")
        r = self.reload()
        self.assertFalse(r.success)
        self.assertIn("newer", r.message)
        self.assertTrue(self.query("room_eb312").success)


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "locale_manager_services", LocaleManagerServices)
