#!/usr/bin/python3
"""Keyboard teleoperation in the spirit of the thesis's ROME Cartographer (Appendix B).

Drives any robot that takes geometry_msgs/Twist on cmd_vel (the simulator or a real base), and
works the HIMM mapper's services (Scan toggle, Reset, Save). The simulator's sensor settings and
reset are used when its services exist; on a real robot those keys say so and do nothing.

Keys (shown on screen):
  w / s     forward / back            a / d   rotate left / right
  q / e     90 degree turn left/right space   stop
  c         continuous mode on/off (off: each key moves one step)
  + / -     drive speed               ] / [   turn speed
  n / N     fewer / more active sonars (from the front)
  t / T     sonar timeout -1 m / +1 m
  i         IR on/off                 v       vision on/off
  m         Scan on/off (mapper)      r       Reset (mapper grids, and the simulated robot)
  k         Save the current locale's maps (asks for a name)
  x         quit
"""

import math
import select
import sys
import termios
import tty

import rospy
from geometry_msgs.msg import Twist
from locale_msgs.srv import ConfigureSensors, SaveLocaleMaps
from nav_msgs.msg import Odometry
from std_srvs.srv import SetBool, Trigger

STEP_TIME = 0.5  # s a key moves the robot in step mode


class Teleop:
    """The operator's actions, free of any terminal: handle_key(key) -> message for the screen."""

    def __init__(self, mapper="himm_mapper", simulator="rome_simulator", sonar_count=24, sonar_max=10.0):
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=5)
        self.mapper, self.simulator = mapper, simulator
        self.speed, self.turn_rate = 0.3, 0.6
        self.continuous = True
        self.scanning = True
        self.sonar_count, self.sonar_max = sonar_count, sonar_max
        self.sonar_active, self.sonar_timeout = sonar_count, sonar_max
        self.infrared, self.vision = True, True
        self.pose = None
        self.motion = (0.0, 0.0)      # the held command (continuous mode)
        self.until = None             # stop time of a step or a 90 degree turn
        rospy.Subscriber("odom", Odometry, self._on_odom)

    def _on_odom(self, msg):
        q = msg.pose.pose.orientation
        self.pose = (msg.pose.pose.position.x, msg.pose.pose.position.y,
                     math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)))

    def _move(self, speed, turn_rate, duration=None):
        self.motion = (speed, turn_rate)
        if duration is None and not self.continuous:
            duration = STEP_TIME
        self.until = rospy.Time.now() + rospy.Duration(duration) if duration else None
        self.publish()

    def publish(self):
        """Sends the held command; call it often (the simulator stops a robot whose command is stale)."""
        if self.until is not None and rospy.Time.now() >= self.until:
            self.motion, self.until = (0.0, 0.0), None
        t = Twist()
        t.linear.x, t.angular.z = self.motion
        self.cmd.publish(t)

    def _call(self, name, srv_type, *args):
        try:
            rospy.wait_for_service(name, timeout=1.0)
            return rospy.ServiceProxy(name, srv_type)(*args)
        except (rospy.ROSException, rospy.ServiceException) as e:
            return e

    def _sensors(self):
        r = self._call(self.simulator + "/configure_sensors", ConfigureSensors, self.sonar_active,
                       self.sonar_timeout, self.infrared, self.vision)
        return r.message if hasattr(r, "message") else "no simulator here (%s)" % r

    def handle_key(self, key, ask=input):
        if key == "w":
            self._move(self.speed, 0.0)
            return "forward"
        if key == "s":
            self._move(-self.speed, 0.0)
            return "back"
        if key == "a":
            self._move(0.0, self.turn_rate)
            return "rotate left"
        if key == "d":
            self._move(0.0, -self.turn_rate)
            return "rotate right"
        if key in ("q", "e"):
            sign = 1.0 if key == "q" else -1.0
            self._move(0.0, sign * self.turn_rate, duration=(math.pi / 2) / self.turn_rate)
            return "90 degrees " + ("left" if key == "q" else "right")
        if key == " ":
            self._move(0.0, 0.0, duration=0.0)
            return "stop"
        if key == "c":
            self.continuous = not self.continuous
            return "continuous mode " + ("on" if self.continuous else "off (steps of %.1f s)" % STEP_TIME)
        if key in ("+", "="):
            self.speed = min(1.0, self.speed + 0.05)
            return "drive speed %.2f m/s" % self.speed
        if key == "-":
            self.speed = max(0.05, self.speed - 0.05)
            return "drive speed %.2f m/s" % self.speed
        if key == "]":
            self.turn_rate = min(2.0, self.turn_rate + 0.1)
            return "turn speed %.1f rad/s" % self.turn_rate
        if key == "[":
            self.turn_rate = max(0.1, self.turn_rate - 0.1)
            return "turn speed %.1f rad/s" % self.turn_rate
        if key in ("n", "N"):
            self.sonar_active = max(0, min(self.sonar_count, self.sonar_active + (1 if key == "N" else -1)))
            return self._sensors()
        if key in ("t", "T"):
            self.sonar_timeout = max(0.0, min(self.sonar_max, self.sonar_timeout + (1.0 if key == "T" else -1.0)))
            return self._sensors()
        if key == "i":
            self.infrared = not self.infrared
            return self._sensors()
        if key == "v":
            self.vision = not self.vision
            return self._sensors()
        if key == "m":
            r = self._call(self.mapper + "/set_scanning", SetBool, not self.scanning)
            if hasattr(r, "success") and r.success:
                self.scanning = not self.scanning
                return "Scan " + ("on" if self.scanning else "off")
            return "set_scanning failed: %s" % r
        if key == "r":
            r = self._call(self.mapper + "/reset", Trigger)
            s = self._call(self.simulator + "/reset", Trigger)
            return "Reset: mapper %s, robot %s" % ("cleared" if getattr(r, "success", False) else r,
                                                   "back at its start" if getattr(s, "success", False)
                                                   else "not simulated")
        if key == "k":
            name = ask("locale map name: ").strip()
            r = self._call(self.mapper + "/save_locale_maps", SaveLocaleMaps, name)
            return r.message if hasattr(r, "message") else "save failed: %s" % r
        return "unknown key %r (x quits)" % key

    def status(self):
        pose = "x %+.2f m  y %+.2f m  heading %+.0f deg" % (self.pose[0], self.pose[1], math.degrees(self.pose[2])) \
            if self.pose else "no odometry yet"
        return ("%s | drive %.2f m/s turn %.1f rad/s %s | Scan %s | sonar %d active, timeout %.0f m | IR %s | "
                "vision %s" % (pose, self.speed, self.turn_rate, "continuous" if self.continuous else "steps",
                               "on" if self.scanning else "off", self.sonar_active, self.sonar_timeout,
                               "on" if self.infrared else "off", "on" if self.vision else "off"))


