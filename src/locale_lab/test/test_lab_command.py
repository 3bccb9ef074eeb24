"""The lab command end to end: a small dataset the simulator builds (3 runs per locale), the report
and results.json in their documented shape, two buildings in one experiment with a locale seen once, locales
left out, and bad input (a corrupt map file, a short index row, a missing index)."""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

from locale_test_support import tool

HERE = os.path.dirname(os.path.realpath(__file__))  # catkin_ws/src links here: resolve it
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
WORLD = os.path.join(ROOT, "maps", "eb_floor3.world.yaml")
ROBOT = os.path.join(ROOT, "src", "locale_sim", "config", "rome.yaml")
PIPELINE_KEYS = {"classifier", "features", "loo_error", "e0_error", "e632_error", "e632_ci", "confusion"}


def lab(*args):
    tool = os.path.join(HERE, "..", "scripts", "locale_lab")
    return subprocess.run(["/usr/bin/python3", tool] + list(args), capture_output=True, text=True, timeout=600)


class LabCommand(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="locale_lab_test_")
        cls.dataset = os.path.join(cls.tmp, "dataset")
        build = tool("locale_sim", "build_dataset")
        subprocess.run([build, "--world", WORLD, "--robot", ROBOT, "--runs", "3", "--seed", "5", "--jobs", "2",
                        "--out", cls.dataset], check=True, capture_output=True, timeout=600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_report_and_results_in_the_documented_shape(self):
        out = os.path.join(self.tmp, "out")
        run = lab("--dataset", self.dataset, "--out", out, "--world", WORLD, "--bootstrap", "20")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("thesis_mmd", run.stdout)
        self.assertIn("E632", run.stdout.splitlines()[0], "the headline table comes first")
        with open(os.path.join(out, "results.json")) as f:
            results = json.load(f)
        for t in ("room", "door"):
            r = results[t]
            self.assertIn(r["best"], r["pipelines"])
            for name in ("thesis_mmd", "thesis_3nn", "aligned_1nn", "visit_fused_1nn"):
                self.assertTrue(PIPELINE_KEYS <= set(r["pipelines"][name]), name)
                p = r["pipelines"][name]
                self.assertEqual(len(p["confusion"]), 10)
                self.assertEqual(sum(map(sum, p["confusion"])), 30, "every pattern once in the LOO confusion")
                self.assertLessEqual(p["e632_ci"][0], p["e632_error"])
                self.assertLessEqual(p["e632_error"], p["e632_ci"][1])
            self.assertEqual(len(r["pipelines"]["thesis_mmd"]["features"]), 5)
            self.assertEqual(len(r["pipelines"]["thesis_3nn"]["selection"]), 16 if t == "room" else 24)
        self.assertEqual(sum(results["agreement"][k] for k in ("both_right", "one_wrong", "both_wrong")), 30)
        with open(os.path.join(out, "report.md")) as f:
            report = f.read()
        for table in ("Table 5.1", "Table 5.2", "Table 5.4", "Table 5.5", "Table 5.6", "Unknown locales",
                      "Figure 4.3", "Figure 5.2"):
            self.assertIn(table, report)
        for figure in ("fig_star_rooms.png", "fig_star_doors.png", "fig_scatter_rooms.png", "fig_scatter_doors.png"):
            with open(os.path.join(out, figure), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", figure)

    def test_a_real_like_dataset_and_its_bench_lines(self):
        real_like = os.path.join(self.tmp, "real_like")
        robot = os.path.join(ROOT, "src", "locale_sim", "config", "rome_front_laser.yaml")
        subprocess.run([tool("locale_sim", "build_dataset"), "--world", WORLD, "--robot", robot, "--runs", "3",
                        "--seed", "5", "--jobs", "2", "--real-like", "--people", "2", "--out", real_like],
                       check=True, capture_output=True, timeout=600)
        self.assertTrue(os.path.isfile(os.path.join(real_like, "door_d330", "door_d330_run01_laser.pgm")))
        self.assertFalse(os.path.exists(os.path.join(real_like, "door_d330", "door_d330_run01_sonar.pgm")))
        out = os.path.join(self.tmp, "out_real_like")
        run = lab("--dataset", real_like, "--out", out, "--world", WORLD, "--bootstrap", "10")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("laser map stands in", run.stderr)
        bench = os.path.join(HERE, "..", "scripts", "lab_results_bench.py")
        results = os.path.join(out, "results.json")
        lines = subprocess.run(["/usr/bin/python3", bench, results, "--prefix", "real_like"], capture_output=True,
                               text=True, timeout=60, check=True).stdout.splitlines()
        with open(results) as f:
            r = json.load(f)
        self.assertEqual(len(lines), 2)
        for line, kind, peer in zip(lines, ("room", "door"), ("thesis_mmd", "thesis_3nn")):
            entry = json.loads(line)
            self.assertEqual(entry["bench"], "real_like_%ss_e632" % kind)
            self.assertEqual(entry["peer_name"], peer)
            self.assertEqual(entry["pipeline"], r[kind]["best"])
            self.assertAlmostEqual(entry["ours"], 100 * r[kind]["pipelines"][r[kind]["best"]]["e632_error"], places=1)
            self.assertAlmostEqual(entry["peer"], 100 * r[kind]["pipelines"][peer]["e632_error"], places=1)
        broken = os.path.join(self.tmp, "broken_results.json")
        with open(broken, "w") as f:
            f.write("{\"room\": {}}")
        run = subprocess.run(["/usr/bin/python3", bench, broken, "--prefix", "x"], capture_output=True, text=True,
                             timeout=60)
        self.assertEqual(run.returncode, 1)
        self.assertIn("broken_results.json", run.stderr)

    def test_a_corrupt_map_file_is_named_and_skipped(self):
        broken = os.path.join(self.tmp, "broken")
        shutil.copytree(self.dataset, broken)
        victim = os.path.join(broken, "room_eb312", "room_eb312_run01.tiff")
        with open(victim, "wb") as f:
            f.write(b"not a tiff")
        out = os.path.join(self.tmp, "out_broken")
        run = lab("--dataset", broken, "--out", out, "--bootstrap", "5")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("room_eb312/room_eb312_run01", run.stderr)
        self.assertIn("skipped", run.stderr)
        with open(os.path.join(out, "results.json")) as f:
            results = json.load(f)
        self.assertEqual(results["room"]["patterns"], 29)
        self.assertNotIn("visit_fused_1nn", results["room"]["pipelines"], "no world given: no visit pairing")

    def test_a_short_index_row_is_named_and_skipped(self):
        # A fuzzed index row cut to 4 fields used to end the lab in a traceback.
        short = os.path.join(self.tmp, "short")
        shutil.copytree(self.dataset, short)
        index = os.path.join(short, "index.csv")
        with open(index) as f:
            lines = f.read().splitlines()
        lines[4] = ",".join(lines[4].split(",")[:4])
        with open(index, "w") as f:
            f.write("\n".join(lines) + "\n")
        run = lab("--dataset", short, "--out", os.path.join(self.tmp, "out_short"), "--bootstrap", "5")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("line 5: only 4 of", run.stderr)
        self.assertNotIn("Traceback", run.stderr)

    def test_two_buildings_in_one_experiment_and_a_locale_seen_once(self):
        # Two copies of the dataset as two buildings; in the second, room_eb312 has one map set left.
        north, south = os.path.join(self.tmp, "north"), os.path.join(self.tmp, "south")
        shutil.copytree(self.dataset, north)
        shutil.copytree(self.dataset, south)
        index = os.path.join(south, "index.csv")
        with open(index) as f:
            lines = [l for l in f.read().splitlines() if "room_eb312_run01" not in l and "room_eb312_run02" not in l]
        with open(index, "w") as f:
            f.write("\n".join(lines) + "\n")
        out = os.path.join(self.tmp, "out_two")
        run = lab("--dataset", north, south, "--world", WORLD, WORLD, "--out", out, "--bootstrap", "5")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("rooms seen once, no leave-one-out score: south/room_eb312", run.stderr)
        with open(os.path.join(out, "results.json")) as f:
            results = json.load(f)
        self.assertEqual(results["room"]["classes"], 19, "each building's rooms apart, the one seen once out")
        self.assertEqual(results["room"]["patterns"], 57)
        self.assertIn("north/room_eb312", results["room"]["class_ids"])
        self.assertNotIn("south/room_eb312", results["room"]["class_ids"])
        self.assertEqual(results["seen_once"]["room"][0]["id"], "south/room_eb312")
        self.assertEqual(results["door"]["classes"], 20)
        with open(os.path.join(out, "report.md")) as f:
            self.assertIn("seen once: no leave-one-out score", f.read())
        run = lab("--dataset", north, south, "--world", WORLD, "--out", out)
        self.assertEqual(run.returncode, 2)
        self.assertIn("one world file per dataset", run.stderr)

    def test_sensed_overlap_full_circle_confined_rooms_and_locale_models_are_options(self):
        for option, key in (("--sensed-overlap", "sensed_overlap"), ("--full-circle", "full_circle"),
                            ("--confine-rooms", "confine_rooms"), ("--locale-models", "locale_models")):
            out = os.path.join(self.tmp, "out" + option.replace("-", "_"))
            run = lab("--dataset", self.dataset, "--out", out, "--bootstrap", "5", option)
            self.assertEqual(run.returncode, 0, run.stderr)
            with open(os.path.join(out, "results.json")) as f:
                results = json.load(f)
            self.assertTrue(results[key], option)
            for t in ("room", "door"):
                self.assertLessEqual(results[t]["pipelines"]["aligned_1nn"]["loo_error"], 0.5, (option, t))
                self.assertEqual("locale_model_1nn" in results[t]["pipelines"], option == "--locale-models")
        for t in ("room", "door"):  # one model a locale, fused from its whole-room explorations
            self.assertLessEqual(results[t]["pipelines"]["locale_model_1nn"]["loo_error"], 0.5, t)

    def test_locales_left_out_and_an_unknown_one_refused(self):
        out = os.path.join(self.tmp, "out_left_out")
        run = lab("--dataset", self.dataset, "--out", out, "--world", WORLD, "--bootstrap", "5",
                  "--leave-out", "room_eb350", "door_d350")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("left out: room_eb350, door_d350", run.stderr)
        with open(os.path.join(out, "results.json")) as f:
            results = json.load(f)
        self.assertEqual(results["left_out"], ["room_eb350", "door_d350"])
        for t, gone in (("room", "room_eb350"), ("door", "door_d350")):
            self.assertEqual(results[t]["classes"], 9)
            self.assertEqual(results[t]["patterns"], 27)
            self.assertNotIn(gone, results[t]["class_ids"])
        run = lab("--dataset", self.dataset, "--out", out, "--leave-out", "room_eb999")
        self.assertEqual(run.returncode, 2)
        self.assertIn("--leave-out: no locale room_eb999", run.stderr)

    def test_a_sensor_left_out_and_the_aligning_or_an_absent_one_refused(self):
        out = os.path.join(self.tmp, "out_without_vision")
        run = lab("--dataset", self.dataset, "--out", out, "--bootstrap", "5", "--without-sensors", "vision")
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(os.path.join(out, "results.json")) as f:
            results = json.load(f)
        self.assertEqual(results["without_sensors"], ["vision"])
        for t in ("room", "door"):
            for name in ("thesis_3nn", "thesis_mmd"):
                chosen = [step["name"] for step in results[t]["pipelines"][name]["selection"]]
                self.assertTrue(chosen, (t, name))
                self.assertFalse([c for c in chosen if c.endswith("_V")], (t, name, chosen))
        for sensor, message in (("sonar", "aligns every match"), ("camera", "no map set has a camera map")):
            run = lab("--dataset", self.dataset, "--out", out, "--without-sensors", sensor)
            self.assertEqual(run.returncode, 2, sensor)
            self.assertIn(message, run.stderr)

    def test_a_missing_index_and_a_bad_option_are_refused(self):
        run = lab("--dataset", os.path.join(self.tmp, "nowhere"), "--out", os.path.join(self.tmp, "o"))
        self.assertEqual(run.returncode, 2)
        self.assertIn("index.csv", run.stderr)
        run = lab("--dataset", self.dataset, "--bootstrap", "0")
        self.assertNotEqual(run.returncode, 0)
        self.assertIn("--bootstrap", run.stderr)


if __name__ == "__main__":
    unittest.main()
