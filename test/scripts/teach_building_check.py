#!/usr/bin/python3
"""rostest: the simulated building taught live through the locale teacher, which gets no world, then a
delivery to a taught room. An operator (this test, steering on ground truth as a person would by eye) drives
each locale and calls `start` and `teach`: the doorways of EB 335 and EB 340 twice each, once with the frame
from the robot standing in the doorway and once placed as in rviz, each drive the delivery planner's door
pattern (1.6 m along the corridor before the doorway, 1.8 m in, out, 1.6 m on); the two rooms through their
doors. A localizer started after the first locale follows the manager and retrains on each one after. The
database the manager saved is checked (frames, the rooms' doors and routes, map sets, the corridor between
the doors); then the delivery planner, started on it, delivers to EB 340 from the corridor west of both
doors, not knowing where it is: it must recognise EB 335's doorway first, drive on to EB 340's, repeat the
room's taught route and report success with the robot truly inside. A teach before a start, a bad type, a
pose placed nowhere and a new room without its door are refused by name."""

import math
import os
import shutil
import subprocess
import threading
import unittest

import actionlib
import rospy
import rostest
import yaml
from geometry_msgs.msg import PoseStamped, Twist
from locale_msgs.msg import DeliverAction, DeliverGoal, LocaleBelief
from locale_msgs.srv import SetPose, StartTeaching, TeachLocale
from nav_msgs.msg import Odometry

from locale_delivery.geometry import inside_polygon, wrap, yaw_of
from locale_test_support import start_node, stop_node, tool, wait_until

