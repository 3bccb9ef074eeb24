#!/usr/bin/env python3
"""A building taught from a recording, without a world: a CARMEN log of a drive through two rooms and their
doorways, the building's locales file (log_to_maps --locales), log_to_maps cutting the visits into a
dataset, build_locale_database --locales making the database from the same file and the dataset: each
room entered through its door, the doors related, the visits as training map sets that load, and a
dataset locale the building lacks refused by name. The same drive as a bag (tf and LaserScan): bag_to_maps
--locales cuts the same visits, with the same scans, into laser maps that agree but for beams along cell
edges. No master."""

import math
import os
import shutil
import subprocess
import tempfile
import unittest

import yaml

from locale_test_support import tool
from locale_test_support.transforms import planar_transform

LOCALES = """locales:
  - {id: room_a, name: Room A, type: room, frame: [0, 2, 1.5707963], polygon: [[-2, 2], [2, 2], [2, 6], [-2, 6]]}
  - {id: door_a, type: door, frame: [0, 2, 1.5707963], polygon: [[-1, 0], [1, 0], [1, 2], [-1, 2]]}
  - {id: room_b, name: Room B, type: room, frame: [6, 2, 1.5707963], polygon: [[4, 2], [8, 2], [8, 6], [4, 6]]}
  - {id: door_b, type: door, frame: [6, 2, 1.5707963], polygon: [[5, 0], [7, 0], [7, 2], [5, 2]]}
"""


# Off the cells' boundaries (x = 0 would put the beam straight ahead on one: float32 angles would tip it).
STAYS = [((0.07, 1.0), 25), ((0.07, 3.5), 30), ((0.07, -1.0), 3), ((6.07, -1.0), 3), ((6.07, 1.0), 25),
         ((6.07, 3.5), 30)]
MAX_RANGE = 8.0


def box_ranges():
    """The scan's ranges as float32 values (what a LaserScan holds), for the log and the bag alike."""
    import numpy as np
    return [float(np.float32(2.0 / max(abs(math.cos(math.radians(i - 90))), 0.3))) for i in range(181)]


YAW = 1.5707963  # facing +y, as the log writes it (the log and the bag give the same poses to the digit)


def poses():
    """(t, x, y) one a second along the stays."""
    t = 0
    for (x, y), seconds in STAYS:
        for k in range(seconds):
            yield t, x, round(y + 0.01 * k, 3)
            t += 1


def write_bag(path):
    """The drive as a bag: odom -> base_link at each scan (and between), the laser on base_link, LaserScan."""
    import rosbag
    import rospy
    from sensor_msgs.msg import LaserScan
    from tf2_msgs.msg import TFMessage

    def transform(stamp, parent, child, x, y, yaw):
        return planar_transform(parent, child, x, y, yaw, stamp=stamp)

    ranges = box_ranges()
    with rosbag.Bag(path, "w") as bag:
        start = rospy.Time.from_sec(99.0)
        bag.write("/tf_static", TFMessage([transform(start, "base_link", "laser", 0, 0, 0)]), start)
        for t, x, y in poses():
            for dt in (-0.1, 0.0, 0.1):  # the pose around each scan, for its interpolation
                stamp = rospy.Time.from_sec(100.0 + t + dt)
                bag.write("/tf", TFMessage([transform(stamp, "odom", "base_link", x, y, YAW)]), stamp)
            stamp = rospy.Time.from_sec(100.0 + t)
            scan = LaserScan(angle_min=-math.pi / 2, angle_max=math.pi / 2, angle_increment=math.pi / 180,
                             range_min=0.05, range_max=MAX_RANGE, ranges=ranges)
            scan.header.stamp, scan.header.frame_id = stamp, "laser"
            bag.write("/scan", scan, stamp)


def drive(path):
    """One scan a second: 25 s in door A's region, 30 s in room A, out, along the corridor, 25 s in door B's
    region, 30 s in room B; a box of walls 2 m round the robot (the scans need not be true to map)."""
    ranges = " ".join("%.9g" % r for r in box_ranges())
    with open(path, "w") as f:
        for t, x, y in poses():
            t += 100
            f.write("ODOM %.3f %.3f %r 0 0 0 %d host %d\n" % (x, y, YAW, t, t))
            f.write("FLASER 181 %s %.3f %.3f %r %.3f %.3f %r %d host %d\n" % (ranges, x, y, YAW, x, y, YAW, t, t))


