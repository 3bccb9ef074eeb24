#!/usr/bin/env python3
"""A building taught from a recording, without a world: a CARMEN log of a drive through two rooms and their
doorways, the building's locales file (log_to_maps --locales), log_to_maps cutting the visits into a
dataset, build_locale_database --locales making the database from the same file and the dataset: each
room entered through its door, the doors related, the visits as training map sets that load, and a
dataset locale the building lacks refused by name. No master."""

import math
import os
import shutil
import subprocess
import tempfile
import unittest

import yaml

from locale_test_support import tool

LOCALES = """locales:
  - {id: room_a, name: Room A, type: room, frame: [0, 2, 1.5707963], polygon: [[-2, 2], [2, 2], [2, 6], [-2, 6]]}
  - {id: door_a, type: door, frame: [0, 2, 1.5707963], polygon: [[-1, 0], [1, 0], [1, 2], [-1, 2]]}
  - {id: room_b, name: Room B, type: room, frame: [6, 2, 1.5707963], polygon: [[4, 2], [8, 2], [8, 6], [4, 6]]}
  - {id: door_b, type: door, frame: [6, 2, 1.5707963], polygon: [[5, 0], [7, 0], [7, 2], [5, 2]]}
"""


def drive(path):
    """One scan a second: 25 s in door A's region, 30 s in room A, out, along the corridor, 25 s in door B's
    region, 30 s in room B; a box of walls 2 m round the robot (the scans need not be true to map)."""
    stays = [((0.0, 1.0), 25), ((0.0, 3.5), 30), ((0.0, -1.0), 3), ((6.0, -1.0), 3), ((6.0, 1.0), 25),
             ((6.0, 3.5), 30)]
    t = 0
    with open(path, "w") as f:
        for (x, y), seconds in stays:
            for k in range(seconds):
                yk = y + 0.01 * k
                f.write("ODOM %.3f %.3f 1.5707963 0 0 0 %d host %d\n" % (x, yk, t, t))
                ranges = " ".join("%.3f" % (2.0 / max(abs(math.cos(math.radians(i - 90))), 0.3)) for i in range(181))
                f.write("FLASER 181 %s %.3f %.3f 1.5707963 %.3f %.3f 1.5707963 %d host %d\n" % (ranges, x, yk, x, yk, t, t))
                t += 1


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


if __name__ == "__main__":
    unittest.main()
