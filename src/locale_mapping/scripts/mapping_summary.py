#!/usr/bin/python3
"""Waits for a scripted exploration to end, saves the mapper's grids as a locale map and prints a
one-screen summary: readings used and rejected per sensor, cells sensed, the files, a thumbnail.

The main job of `make demo`; works with any mapper and any robot that publish the same topics.
"""

import sys
import time

import numpy as np
import rospy
from locale_msgs.msg import MapperStatus
from locale_msgs.srv import SaveLocaleMaps
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import Bool


class Summary:
    def __init__(self):
        self.mapper = rospy.get_param("~mapper", "himm_mapper")
        self.map_name = rospy.get_param("~map_name", "demo")
        self.summary_file = rospy.get_param("~summary_file", "")
        self.done_topic = rospy.get_param("~done_topic", "rome_simulator/exploration_done")
        self.timeout = rospy.get_param("~timeout", 600.0)  # wall seconds
        self.status, self.grid, self.done = None, None, False
        self.path, self.last = 0.0, None
        rospy.Subscriber(self.mapper + "/status", MapperStatus, lambda m: setattr(self, "status", m))
        rospy.Subscriber(self.mapper + "/sonar/grid", OccupancyGrid, lambda m: setattr(self, "grid", m))
        rospy.Subscriber(self.done_topic, Bool, lambda m: setattr(self, "done", m.data))
        rospy.Subscriber("ground_truth", Odometry, self.on_truth)

    def on_truth(self, msg):
        p = msg.pose.pose.position
        if self.last is not None:
            self.path += ((p.x - self.last[0]) ** 2 + (p.y - self.last[1]) ** 2) ** 0.5
        self.last = (p.x, p.y)

    def run(self):
        deadline = time.time() + self.timeout
        while not self.done and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.2)
        if not self.done:
            rospy.logfatal("mapping_summary: no exploration_done on %s within %.0f s", self.done_topic, self.timeout)
            return 1
        # The mapper has the last readings once its counts stop changing.
        used = []
        while time.time() < deadline and (len(used) < 3 or used[-1] != used[-3]):
            if self.status is not None:
                used.append(sum(s.readings_used for s in self.status.sensors))
            time.sleep(0.5)
        rospy.wait_for_service(self.mapper + "/save_locale_maps", timeout=10.0)
        result = rospy.ServiceProxy(self.mapper + "/save_locale_maps", SaveLocaleMaps)(self.map_name)
        time.sleep(1.0)  # the status and grid after the save
        text = self.render(result)
        print(text, flush=True)
        if self.summary_file:
            with open(self.summary_file, "w") as f:
                f.write(text)
        return 0 if result.success else 1

    def render(self, result):
        lines = ["", "=== HIMM mapping of '%s': %.1f m driven, %.1f s simulated ===" % (
            self.map_name, self.path, rospy.Time.now().to_sec())]
        lines.append("%-9s %9s %8s  %-12s %s" % ("sensor", "used", "rejected", "cells sensed", "(rejected by reason)"))
        for s in self.status.sensors if self.status else []:
            reasons = {"NaN": s.rejected_nan, "negative": s.rejected_negative,
                       "out of limits": s.rejected_out_of_limits, "unknown frame": s.rejected_unknown_frame,
                       "stale": s.rejected_stale, "no tf": s.rejected_no_transform}
            lines.append("%-9s %9d %8d  %5d / %-5d (%s)" % (
                s.name, s.readings_used, sum(reasons.values()), s.cells_sensed, 100 * 100,
                ", ".join("%s %d" % kv for kv in reasons.items())))
        lines.append(("saved: " if result.success else "save FAILED: ") + result.message)
        lines.extend("  " + f for f in result.files)
        if self.grid is not None:
            lines.extend(thumbnail(self.grid))
        return "\n".join(lines) + "\n"


def thumbnail(grid, columns=60, rows=18):
    """The sonar grid as text: ' ' never sensed, '.' free, ':' '+' '#' more and more likely occupied.

    Framed on the cells with some evidence (CV >= 3): single lost echoes clear long faint spokes."""
    data = np.array(grid.data, dtype=np.int16).reshape(grid.info.height, grid.info.width)
    sensed = np.argwhere(data >= 14)
    if len(sensed) == 0:
        return ["(sonar grid empty)"]
    (r0, c0), (r1, c1) = np.maximum(sensed.min(0) - 2, 0), np.minimum(sensed.max(0) + 3, data.shape)
    out = ["sonar grid, cells %d..%d x %d..%d (y up):" % (c0, c1 - 1, r0, r1 - 1)]
    for row in np.linspace(r1 - 1, r0, rows).astype(int):
        chars = []
        for col in np.linspace(c0, c1 - 1, columns).astype(int):
            v = data[row, col]
            chars.append(" " if v < 0 else "." if v < 15 else ":" if v < 40 else "+" if v < 70 else "#")
        out.append("  |" + "".join(chars) + "|")
    return out


def main():
    rospy.init_node("mapping_summary")
    sys.exit(Summary().run())


if __name__ == "__main__":
    main()
