"""The robot's motion primitives on odometry and sonar alone: turning on the spot, driving to a point
(carefully: CarefulLeg's rules end a leg early), stepping away from an echo close beside, listening while
standing still, getting clear of a contact. The ROS edge of the planner's behaviours: it publishes
cmd_vel, paces the loop, checks for preemption and logs; the behaviours call it."""

import math

import rospy
from geometry_msgs.msg import Twist

from locale_delivery.geometry import local_point, point_in, wrap
from locale_delivery.legs import Aborted, CarefulLeg, TimeWentBack

LOG_PREFIX = "[delivery_planner] "
RATE_HZ = 20  # the control loop
# rad: a heading error this large turns the robot on the spot before it drives on.
TURN_FIRST = 0.35


class Robot:
    def __init__(self, sensors, parameters, preempt_requested):
        self.sensors = sensors
        self.p = parameters
        self.preempt_requested = preempt_requested
        self.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        self.rate = None
        self.winding = 0.0   # rad turned in place since the start, counter-clockwise positive
        self.last_cut = None  # LegCut of the last careful leg cut short

    # ---- the ROS edge ---------------------------------------------------------------------------------------
    def start_goal(self):
        self.rate = rospy.Rate(RATE_HZ)

    def now(self):
        """ROS time, s."""
        return rospy.get_time()

    def info(self, text, *args):
        rospy.loginfo(LOG_PREFIX + text, *args)

    def debug(self, text, *args):
        rospy.logdebug(LOG_PREFIX + text, *args)

    def warn(self, text, *args):
        rospy.logwarn(LOG_PREFIX + text, *args)

    def command(self, v, w):
        t = Twist()
        t.linear.x, t.angular.z = v, w
        self.cmd_pub.publish(t)

    def step(self):
        try:
            self.rate.sleep()
        except rospy.exceptions.ROSTimeMovedBackwardsException:
            self.command(0.0, 0.0)
            raise TimeWentBack("ROS time went back (a bag played again or the simulator restarted): stopped; "
                               "send the goal again to localize afresh")
        if rospy.is_shutdown():
            raise Aborted("shut down")
        if self.preempt_requested():
            self.command(0.0, 0.0)
            raise Aborted("preempted")

    # ---- primitives -----------------------------------------------------------------------------------------
    def stop(self, seconds=0.3):
        end = self.now() + seconds
        while self.now() < end:
            self.command(0.0, 0.0)
            self.step()

    def pose(self):
        while self.sensors.pose is None:
            self.step()
        return self.sensors.pose

    def turn_to(self, yaw):
        """Turns in place to `yaw`. A half turn goes the way that unwinds the turns made so far: odometry
        misjudges every turn by the same fraction (its wheel base is a little off), so turns that cancel
        leave its heading right."""
        error = wrap(yaw - self.pose()[2])
        if abs(error) > 2.5 and abs(self.winding + error) > abs(self.winding + error - math.copysign(2 * math.pi, error)):
            error -= math.copysign(2 * math.pi, error)
        last = self.pose()[2]
        while abs(error) >= 0.03:
            bumped = self.sensors.bumped()
            if bumped:
                self.stop()
                raise Aborted("bumper contact (%s) while turning on the spot" % bumped)
            self.command(0.0, max(-self.p.turn_rate, min(self.p.turn_rate, 2.0 * error)))
            self.step()
            now = self.pose()[2]
            turned = wrap(now - last)
            last = now
            self.winding += turned
            error -= turned
        self.command(0.0, 0.0)

    def drive_to(self, frame, x, y, speed=None, careful=True, on_the_way=None, low_beside=False, frame_of=None):
        """Drives to point (x, y) of `frame` (in odometry). careful: stops early for what is in the way
        (CarefulLeg; low_beside adds the IR detectors 45 degrees aside, for room legs), slowing down near
        anything within 60 degrees of ahead. on_the_way(pose) is called at every step; frame_of(), when
        given, is `frame` as it is now (a door frame corrected on the way). Returns True when it got there,
        False when a rule ended the leg (self.last_cut says why)."""
        speed = speed or self.p.speed
        gx, gy = point_in(frame, x, y)
        leg = CarefulLeg(low_beside)
        n = len(self.sensors.mounts)
        while True:
            px, py, yaw = self.pose()
            if on_the_way:
                on_the_way((px, py, yaw))
            if frame_of:
                frame = frame_of()
                gx, gy = point_in(frame, x, y)
            distance = math.hypot(gx - px, gy - py)
            if distance < 0.06:
                break
            error = wrap(math.atan2(gy - py, gx - px) - yaw)
            if abs(error) > TURN_FIRST and distance > 0.15:
                self.turn_to(yaw + error)
                leg.restart()
                continue
            bumped = self.sensors.bumped()
            if bumped:
                self.stop()
                raise Aborted("bumper contact (%s) at (%.2f, %.2f) on the way to (%.2f, %.2f) in %s" %
                              (bumped, px, py, gx, gy, self.p.odom_frame))
            if careful:
                cut = leg.check(self.now(), px, py, self.sensors)
                if cut:
                    self.stop()
                    self.info("the leg to (%.2f, %.2f) ends %.2f m short at (%.2f, %.2f): %s", x, y, distance,
                              *local_point(frame, px, py), cut.why)
                    self.last_cut = cut
                    return False
            v = min(speed, 0.8 * distance + 0.05) * max(0.0, 1.0 - abs(error) / 0.6)
            if careful:
                # A sonar hears nothing closer than 0.45 m from the centre: slow enough near anything within
                # 60 degrees of ahead that an echo between 0.45 and 0.5 m falls in a round of the ring.
                v = min(v, max(0.08, 0.1 + 0.8 * (self.sensors.side_clearance(-n // 6, n // 6) - 0.5)))
            steer = error
            if careful and low_beside:
                # Keep off what the sonars 30 to 90 degrees aside hear within keep_off (up to 13 degrees away
                # from it, less near the corner) rather than drift onto it and end the leg at 0.5 m.
                push = (max(0.0, self.p.keep_off - self.sensors.side_clearance(n // 12, n // 4)) -
                        max(0.0, self.p.keep_off - self.sensors.side_clearance(-n // 4, -n // 12)))
                steer -= 1.5 * max(-0.15, min(0.15, push)) * min(1.0, distance / 0.5)
            w = max(-self.p.turn_rate, min(self.p.turn_rate, 2.0 * steer))
            self.command(v, w)
            self.step()
        self.command(0.0, 0.0)
        return True

    def leg_or_step_away(self, frame, x, y, **kwargs):
        """drive_to, careful; a leg that ends on the spot for a sonar echo close beside (0.5 m from the
        centre, 0.2 m from the footprint) is driven once more after stepping away from it: from where it
        stands every leg would end so."""
        start = self.pose()[:2]
        if self.drive_to(frame, x, y, **kwargs):
            return True
        if not self.last_cut.beside or math.dist(self.pose()[:2], start) > 0.1 or not self.step_away():
            return False
        return self.drive_to(frame, x, y, **kwargs)

    def step_away(self, distance=0.2):
        """Turns the robot's back on the nearest sonar echo (within 0.6 m of its centre) and drives
        `distance` straight away from it, carefully (what is behind it now does not end the leg), the IR
        detectors 45 degrees aside watching for furniture below the sonar plane; a round base turns on the
        spot without sweeping anything new. True when it got there."""
        k = min(self.sensors.mounts, key=self.sensors.near)
        if self.sensors.near(k) > 0.6:
            return False
        px, py, yaw = self.pose()
        away = wrap(yaw + self.sensors.mounts[k][2] + math.pi)
        self.info("stepping %.2f m away from the echo %.2f m off at %.0f deg", distance, self.sensors.near(k),
                  math.degrees(self.sensors.mounts[k][2]))
        self.turn_to(away)
        return self.drive_to((0.0, 0.0, 0.0), px + distance * math.cos(away), py + distance * math.sin(away),
                             speed=0.2, low_beside=True)

    def sonar_ranges(self, seconds):
        """Per sonar, the median of the echoes (from the robot's centre) heard standing still for `seconds`:
        one long multipath echo or one miss does not move it."""
        heard, last = {k: [] for k in self.sensors.mounts}, {}
        end = self.now() + seconds
        while self.now() < end:
            self.command(0.0, 0.0)
            self.step()
            for k in heard:
                d, stamp = self.sensors.centre_distance(k)
                if stamp is not None and stamp != last.get(k):
                    last[k] = stamp
                    heard[k].append(d)
        return {k: sorted(v)[len(v) // 2] if v else math.inf for k, v in heard.items()}

    def free_from_contact(self):
        """A goal that starts touching something (the last one ended on a bumper contact): straight back,
        or ahead for the back bumper, slowly, until the bumpers are clear (at most 0.4 m or 10 s); in a
        doorway the robot's heading is along it, so this slides off a jamb."""
        bumped = self.sensors.bumped()
        if not bumped:
            return
        v = 0.08 if bumped == "back" else -0.08
        self.info("starting in contact (%s): moving %s to get clear", bumped, "ahead" if v > 0 else "back")
        start = self.pose()
        clear_since = None
        give_up = self.now() + 10.0
        while math.hypot(self.pose()[0] - start[0], self.pose()[1] - start[1]) < 0.4 and self.now() < give_up:
            if not self.sensors.bumped():
                clear_since = clear_since or self.now()
                if self.now() - clear_since > 0.5:
                    break
            else:
                clear_since = None
            self.command(v, 0.0)
            self.step()
        self.stop()
        if self.sensors.bumped():
            raise Aborted("bumper contact (%s) that moving %s 0.4 m did not clear" %
                          (self.sensors.bumped(), "ahead" if v > 0 else "back"))
