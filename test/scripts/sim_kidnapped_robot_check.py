#!/usr/bin/python3
"""rostest: simulator -> sensors -> HIMM mapper -> locale localizer, end to end. The localizer is trained
on 3 runs per locale (build_dataset, seed 5); the simulated robot maps doorways in runs it never trained
on (rome_simulator ~explore, runs 3 and 4), and the localizer recognises each when the mapper's Scan goes
off. Then the robot is carried to a far door without its odometry noticing: the belief, sure of the first
door, must move to the new one within two recognitions."""

import shutil
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from locale_msgs.msg import LocaleBelief
from locale_msgs.srv import ExploreLocale
from std_msgs.msg import Bool
from std_srvs.srv import SetBool, Trigger

from locale_test_support import start_node, stop_node
from localization_test_support import trained_database

LOCALIZER = "/locale_localizer"


class SimKidnappedRobot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_kidnapped_robot_check")
        cls.tmp = tempfile.mkdtemp(prefix="sim_kidnapped_")
        world, robot = rospy.get_param("~world"), rospy.get_param("~robot")
        database = trained_database(cls.tmp, world, robot, runs=3, seed=5)
        cls.localizer = start_node("locale_localization", "locale_localizer", "locale_localizer",
                                   {"database": database, "frame_id": "world", "mapped_type_hint": "door"})
        for service in ("/rome_simulator/explore", "/himm_mapper/reset", "/himm_mapper/set_scanning",
                        LOCALIZER + "/recognise"):
            rospy.wait_for_service(service, timeout=120.0)
        cls.explore = rospy.ServiceProxy("/rome_simulator/explore", ExploreLocale)
        cls.reset_maps = rospy.ServiceProxy("/himm_mapper/reset", Trigger)
        cls.scan = rospy.ServiceProxy("/himm_mapper/set_scanning", SetBool)
        cls.cond = threading.Condition()
        cls.runs_done, cls.beliefs = 0, []
        rospy.Subscriber("/rome_simulator/exploration_done", Bool, cls.on_done)
        rospy.Subscriber(LOCALIZER + "/belief", LocaleBelief, cls.on_belief)
        cls.scan(False)  # the mapper starts scanning; nothing to map before the first run
        time.sleep(2.0)

    @classmethod
    def tearDownClass(cls):
        stop_node(cls.localizer)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def on_done(cls, msg):
        with cls.cond:
            cls.runs_done += msg.data  # true once per run that ended
            cls.cond.notify_all()

    @classmethod
    def on_belief(cls, msg):
        with cls.cond:
            cls.beliefs.append(msg)
            cls.cond.notify_all()

    def visit(self, locale, run):
        """Maps one run at a locale and returns the localizer's belief after it. The Scan is off between
        runs (its going off is what makes the localizer recognise), so no reading of the way is mapped."""
        with self.cond:
            ended = self.runs_done
        r = self.explore(locale, run)  # the robot is carried to the run's start, the map frame set there
        self.assertTrue(r.success, r.message)
        self.assertTrue(self.reset_maps().success)
        self.assertTrue(self.scan(True).success)
        with self.cond:
            self.assertTrue(self.cond.wait_for(lambda: self.runs_done > ended, 240.0), "the run did not end")
        time.sleep(1.5)  # the mapper's last grids out
        with self.cond:
            seen = len(self.beliefs)
        self.assertTrue(self.scan(False).success)  # Scan off: the localizer recognises
        with self.cond:
            self.assertTrue(self.cond.wait_for(
                lambda: any(b.source == "recognition" for b in self.beliefs[seen:]), 60.0), "no recognition")
            belief = next(b for b in self.beliefs[seen:] if b.source == "recognition")
        rospy.loginfo("visit %s run %d: belief %s (%.2f)", locale, run, belief.most_likely,
                      belief.most_likely_probability)
        return belief

    def test_recognition_and_kidnap_recovery(self):
        self.assertEqual(self.visit("door_d312", 3).most_likely, "door_d312")
        sure = self.visit("door_d312", 4)
        self.assertEqual(sure.most_likely, "door_d312")
        self.assertGreater(sure.most_likely_probability, 0.9)
        # Carried 30 m east to EB 350's door; the odometry says the robot has not moved.
        for k, run in enumerate((3, 4), start=1):
            belief = self.visit("door_d350", run)
            if belief.most_likely == "door_d350":
                break
        self.assertEqual(belief.most_likely, "door_d350")
        self.assertLessEqual(k, 2)
        r = self.explore("door_d999", 0)
        self.assertFalse(r.success)
        self.assertIn("door_d999", r.message)


if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "sim_kidnapped_robot", SimKidnappedRobot)