CORRIDOR_Y = 1.2  # the corridor's centre line (its walls at y = 0 and 2.4)
# The doorways' midpoints and the side their room is on (+1 north, -1 south of the corridor).
DOORS = {"door_d335": ((21.85, 0.0), -1), "door_d340": ((25.35, 2.4), 1)}
# The rooms: their door, polygon (for the delivery's ground-truth check) and the operator's drive through
# them from the doorway (world points, clear of the furniture by at least the robot's radius).
ROOMS = {
    "room_eb335": ("door_d335", [(20.8, -4.0), (25.8, -4.0), (25.8, 0.0), (20.8, 0.0)],
                   [(21.85, -1.4), (24.6, -1.4), (24.6, -3.2), (23.4, -3.2), (23.4, -1.4), (21.85, -1.4), (21.85, -0.2)]),
    "room_eb340": ("door_d340", [(19.4, 2.4), (31.4, 2.4), (31.4, 9.4), (19.4, 9.4)],
                   [(25.35, 3.7), (30.0, 3.7), (21.0, 3.7), (25.35, 3.7), (25.35, 2.6)]),  # between door and benches
}
# Two drives of a doorway lie 0.03-0.04 apart (match distance), the planner's later drive 0.04-0.06 from
# them, the other doorway 0.35-0.4: what is learned from two drives rejects the planner's own maps.
MIN_REJECTION_DISTANCE = 0.1
NAMES = {"door_d335": "EB 335 door", "door_d340": "EB 340 door", "room_eb335": "EB 335", "room_eb340": "EB 340"}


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
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        cls.place = rospy.Publisher("/locale_teacher/place_frame", PoseStamped, queue_size=1, latch=True)
        cls.lock = threading.Lock()
        cls.truth = None
        rospy.Subscriber("/ground_truth", Odometry, cls.on_truth, queue_size=1)
        cls.localizer = None

    @classmethod
    def tearDownClass(cls):
        if cls.localizer is not None:
            stop_node(cls.localizer)
        shutil.rmtree(cls.dir, ignore_errors=True)

    @classmethod
    def on_truth(cls, msg):
        with cls.lock:
            cls.truth = (msg.pose.pose.position.x, msg.pose.pose.position.y, yaw_of(msg.pose.pose.orientation))

    # ---- the operator's driving, by eye (ground truth) --------------------------------------------------------
    def pose(self):
        with self.lock:
            return self.truth

    def turn_to(self, yaw):
        rate, cmd = rospy.Rate(20), Twist()
        while not rospy.is_shutdown():
            error = wrap(yaw - self.pose()[2])
            if abs(error) < 0.03:
                break
            cmd.angular.z = max(-0.8, min(0.8, 2.0 * error))
            self.cmd.publish(cmd)
            rate.sleep()
        self.cmd.publish(Twist())

    def go_to(self, x, y, speed=0.3):
        rate, cmd = rospy.Rate(20), Twist()
        here = self.pose()
        self.turn_to(math.atan2(y - here[1], x - here[0]))
        end = rospy.Time.now() + rospy.Duration(3.0 * math.hypot(x - here[0], y - here[1]) / speed + 10.0)
        while not rospy.is_shutdown():
            here = self.pose()
            dx, dy = x - here[0], y - here[1]
            along = dx * math.cos(here[2]) + dy * math.sin(here[2])
            if along < 0.03:
                break
            self.assertLess(rospy.Time.now(), end, "the operator's drive to (%.2f, %.2f) got stuck at %s" % (x, y, here))
            error = wrap(math.atan2(dy, dx) - here[2])
            cmd.linear.x = min(speed, 0.8 * along + 0.05) * max(0.0, math.cos(error))
            cmd.angular.z = max(-0.8, min(0.8, 2.0 * error))
            self.cmd.publish(cmd)
            rate.sleep()
        self.cmd.publish(Twist())

    def stand(self, x, y, yaw):
        self.assertTrue(self.set_pose(x=x, y=y, yaw=yaw).success)
        wait_until(lambda: self.pose() is not None and math.hypot(self.pose()[0] - x, self.pose()[1] - y) < 0.01, 5.0)
        rospy.sleep(0.5)

    def stand_in_doorway(self, door):
        """The robot set in `door`'s doorway, facing into the room."""
        (x, y), side = DOORS[door]
        self.stand(x, y, side * math.pi / 2)

    def start_locale(self, kind, door, placed):
        """The operator stands in `door`'s doorway facing into the room and starts, or (placed) places the
        frame there as in rviz from where the robot stands."""
        (x, y), side = DOORS[door]
        if placed:
            msg = PoseStamped()
            msg.header.frame_id, msg.header.stamp = "world", rospy.Time.now()
            msg.pose.position.x, msg.pose.position.y = x, y
            msg.pose.orientation.z, msg.pose.orientation.w = side * math.sqrt(0.5), math.sqrt(0.5)  # into the room
            self.place.publish(msg)
            rospy.sleep(0.5)
        else:
            self.stand_in_doorway(door)
        r = self.start(type=kind, frame_source="placed" if placed else "robot")
        self.assertTrue(r.success, r.message)
        want_yaw = 0.0 if side > 0 else math.pi
        self.assertAlmostEqual(r.frame[0], x, delta=0.05)
        self.assertAlmostEqual(r.frame[1], y, delta=0.05)
        self.assertAlmostEqual(wrap(r.frame[2] - want_yaw), 0.0, delta=0.05)

    def drive_door_pattern(self, door, line, depth):
        """Eastward along the corridor `line` m off its centre (towards the room): 1.6 m before the doorway,
        in to `depth`, out, 1.6 m past it (from the doorway, out to the corridor first). An operator never
        drives a locale twice the same way: the taught drives differ as a robot's visits do."""
        (x, y), side = DOORS[door]
        along = CORRIDOR_Y + side * line
        here = self.pose()
        if math.hypot(here[0] - x, here[1] - y) < 0.5:
            self.go_to(x, along)
        self.go_to(x - 1.6, along)
        self.go_to(x - 0.3, y - side * 1.1)
        self.go_to(x, y - side * 0.7)
        self.go_to(x, y + side * depth)
        self.go_to(x, y - side * 0.7)
        self.go_to(x, along)
        self.go_to(x + 1.6, along)

    def teach_door(self, door, visit):
        (x, _), _ = DOORS[door]
        self.stand(x - 3.0, CORRIDOR_Y, 0.0)
        self.start_locale("door", door, placed=(visit == 1))
        self.drive_door_pattern(door, line=(0.0, -0.25, 0.2)[visit], depth=(1.8, 2.1, 1.5)[visit])
        return self.teach(id=door, name=NAMES[door])

    def teach_command(self, *args):
        """The `teach` command as the README's how-to types it: (exit status, what it printed)."""
        r = subprocess.run([tool("locale_teach", "teach")] + list(args), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=60)
        return r.returncode, r.stdout

    def teach_room_by_command(self, room):
        """A known room taught again from a terminal: `teach start room` in its doorway, explore, `teach done`."""
        door, _, drive = ROOMS[room]
        (x, y), _ = DOORS[door]
        self.stand_in_doorway(door)
        status, out = self.teach_command("start", "room")
        self.assertEqual(status, 0, out)
        self.assertIn("teaching a room with its frame at (%.2f, %.2f" % (x, y), out)
        for px, py in drive:
            self.go_to(px, py)
        return self.teach_command("done", room)

    def teach_new_room(self, room):
        """A room taught the first time: refused without its door, then added entered through it."""
        door, _, drive = ROOMS[room]
        self.start_locale("room", door, placed=False)
        for x, y in drive:
            self.go_to(x, y)
        r = self.teach(id=room, name=NAMES[room])
        self.assertFalse(r.success, "a new room without its door")
        self.assertIn("entered_through", r.message)
        return self.teach(id=room, name=NAMES[room], entered_through=door)

    # ---- the tests ------------------------------------------------------------------------------------------
    def test_1_refusals(self):
        r = self.teach(id="door_d340")
        self.assertFalse(r.success)
        self.assertIn("nothing started", r.message)
        r = self.start(type="hall", frame_source="robot")
        self.assertFalse(r.success)
        self.assertIn("hall", r.message)
        r = self.start(type="door", frame_source="placed")
        self.assertFalse(r.success)
        self.assertIn("nothing placed", r.message)

    def test_2_teach_then_deliver(self):
        started = rospy.Time.now()
        for visit in range(2):
            for door in DOORS:
                r = self.teach_door(door, visit)
                self.assertTrue(r.success, r.message)
                self.assertEqual(r.patterns, visit + 1)
                if self.localizer is None:
                    # The database exists now: the localizer starts on it and follows the manager from here on.
                    self.__class__.localizer = start_node(
                        "locale_localization", "locale_localizer", "locale_localizer",
                        {"database": os.path.join(self.dir, "building.yaml"), "frame_id": "world",
                         "sensors": ["sonar"], "recognise_when_mapped": False,
                         "min_rejection_distance": MIN_REJECTION_DISTANCE})
        for room in ("room_eb340", "room_eb335"):
            r = self.teach_new_room(room)
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.patterns, 1)
        status, out = self.teach_room_by_command("room_eb335")
        self.assertEqual(status, 0, out)
        self.assertIn("retrained room_eb335 with map set maps/room_eb335_taught02 (2 now)", out)
        rospy.loginfo("teach: 4 doorway and 3 room drives taught in %.0f s of simulated time",
                      (rospy.Time.now() - started).to_sec())

        with open(os.path.join(self.dir, "building.yaml")) as f:
            db = yaml.safe_load(f)
        locales = {l["id"]: l for l in db["locales"]}
        self.assertEqual(set(locales), set(DOORS) | set(ROOMS))
        for door, ((x, y), side) in DOORS.items():
            self.assertEqual(locales[door]["type"], "door")
            self.assertEqual(len(locales[door]["patterns"]), 2)
            self.assertAlmostEqual(locales[door]["frame"][0], x, delta=0.05)
            self.assertAlmostEqual(locales[door]["frame"][1], y, delta=0.05)
            for p in locales[door]["patterns"]:
                self.assertTrue(os.path.isfile(os.path.join(self.dir, p + ".yaml")), p)
        for room, (door, _, drive) in ROOMS.items():
            self.assertEqual(locales[room]["entered_through"], door)
            self.assertEqual(len(locales[room]["patterns"]), 2 if room == "room_eb335" else 1)
            # The route kept is the first drive's, in the door's frame: its farthest corner is the drive's.
            route = locales[room]["route"]
            (x, y), side = DOORS[door]
            far = max(drive, key=lambda p: math.hypot(p[0] - x, p[1] - y))
            far_local = (side * (far[0] - x), side * (far[1] - y))
            self.assertLess(min(math.hypot(p[0] - far_local[0], p[1] - far_local[1]) for p in route), 0.25, route)
        self.assertEqual([({r["from"], r["to"]}, r["kind"]) for r in db["relations"]],
                         [(set(DOORS), "corridor")], "the second door related to the first")
        # The localizer retrained on each locale taught after it started.
        beliefs = []
        subscriber = rospy.Subscriber("/locale_localizer/belief", LocaleBelief, beliefs.append, queue_size=1)
        self.assertTrue(wait_until(lambda: beliefs and set(beliefs[-1].locale_ids) == set(locales), 30.0),
                        "the localizer's belief is over %s" % (beliefs[-1].locale_ids if beliefs else "nothing"))
        subscriber.unregister()

        # The delivery: from the corridor west of both doors, lost.
        planner = start_node("locale_delivery", "delivery_planner", "delivery_planner", {})
        try:
            client = actionlib.SimpleActionClient("/delivery_planner/deliver", DeliverAction)
            self.assertTrue(client.wait_for_server(rospy.Duration(60.0)))
            wait_until(lambda: client.action_client.pub_goal.get_num_connections() > 0, 30.0, period=0.1)
            self.stand(18.0, CORRIDOR_Y, 0.0)
            client.send_goal(DeliverGoal(room="EB 340", relocalize=True))
            self.assertTrue(client.wait_for_result(rospy.Duration(1200.0)), "no result for EB 340")
            result = client.get_result()
            where = self.pose()
            rospy.loginfo("teach: the delivery to EB 340: %s; recognised %s (nearest %s); truly at (%.2f, %.2f)",
                          result.message, result.recognised, result.nearest, where[0], where[1])
            self.assertTrue(result.delivered, result.message)
            self.assertTrue(inside_polygon(ROOMS["room_eb340"][1], where[0], where[1]),
                            "reported delivered to EB 340 but the robot is at %s" % (where,))
            self.assertEqual(result.recognised[0], "door_d335", "the first doorway on the way")
            self.assertIn("door_d340", result.recognised)
            self.assertEqual(result.recognised[-1], "room_eb340")
        finally:
            stop_node(planner)


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "teach_building", TeachBuilding)
