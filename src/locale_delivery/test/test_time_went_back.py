"""ROS time going back during a goal (a bag played again, the simulator restarted): the control loop's
pace raises rospy's ROSTimeMovedBackwardsException; the robot is stopped and the goal ends with
TimeWentBack, which says why; the sensors' arrival times, all ahead of the clock now, are forgotten."""

import os
import sys
import unittest
from types import SimpleNamespace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))

import rospy  # noqa: E402

from locale_delivery.legs import Aborted, TimeWentBack  # noqa: E402
from locale_delivery.motion import Robot  # noqa: E402
from locale_delivery.sensors import Sensors  # noqa: E402


class BackwardsRate:
    def sleep(self):
        raise rospy.exceptions.ROSTimeMovedBackwardsException(3.0)


class TimeWentBackTest(unittest.TestCase):
    def test_the_robot_stops_and_the_goal_ends_saying_why(self):
        robot = Robot(Sensors(2, 0, lambda: 10.0), SimpleNamespace(), lambda: False)
        commands = []
        robot.command = lambda v, w: commands.append((v, w))
        robot.rate = BackwardsRate()
        with self.assertRaises(TimeWentBack) as raised:
            robot.step()
        self.assertIsInstance(raised.exception, Aborted, "the mission's abort path handles it")
        self.assertIn("ROS time went back", str(raised.exception))
        self.assertEqual(commands, [(0.0, 0.0)])

    def test_arrival_times_forgotten(self):
        now = [100.0]
        sensors = Sensors(2, 0, lambda: now[0])
        sensors.on_odom(SimpleNamespace(pose=SimpleNamespace(pose=SimpleNamespace(
            position=SimpleNamespace(x=1.0, y=2.0),
            orientation=SimpleNamespace(x=0.0, y=0.0, z=0.0, w=1.0)))))
        sensors.on_sonar(SimpleNamespace(range=1.5, header=SimpleNamespace(stamp=None)), 0)
        self.assertEqual(sensors.health(), (0.0, 1))
        now[0] = 10.0  # back: every arrival lies ahead of the clock and would look fresh
        self.assertEqual(sensors.health()[1], 1)
        sensors.forget_arrivals()
        self.assertEqual(sensors.health(), (None, 0))
        self.assertEqual(sensors.pose, (1.0, 2.0, 0.0), "the latest pose is kept")


if __name__ == "__main__":
    unittest.main()