def main():
    rospy.init_node("rome_teleop")
    teleop = Teleop(mapper=rospy.get_param("~mapper", "himm_mapper"),
                    simulator=rospy.get_param("~simulator", "rome_simulator"),
                    sonar_count=rospy.get_param("~sonar_count", 24), sonar_max=rospy.get_param("~sonar_max", 10.0))
    if not sys.stdin.isatty():
        rospy.logfatal("rome_teleop needs a terminal (run it in one, or with launch-prefix=\"xterm -e\")")
        return 1
    print(__doc__.split("Keys (shown on screen):")[1])
    settings = termios.tcgetattr(sys.stdin)
    message = "ready"
    try:
        tty.setcbreak(sys.stdin.fileno())
        while not rospy.is_shutdown():
            ready, _, _ = select.select([sys.stdin], [], [], 0.1)
            if ready:
                key = sys.stdin.read(1)
                if key == "x":
                    break
                if key == "k":
                    termios.tcsetattr(sys.stdin, termios.TCSADRAIN, settings)
                    message = teleop.handle_key(key)
                    tty.setcbreak(sys.stdin.fileno())
                else:
                    message = teleop.handle_key(key)
            teleop.publish()
            sys.stdout.write("\r\033[K" + teleop.status() + "  << " + message[:60])
            sys.stdout.flush()
    finally:
        teleop.handle_key(" ")
        termios.tcsetattr(sys.stdin, termios.TCSADRAIN, settings)
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