class DatabaseFromLog(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="database_from_log_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def run_tool(self, package, name, *args):
        return subprocess.run([tool(package, name)] + list(args), capture_output=True, text=True, timeout=120)

    def test_a_logged_building_becomes_a_database(self):
        locales, log = os.path.join(self.tmp, "building.locales.yaml"), os.path.join(self.tmp, "drive.clf")
        with open(locales, "w") as f:
            f.write(LOCALES)
        drive(log)
        dataset = os.path.join(self.tmp, "dataset")
        r = self.run_tool("locale_import", "log_to_maps", log, dataset, "--locales", locales)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        database = os.path.join(self.tmp, "db", "building.yaml")  # its directory made by the tool
        r = self.run_tool("locale_manager", "build_locale_database", "--locales", locales, "--dataset", dataset,
                          "--out", database)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("4 of 4 locales have training map sets", r.stdout)
        with open(database) as f:
            db = yaml.safe_load(f)
        by_id = {l["id"]: l for l in db["locales"]}
        self.assertEqual(set(by_id), {"room_a", "door_a", "room_b", "door_b"})
        self.assertEqual(by_id["room_a"]["name"], "Room A")
        self.assertEqual((by_id["room_a"]["entered_through"], by_id["room_b"]["entered_through"]), ("door_a", "door_b"))
        relations = {(r["from"], r["to"], r["kind"]) for r in db["relations"]}
        self.assertIn(("door_a", "door_b", "corridor"), relations)
        for l in by_id.values():  # each pattern is a map set next to the database's directory
            self.assertGreaterEqual(len(l["patterns"]), 1, l)
            for p in l["patterns"]:
                self.assertTrue(os.path.isfile(os.path.join(os.path.dirname(database), p + ".yaml")), p)
        # The locales file without room B's door: the room has no door at its frame; a dataset locale the
        # building lacks is refused by name.
        without_b = os.path.join(self.tmp, "without_b.yaml")
        with open(without_b, "w") as f:
            f.write("\n".join(line for line in LOCALES.splitlines() if "door_b" not in line) + "\n")
        r = self.run_tool("locale_manager", "build_locale_database", "--locales", without_b, "--out",
                          os.path.join(self.tmp, "bad.yaml"))
        self.assertEqual(r.returncode, 1)
        self.assertIn("room 'room_b' has no door within 1 m", r.stderr)
        only_a = os.path.join(self.tmp, "only_a.yaml")
        with open(only_a, "w") as f:
            f.write("\n".join(line for line in LOCALES.splitlines() if "_b," not in line) + "\n")
        r = self.run_tool("locale_manager", "build_locale_database", "--locales", only_a, "--dataset", dataset,
                          "--out", os.path.join(self.tmp, "bad.yaml"))
        self.assertEqual(r.returncode, 1)
        self.assertRegex(r.stderr, "locale '(room|door)_b', which the building does not have")
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "bad.yaml")))

        # The same drive recorded as a bag: the same visits, the same laser maps.
        bag = os.path.join(self.tmp, "drive.bag")
        write_bag(bag)
        config = os.path.join(self.tmp, "laser.yaml")
        with open(config, "w") as f:
            f.write("locale_frame: odom\nplugins:\n  - {name: laser, type: locale_mapping::LaserPlugin}\n"
                    "laser:\n  topics: [scan]\n")
        from_bag = os.path.join(self.tmp, "bag_visits")
        r = self.run_tool("locale_mapping", "bag_to_maps", bag, from_bag, "--locales", locales, "--config", config)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("4 visits of 20 s or more to 4 locales", r.stdout)
        with open(os.path.join(dataset, "index.csv")) as f, open(os.path.join(from_bag, "index.csv")) as g:
            logged = [line.split(",")[10] for line in f.readlines()[1:]]
            bagged = [line.split(",")[10] for line in g.readlines()[1:]]
        self.assertEqual(bagged, logged, "the bag's visits are the log's")
        for map_set in logged:
            with open(os.path.join(dataset, map_set + "_laser.pgm"), "rb") as f, \
                    open(os.path.join(from_bag, map_set + "_laser.pgm"), "rb") as g:
                a, b = f.read(), g.read()
            # The same cells but for beams along cell edges, which LaserScan's float32 angles tip the other
            # way (measured: about 45 of 800 sensed cells); a map in the wrong frame differs almost everywhere.
            sensed = sum(1 for u in a[-10000:] if u != 255)  # 255: never sensed
            differing = sum(1 for u, v in zip(a[-10000:], b[-10000:]) if u != v)
            self.assertGreater(sensed, 300, map_set)
            self.assertLess(differing, 0.1 * sensed, "%s: the bag's laser map differs in %d of %d cells" %
                            (map_set, differing, sensed))
        r = self.run_tool("locale_mapping", "bag_to_maps", bag, from_bag, "walk", "--locales", locales)
        self.assertEqual(r.returncode, 1)
        self.assertIn("not both", r.stderr)


if __name__ == "__main__":
    unittest.main()
