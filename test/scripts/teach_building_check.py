#!/usr/bin/python3
"""rostest: two doorways and a room of the simulated building taught live through the locale teacher, which
gets no world: the robot stands in each doorway facing into the room (or the frame is placed as in rviz),
`start`, a drive through the doorway and along the corridor (or through the room), `teach`; twice each. The
database the manager saved has the two doors with their frames as the robot stood, the room entered through
its door, two map sets each and the corridor between the doors; a localizer started on it recognises a
third drive of each; a teach before a start, a bad type, a pose placed nowhere and a new room without its
door are refused by name."""

import math
import os
import shutil
import unittest

import rospy
import rostest
import yaml
from geometry_msgs.msg import PoseStamped, Twist
from locale_msgs.srv import RecogniseLocale, SetPose, StartTeaching, TeachLocale
from std_srvs.srv import SetBool

from locale_test_support import start_node, stop_node, wait_until

# The default world's doorways on the corridor's north side: their frames (x, y, theta = 0: y into the room).
DOORS = {"door_d330": (12.45, 2.4), "door_d340": (25.35, 2.4)}


class TeachBuilding(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("teach_building_check")
        cls.dir = rospy.get_param("~dir")  # new for each launch: the manager starts without a database
        for service in ("/rome_simulator/set_pose", "/locale_teacher/start", "/locale_teacher/teach",
                        "/himm_mapper/set_scanning", "/locale_manager/add_locale"):
            rospy.wait_for_service(service, timeout=60.0)
        cls.set_pose = rospy.ServiceProxy("/rome_simulator/set_pose", SetPose)
        cls.start = rospy.ServiceProxy("/locale_teacher/start", StartTeaching)
        cls.teach = rospy.ServiceProxy("/locale_teacher/teach", TeachLocale)
        cls.scanning = rospy.ServiceProxy("/himm_mapper/set_scanning", SetBool)
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        cls.place = rospy.Publisher("/locale_teacher/place_frame", PoseStamped, queue_size=1, latch=True)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def move(self, v, w, seconds):
        rate, end = rospy.Rate(20), rospy.Time.now() + rospy.Duration(seconds)
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        while rospy.Time.now() < end and not rospy.is_shutdown():
            self.cmd.publish(cmd)
            rate.sleep()
        self.cmd.publish(Twist())

    def in_doorway(self, door):
        x, y = DOORS[door]
        self.assertTrue(self.set_pose(x=x, y=y, yaw=math.pi / 2).success)
        rospy.sleep(0.5)

    def drive_the_doorway(self):
        """In 1 m, about, out to the corridor's middle, 1.5 m each way along it, back."""
        turn = 0.8
        self.move(0.25, 0.0, 4.0)
        self.move(0.0, turn, math.pi / turn)
        self.move(0.25, 0.0, 8.8)
        self.move(0.0, turn, math.pi / 2 / turn)
        self.move(0.25, 0.0, 6.0)
        self.move(0.0, turn, math.pi / turn)
        self.move(0.25, 0.0, 12.0)
        self.move(0.0, turn, math.pi / turn)
        self.move(0.25, 0.0, 6.0)

    def drive_the_room(self):
        """EB 330 from its doorway: 1.5 m in, east along the room between the wall and the benches, back."""
        turn = 0.8
        self.move(0.25, 0.0, 6.0)
        self.move(0.0, -turn, math.pi / 2 / turn)
        self.move(0.25, 0.0, 18.0)
        self.move(0.0, turn, math.pi / turn)
        self.move(0.25, 0.0, 18.0)

    def test_1_refusals(self):
        r = self.teach(id="door_d330")
        self.assertFalse(r.success)
        self.assertIn("nothing started", r.message)
        r = self.start(type="hall", frame_source="robot")
        self.assertFalse(r.success)
        self.assertIn("hall", r.message)
        r = self.start(type="door", frame_source="placed")
        self.assertFalse(r.success)
        self.assertIn("nothing placed", r.message)

    def test_2_teach_then_recognise(self):
        for visit in range(2):
            for door in DOORS:
                self.in_doorway(door)
                if door == "door_d340" and visit == 1:  # the frame placed as in rviz, the robot elsewhere in the doorway
                    placed = PoseStamped()
                    placed.header.frame_id, placed.header.stamp = "world", rospy.Time.now()
                    placed.pose.position.x, placed.pose.position.y = DOORS[door]
                    placed.pose.orientation.z = placed.pose.orientation.w = math.sqrt(0.5)  # facing +y, into the room
                    self.place.publish(placed)
                    rospy.sleep(0.5)
                    r = self.start(type="door", frame_source="placed")
                else:
                    r = self.start(type="door", frame_source="robot")
                self.assertTrue(r.success, r.message)
                self.assertAlmostEqual(r.frame[0], DOORS[door][0], delta=0.05)
                self.assertAlmostEqual(r.frame[1], DOORS[door][1], delta=0.05)
                self.assertAlmostEqual(math.remainder(r.frame[2], 2 * math.pi), 0.0, delta=0.05)
                self.drive_the_doorway()
                r = self.teach(id=door, name=door.replace("door_d", "EB ") + " door")
                self.assertTrue(r.success, r.message)
                self.assertEqual(r.patterns, visit + 1)
            self.in_doorway("door_d330")
            r = self.start(type="room", frame_source="robot")
            self.assertTrue(r.success, r.message)
            self.drive_the_room()
            if visit == 0:
                r = self.teach(id="room_eb330", name="EB 330")
                self.assertFalse(r.success, "a new room without its door")
                self.assertIn("entered_through", r.message)
            r = self.teach(id="room_eb330", name="EB 330", entered_through="door_d330")
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.patterns, visit + 1)
        with open(os.path.join(self.dir, "building.yaml")) as f:
            db = yaml.safe_load(f)
        doors = {l["id"]: l for l in db["locales"] if l["type"] == "door"}
        self.assertEqual(set(doors), set(DOORS))
        room = next(l for l in db["locales"] if l["id"] == "room_eb330")
        self.assertEqual(room["entered_through"], "door_d330")
        self.assertEqual(len(room["patterns"]), 2)
        for door, (x, y) in DOORS.items():
            self.assertEqual(len(doors[door]["patterns"]), 2)
            self.assertAlmostEqual(doors[door]["frame"][0], x, delta=0.05)
            self.assertAlmostEqual(doors[door]["frame"][1], y, delta=0.05)
            for p in doors[door]["patterns"]:
                self.assertTrue(os.path.isfile(os.path.join(self.dir, p + ".yaml")), p)
        self.assertEqual([({r["from"], r["to"]}, r["kind"]) for r in db["relations"]],
                         [(set(DOORS), "corridor")], "the second door related to the first")

        # A localizer trained on what was taught recognises a third drive of each doorway.
        localizer = start_node("locale_localization", "locale_localizer", "locale_localizer",
                               {"database": os.path.join(self.dir, "building.yaml"), "frame_id": "world",
                                "sensors": ["sonar"], "recognise_when_mapped": False})
        try:
            rospy.wait_for_service("/locale_localizer/recognise", timeout=60.0)
            recognise = rospy.ServiceProxy("/locale_localizer/recognise", RecogniseLocale)
            for door in DOORS:
                self.in_doorway(door)
                self.assertTrue(self.start(type="door", frame_source="robot").success)
                self.drive_the_doorway()
                self.assertTrue(self.scanning(False).success)
                rospy.sleep(1.5)  # the mapper inserts what it buffered and publishes the grids
                r = recognise(type_hint="door")
                self.assertTrue(r.success, r.message)
                rospy.loginfo("teach: a third drive of %s recognised as %s (nearest %s at %.3f)", door,
                              r.belief.most_likely, r.nearest, r.nearest_distance)
                self.assertEqual(r.nearest, door)
            self.in_doorway("door_d330")
            self.assertTrue(self.start(type="room", frame_source="robot").success)
            self.drive_the_room()
            self.assertTrue(self.scanning(False).success)
            rospy.sleep(1.5)
            r = recognise(type_hint="room")
            self.assertTrue(r.success, r.message)
            rospy.loginfo("teach: a third drive of room_eb330: nearest %s at %.3f, unknown %s", r.nearest,
                          r.nearest_distance, r.belief.unknown)
            self.assertEqual(r.nearest, "room_eb330")
        finally:
            stop_node(localizer)


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "teach_building", TeachBuilding)
