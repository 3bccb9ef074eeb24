#!/usr/bin/python3
"""`scripts/run_floorplans.py` (make floorplans) end to end on a floor plan the test draws: three rooms in a
row, the outer two alike, empty and furnished. The table and its rows, the report section, a resumed run,
rows taken from a kept folder, a plan image that changed, a row made by other code, and a folder
without plans."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from PIL import Image

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
RUN_FLOORPLANS = os.path.join(ROOT, "scripts", "run_floorplans.py")
OPTIONS = ["--runs", "3", "--bootstrap", "20"]


def draw_building(folder, name):
    """12.5 m x 5 m at 5 cm a pixel: rooms 4.4 m, 3.3 m and 4.4 m wide, a 1 m doorway in each dividing wall,
    which the label image closes with a dark line; the furnished plan adds a table to the first room."""
    w, h = 250, 100
    plan = np.full((h, w), 255, np.uint8)
    plan[:2, :] = plan[-2:, :] = plan[:, :2] = plan[:, -2:] = 0
    for x in (90, 158):
        plan[:40, x:x + 2] = plan[60:, x:x + 2] = 0
    labels = plan.copy()
    for x in (90, 158):
        labels[40:60, x] = 0
    furnished = plan.copy()
    furnished[70:85, 30:60] = 0
    Image.fromarray(plan).save(os.path.join(folder, name + ".png"))
    Image.fromarray(furnished).save(os.path.join(folder, name + "_furnitures.png"))
    Image.fromarray(labels).save(os.path.join(folder, name + "_gt_segmentation.png"))


def run(folder, out, *extra):
    return subprocess.run([sys.executable, RUN_FLOORPLANS, folder, out] + OPTIONS + list(extra),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


class FloorplansCommand(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.mkdtemp(prefix="floorplans_command_")
        cls.plans = os.path.join(cls.scratch, "plans")
        os.makedirs(cls.plans)
        draw_building(cls.plans, "three_rooms")
        cls.out = os.path.join(cls.scratch, "out")
        cls.report = os.path.join(cls.scratch, "report.md")
        with open(cls.report, "w") as f:
            f.write("# The lab's report\n")
        cls.first = run(cls.plans, cls.out, "--report", cls.report)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch, ignore_errors=True)

    def test_table_rows_and_report(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        with open(os.path.join(self.out, "floorplans.json")) as f:
            summary = json.load(f)
        rows = summary["buildings"]
        self.assertEqual([(r["building"], r["variant"]) for r in rows],
                         [("three_rooms", "empty"), ("three_rooms", "furnished")])
        for r in rows:
            self.assertNotIn("error", r)
            for t in ("room", "door"):
                # A locale the robot could map only once is reported apart, not scored.
                self.assertEqual(r[t]["classes"] + r[t]["seen_once"], 3 if t == "room" else 2, (r["variant"], t))
                for e in (r[t]["thesis_mmd"], r[t]["thesis_3nn"], r[t]["best_e632"],
                          r[t]["without_vision"]["best_e632"]):
                    self.assertTrue(0.0 <= e <= 1.0)
            # Recognised along routes on the graph of the plan's doorways and rooms (run 3 held out).
            route = r["route"]
            self.assertGreaterEqual(route["recognitions"], 2 * 50, "a door and its room at least, per route")
            self.assertEqual(route["kidnaps"], 49)
            for share in (route["accuracy_with_priors"], route["accuracy_without_priors"]):
                self.assertTrue(0.0 <= share <= 1.0)
        # Two door lines, each one doorway (one locale) though two rooms list it.
        self.assertEqual(summary["plans"]["three_rooms"], {"doorways": 2, "rooms": 3, "look_alike_rooms": 2})
        self.assertEqual(summary["overall"]["all"]["room"]["best"]["n"], 2)
        self.assertEqual(summary["overall"]["all"]["door"]["best_without_vision"]["n"], 2)
        self.assertEqual(summary["texture_seed"], 1)
        # The plan's walls textured for the cameras, each room its own paint.
        with open(os.path.join(self.out, "three_rooms_empty", "world.yaml")) as f:
            world = f.read()
        self.assertIn("bands:", world)
        with open(os.path.join(self.out, "floorplans.md")) as f:
            table = f.read()
        self.assertIn("| three_rooms | empty | 2 of 3 | 3 |", table)
        self.assertIn("| three_rooms | furnished | 2 of 3 | 3 |", table)
        self.assertIn("Recognition along routes", table)
        self.assertIn("What the cameras add", table)
        with open(self.report) as f:
            report = f.read()
        self.assertTrue(report.startswith("# The lab's report"), "the report's own text is kept")
        self.assertIn("## The floor-plan experiment", report)

    def test_a_second_run_takes_the_finished_rows(self):
        again = run(self.plans, self.out)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual(again.stderr.count("from the earlier run"), 2, again.stderr)

    def test_routes_made_again_alone(self):
        before = {}
        for variant in ("empty", "furnished"):
            with open(os.path.join(self.out, "three_rooms_" + variant, "row.json")) as f:
                before[variant] = json.load(f)
        again = run(self.plans, self.out, "--routes-only")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual(again.stderr.count("routes recomputed"), 2, again.stderr)
        for variant in ("empty", "furnished"):
            with open(os.path.join(self.out, "three_rooms_" + variant, "row.json")) as f:
                after = json.load(f)
            self.assertEqual(after["inputs"], before[variant]["inputs"], "the row is still the one it was")
            self.assertEqual(after["row"]["room"], before[variant]["row"]["room"], "the lab's figures untouched")
            self.assertTrue(after["row"]["route"]["code"], "the route marked with the commit that made it")
            self.assertEqual(after["row"]["route"]["recognitions"], before[variant]["row"]["route"]["recognitions"])
        once_more = run(self.plans, self.out, "--routes-only")
        self.assertEqual(once_more.returncode, 0, once_more.stderr)
        self.assertEqual(once_more.stderr.count("routes of this commit already"), 2, once_more.stderr)

    def test_kept_rows_are_taken_unless_their_image_changed(self):
        kept = os.path.join(self.scratch, "kept")
        os.makedirs(kept)
        for variant in ("empty", "furnished"):
            shutil.copy(os.path.join(self.out, "three_rooms_%s" % variant, "row.json"),
                        os.path.join(kept, "three_rooms_%s.json" % variant))
        changed = os.path.join(self.scratch, "changed")
        shutil.copytree(self.plans, changed)
        furnished = os.path.join(changed, "three_rooms_furnitures.png")
        image = np.array(Image.open(furnished))
        image[20:30, 200:220] = 0  # a cupboard in the third room
        Image.fromarray(image).save(furnished)
        fresh = os.path.join(self.scratch, "fresh")
        result = run(changed, fresh, "--rows", kept)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("three_rooms empty: rooms", result.stderr)
        lines = [l for l in result.stderr.splitlines() if l.startswith("run_floorplans: three_rooms")]
        self.assertEqual(len(lines), 2, result.stderr)
        self.assertIn("from " + os.path.join(kept, "three_rooms_empty.json"), lines[0])
        self.assertNotIn("from ", lines[1], "the furnished plan changed: built again")
        self.assertTrue(os.path.isfile(os.path.join(fresh, "three_rooms_empty", "row.json")))

    def test_kept_rows_of_other_code_are_built_again(self):
        kept = os.path.join(self.scratch, "kept_other_code")
        os.makedirs(kept)
        for variant in ("empty", "furnished"):
            with open(os.path.join(self.out, "three_rooms_%s" % variant, "row.json")) as f:
                saved = json.load(f)
            if variant == "empty":
                saved["inputs"]["code"] = "0" * 64  # made before some fix
            with open(os.path.join(kept, "three_rooms_%s.json" % variant), "w") as f:
                json.dump(saved, f)
        result = run(self.plans, os.path.join(self.scratch, "fresh_other_code"), "--rows", kept)
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = [l for l in result.stderr.splitlines() if l.startswith("run_floorplans: three_rooms")]
        self.assertNotIn("from ", lines[0], "the empty row came from other code: built again")
        self.assertIn("from " + os.path.join(kept, "three_rooms_furnished.json"), lines[1])

    def test_a_folder_without_plans_is_refused_by_name(self):
        empty = os.path.join(self.scratch, "no_plans")
        os.makedirs(empty)
        result = run(empty, os.path.join(self.scratch, "unused"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("no NAME_gt_segmentation.png in " + empty, result.stderr)


if __name__ == "__main__":
    unittest.main()
