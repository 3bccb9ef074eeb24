"""A laser-only dataset through the lab: two box-shaped rooms, three visits each, in one CARMEN log of a
drive; locale_import's log_to_maps cuts it into visits (its index.csv) and the lab classifies them with
the laser map standing in for the sonar's, as `make report DATASET=...` would."""

import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

from locale_test_support import tool

HERE = os.path.dirname(os.path.realpath(__file__))
# Two rooms side by side along x (walls: x0, y0, x1, y1 in the log's frame), different in size.
ROOMS = {"room_small": (0.0, 0.0, 3.0, 2.5), "room_large": (10.0, 0.0, 16.0, 4.5)}
BEAMS = 181


def box_range(box, x, y, heading):
    dx, dy = math.cos(heading), math.sin(heading)
    best = math.inf
    for wall, d, origin in ((box[0], dx, x), (box[2], dx, x), (box[1], dy, y), (box[3], dy, y)):
        if abs(d) > 1e-12 and (wall - origin) / d > 0:
            best = min(best, (wall - origin) / d)
    return best


def write_drive(path):
    """Each room visited three times (25 s, one scan a second, a slow turn at a slightly different place),
    the robot jumping between rooms in between."""
    t = 0.0
    with open(path, "w") as f:
        f.write("# CARMEN Logfile\n")
        for visit in range(3):
            for name, box in sorted(ROOMS.items()):
                cx, cy = (box[0] + box[2]) / 2 + 0.15 * visit, (box[1] + box[3]) / 2 - 0.1 * visit
                for k in range(25):
                    x, y, th = cx + 0.02 * k, cy, 0.25 * k + visit
                    ranges = " ".join("%.3f" % box_range(box, x, y, th - math.pi / 2 + i * math.pi / (BEAMS - 1))
                                      for i in range(BEAMS))
                    f.write("ODOM %.3f %.3f %.4f 0 0 0 %.1f host %.1f\n" % (x, y, th, t, t))
                    f.write("FLASER %d %s %.3f %.3f %.4f %.3f %.3f %.4f %.1f host %.1f\n" % (
                        BEAMS, ranges, x, y, th, x, y, th, t, t))
                    t += 1.0
                t += 5.0  # between the rooms


class LabOnLaserDataset(unittest.TestCase):
    def test_two_rooms_from_a_laser_log_are_told_apart(self):
        tmp = tempfile.mkdtemp(prefix="locale_lab_laser_")
        try:
            log, locales, data, out = (os.path.join(tmp, n) for n in ("drive.clf", "locales.yaml", "dataset", "out"))
            write_drive(log)
            with open(locales, "w") as f:
                f.write("locales:\n")
                for name, (x0, y0, x1, y1) in sorted(ROOMS.items()):
                    f.write("  - {id: %s, type: room, frame: [%g, %g, 1.5707963], polygon: [[%g, %g], [%g, %g], "
                            "[%g, %g], [%g, %g]]}\n" % (name, (x0 + x1) / 2, y0, x0, y0, x1, y0, x1, y1, x0, y1))
            cut = subprocess.run([tool("locale_import", "log_to_maps"), log, data, "--locales", locales],
                                 capture_output=True, text=True, timeout=120)
            self.assertEqual(cut.returncode, 0, cut.stdout + cut.stderr)
            self.assertIn("6 visits", cut.stdout)
            lab = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "..", "scripts", "locale_lab"), "--dataset",
                                  data, "--out", out, "--bootstrap", "20"], capture_output=True, text=True, timeout=300)
            self.assertEqual(lab.returncode, 0, lab.stderr)
            self.assertIn("the laser map stands in for the sonar's", lab.stderr)
            with open(os.path.join(out, "results.json")) as f:
                rooms = json.load(f)["room"]
            self.assertEqual(rooms["patterns"], 6)
            for name in ("thesis_3nn", "thesis_mmd", "log_bayes_shrinkage", "aligned_1nn"):
                p = rooms["pipelines"][name]
                self.assertEqual(sum(map(sum, p["confusion"])), 6, name)
                self.assertLessEqual(p["loo_error"], 1 / 6, "%s: two rooms this different" % name)
            self.assertTrue(all(f.endswith("_S") for f in rooms["pipelines"]["thesis_mmd"]["features"]),
                            "the laser map's features carry the sonar's name")
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
