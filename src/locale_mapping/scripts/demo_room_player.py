#!/usr/bin/python3
"""Plays a generated sensor sequence of one room into the HIMM mapper, saves its maps, prints a summary.

The room is small and fixed: walls, a cabinet (seen by every sensor) and a table below the sonar
plane (seen only by IR and bumpers). A ROME-like robot (24 sonars, 8 IR detectors, 4 bumpers) drives
a loop in simulated time (/clock), publishing tf odom -> base_link -> sensor frames and the
readings. One transducer is flaky and sometimes reports NaN, so the mapper's rejection counters
have something to count. This is the main job of `make demo` until the simulator replaces it.
"""

import math
import sys
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from locale_msgs.msg import BumperState, MapperStatus
from locale_msgs.srv import SaveLocaleMaps
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Range

# Boxes as (x_min, y_min, x_max, y_max, seen_by_sonar). The room is 7 m x 5 m.
ROOM = [
    (-3.6, -2.6, 3.6, -2.5, True),   # south wall
    (-3.6, 2.5, 3.6, 2.6, True),     # north wall
    (-3.6, -2.6, -3.5, 2.6, True),   # west wall
    (3.5, -2.6, 3.6, 2.6, True),     # east wall
    (2.5, 1.6, 3.3, 2.5, True),      # cabinet
    (-1.0, -0.4, 0.6, 0.4, False),   # table, below the sonar ring
]
# The loop the robot drives (x, y), then a push against the cabinet front.
WAYPOINTS = [(-2.5, -1.5), (2.6, -1.5), (2.6, 0.9), (-2.5, 1.6), (-2.5, -1.5), (1.2, -1.3),
             (2.9, 0.6), (2.9, 1.32)]

SONAR_COUNT, SONAR_MAX, SONAR_MIN, SONAR_NOISE = 24, 10.0, 0.15, 0.02
IR_COUNT, IR_MIN, IR_MAX = 8, 0.1, 0.8
BUMPERS = [("front", 0.0), ("left", math.pi / 2), ("back", math.pi), ("right", -math.pi / 2)]
ROBOT_RADIUS = 0.3
FLAKY_SONAR, FLAKY_RATE = 7, 0.05


def box_segments(boxes):
    segs = []
    for x0, y0, x1, y1, sonar in boxes:
        for a, b in (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))):
            segs.append((a[0], a[1], b[0], b[1], sonar))
    return np.array([s[:4] for s in segs]), np.array([s[4] for s in segs])


SEGMENTS, SONAR_VISIBLE = box_segments(ROOM)


def cast(ox, oy, angle, segments):
    """Distance along a ray to the nearest segment, or inf."""
    dx, dy = math.cos(angle), math.sin(angle)
    px, py = segments[:, 0], segments[:, 1]
    ex, ey = segments[:, 2] - px, segments[:, 3] - py
    denom = dx * ey - dy * ex
    with np.errstate(divide="ignore", invalid="ignore"):
        t = ((px - ox) * ey - (py - oy) * ex) / denom
        s = ((px - ox) * dy - (py - oy) * dx) / denom
    hit = (np.abs(denom) > 1e-12) & (t >= 0) & (s >= 0) & (s <= 1)
    return float(t[hit].min()) if hit.any() else math.inf


def inside_any(x, y, margin=0.0):
    return any(x0 - margin <= x <= x1 + margin and y0 - margin <= y <= y1 + margin for x0, y0, x1, y1, _ in ROOM)


def transform(parent, child, stamp, x, y, yaw):
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = parent, stamp, child
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return t


class Player:
    def __init__(self):
        self.dt = rospy.get_param("~time_step", 0.05)           # s of simulated time per step
        self.speed = rospy.get_param("~speed", 0.4)              # m/s
        self.turn_rate = rospy.get_param("~turn_rate", 0.8)      # rad/s
        self.rate_factor = rospy.get_param("~rate_factor", 10.0)  # simulated s per wall s
        self.map_name = rospy.get_param("~map_name", "demo_room")
        self.summary_file = rospy.get_param("~summary_file", "")  # also written here when set
        self.mapper = rospy.get_param("~mapper", "himm_mapper")
        if self.dt <= 0 or self.speed <= 0 or self.turn_rate <= 0 or self.rate_factor <= 0:
            rospy.logfatal("demo_room_player: time_step, speed, turn_rate and rate_factor must be > 0")
            sys.exit(2)
        self.rng = np.random.default_rng(rospy.get_param("~seed", 1))
        self.clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.sonar = [rospy.Publisher("sonar/%d" % k, Range, queue_size=50) for k in range(SONAR_COUNT)]
        self.ir = [rospy.Publisher("ir/%d" % k, Range, queue_size=50) for k in range(IR_COUNT)]
        self.bumper = [rospy.Publisher("bumper/" + n, BumperState, queue_size=50) for n, _ in BUMPERS]
        self.status = None
        rospy.Subscriber(self.mapper + "/status", MapperStatus, self.on_status)
        self.grid = None
        rospy.Subscriber(self.mapper + "/sonar/grid", OccupancyGrid, self.on_grid)
        self.now = rospy.Time(1.0)
        self.published = {"sonar": 0, "infrared": 0, "bumper": 0}

    def on_status(self, msg):
        self.status = msg

    def on_grid(self, msg):
        self.grid = msg

    def tick(self):
        self.now += rospy.Duration(self.dt)
        self.clock.publish(Clock(clock=self.now))

    def publish_mounts(self):
        mounts = []
        for k in range(SONAR_COUNT):
            a = 2 * math.pi * k / SONAR_COUNT
            mounts.append(transform("base_link", "sonar_%d" % k, self.now, ROBOT_RADIUS * math.cos(a),
                                    ROBOT_RADIUS * math.sin(a), a))
        for k in range(IR_COUNT):
            a = 2 * math.pi * k / IR_COUNT
            mounts.append(transform("base_link", "ir_%d" % k, self.now, ROBOT_RADIUS * math.cos(a),
                                    ROBOT_RADIUS * math.sin(a), a))
        for name, a in BUMPERS:
            mounts.append(transform("base_link", "bumper_" + name, self.now, (ROBOT_RADIUS + 0.02) * math.cos(a),
                                    (ROBOT_RADIUS + 0.02) * math.sin(a), a))
        self.static_tf.sendTransform(mounts)

    def sense(self, x, y, yaw):
        stamp = self.now
        self.tf.sendTransform(transform("odom", "base_link", stamp, x, y, yaw))
        sonar_segments = SEGMENTS[SONAR_VISIBLE]
        for k in range(SONAR_COUNT):
            a = yaw + 2 * math.pi * k / SONAR_COUNT
            sx, sy = x + ROBOT_RADIUS * math.cos(a), y + ROBOT_RADIUS * math.sin(a)
            d = cast(sx, sy, a, sonar_segments) + self.rng.normal(0.0, SONAR_NOISE)
            msg = Range(radiation_type=Range.ULTRASOUND, field_of_view=math.radians(30), min_range=SONAR_MIN,
                        max_range=SONAR_MAX)
            msg.header.frame_id, msg.header.stamp = "sonar_%d" % k, stamp
            msg.range = SONAR_MAX if d >= SONAR_MAX else max(d, SONAR_MIN)
            if k == FLAKY_SONAR and self.rng.random() < FLAKY_RATE:
                msg.range = float("nan")
            self.sonar[k].publish(msg)
        for k in range(IR_COUNT):
            a = yaw + 2 * math.pi * k / IR_COUNT
            sx, sy = x + ROBOT_RADIUS * math.cos(a), y + ROBOT_RADIUS * math.sin(a)
            d = cast(sx, sy, a, SEGMENTS)
            msg = Range(radiation_type=Range.INFRARED, field_of_view=math.radians(5), min_range=IR_MIN,
                        max_range=IR_MAX)
            msg.header.frame_id, msg.header.stamp = "ir_%d" % k, stamp
            msg.range = -math.inf if d <= IR_MAX else math.inf  # REP-117 binary
            self.ir[k].publish(msg)
        for (name, a), pub in zip(BUMPERS, self.bumper):
            bx = x + (ROBOT_RADIUS + 0.02) * math.cos(yaw + a)
            by = y + (ROBOT_RADIUS + 0.02) * math.sin(yaw + a)
            msg = BumperState(contact=inside_any(bx, by, margin=0.01))
            msg.header.frame_id, msg.header.stamp = "bumper_" + name, stamp
            pub.publish(msg)
        self.published["sonar"] += SONAR_COUNT
        self.published["infrared"] += IR_COUNT
        self.published["bumper"] += len(BUMPERS)

    def drive(self):
        period = self.dt / self.rate_factor  # wall seconds per step
        x, y = WAYPOINTS[0]
        yaw = 0.0
        path = 0.0
        for gx, gy in WAYPOINTS[1:]:
            while not rospy.is_shutdown():
                heading = math.atan2(gy - y, gx - x)
                turn = math.atan2(math.sin(heading - yaw), math.cos(heading - yaw))
                distance = math.hypot(gx - x, gy - y)
                if distance < 1e-3:
                    break
                if abs(turn) > 1e-3:
                    yaw += max(-self.turn_rate * self.dt, min(self.turn_rate * self.dt, turn))
                else:
                    step = min(self.speed * self.dt, distance)
                    x += step * math.cos(yaw)
                    y += step * math.sin(yaw)
                    path += step
                self.tick()
                self.sense(x, y, yaw)
                time.sleep(period)
        return path

    def run(self):
        # Wait (in wall time) for the mapper to subscribe before playing anything.
        deadline = time.time() + 30.0
        while not rospy.is_shutdown() and time.time() < deadline:
            self.tick()
            if all(p.get_num_connections() > 0 for p in self.sonar + self.ir + self.bumper):
                break
            time.sleep(0.05)
        else:
            rospy.logfatal("demo_room_player: the mapper did not subscribe within 30 s")
            return 1
        self.publish_mounts()
        for _ in range(10):  # let the static tf land
            self.tick()
            time.sleep(0.02)
        path = self.drive()
        for _ in range(int(1.0 / self.dt)):  # one simulated second for the last readings
            self.tick()
            time.sleep(0.01)
        rospy.wait_for_service(self.mapper + "/save_locale_maps", timeout=10.0)
        result = rospy.ServiceProxy(self.mapper + "/save_locale_maps", SaveLocaleMaps)(self.map_name)
        for _ in range(int(1.0 / self.dt)):  # let the status after the save arrive
            self.tick()
            time.sleep(0.01)
        self.summary(path, result)
        return 0 if result.success else 1

    def summary(self, path, result):
        lines = ["", "=== HIMM mapping demo: one room, %.1f m driven in %.1f s of simulated time ===" %
                 (path, (self.now - rospy.Time(1.0)).to_sec())]
        if self.status is None:
            lines.append("no status from the mapper")
        else:
            lines.append("%-9s %9s %9s %8s  %s" % ("sensor", "published", "used", "rejected", "cells sensed"))
            for s in self.status.sensors:
                rejected = (s.rejected_nan + s.rejected_negative + s.rejected_out_of_limits + s.rejected_unknown_frame +
                            s.rejected_stale + s.rejected_no_transform)
                lines.append("%-9s %9d %9d %8d  %d of %d   (NaN %d, out of limits %d, stale %d, no tf %d)" % (
                    s.name, self.published.get(s.name, 0), s.readings_used, rejected, s.cells_sensed,
                    100 * 100, s.rejected_nan, s.rejected_out_of_limits, s.rejected_stale,
                    s.rejected_no_transform))
        lines.append(("saved: " if result.success else "save FAILED: ") + result.message)
        for f in result.files:
            lines.append("  " + f)
        if self.grid is not None:
            lines.extend(thumbnail(self.grid))
        text = "\n".join(lines) + "\n"
        print(text, flush=True)
        if self.summary_file:
            with open(self.summary_file, "w") as f:
                f.write(text)


def thumbnail(grid, columns=50, rows=16):
    """The sonar grid as text: ' ' never sensed, '.' free, ':' '+' '#' more and more likely occupied."""
    data = np.array(grid.data, dtype=np.int16).reshape(grid.info.height, grid.info.width)
    sensed = np.argwhere(data >= 0)
    if len(sensed) == 0:
        return ["(sonar grid empty)"]
    (r0, c0), (r1, c1) = sensed.min(0), sensed.max(0) + 1
    out = ["sonar grid, cells %d..%d x %d..%d (north up):" % (c0, c1 - 1, r0, r1 - 1)]
    for row in np.linspace(r1 - 1, r0, rows).astype(int):
        chars = []
        for col in np.linspace(c0, c1 - 1, columns).astype(int):
            v = data[row, col]
            chars.append(" " if v < 0 else "." if v < 15 else ":" if v < 40 else "+" if v < 70 else "#")
        out.append("  |" + "".join(chars) + "|")
    return out


def main():
    rospy.init_node("demo_room_player")
    sys.exit(Player().run())


if __name__ == "__main__":
    main()
