"""A room whose name holds a comma and a double quote, through every tool that writes or reads it: the
dataset builder's index.csv, the feature table, the lab and the locale database (RFC 4180 quoting in the
CSV files, YAML quoting in the database)."""

import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import yaml

from locale_test_support import tool

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
WORLD = os.path.join(ROOT, "maps", "eb_floor3.world.yaml")
ROBOT = os.path.join(ROOT, "src", "locale_sim", "config", "rome.yaml")
NAME = 'Lab "3,12", east'


class QuotedNames(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="locale_quoted_names_")
        cls.world = os.path.join(cls.tmp, "world.yaml")
        with open(WORLD) as f:
            text = f.read()
        assert '"EB 312"' in text
        with open(cls.world, "w") as f:
            f.write(text.replace('"EB 312"', "'%s'" % NAME))
        cls.dataset = os.path.join(cls.tmp, "dataset")
        subprocess.run([tool("locale_sim", "build_dataset"), "--world", cls.world, "--robot", ROBOT, "--runs", "3",
                        "--jobs", "2", "--locales", "door_d312,room_eb312,door_d320,room_eb320", "--out", cls.dataset],
                       check=True, capture_output=True, timeout=600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def names_in(self, path):
        with open(path, newline="") as f:
            return {row["locale_id"]: row["locale_name"] for row in csv.DictReader(f)}

    def test_dataset_index_and_feature_table(self):
        names = self.names_in(os.path.join(self.dataset, "index.csv"))
        self.assertEqual(names["room_eb312"], NAME)
        self.assertEqual(names["door_d312"], NAME + " door")
        features = os.path.join(self.tmp, "features.csv")
        run = subprocess.run([tool("locale_features", "dataset_features"), "--dataset", self.dataset, "--out", features],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(self.names_in(features)["room_eb312"], NAME)
        with open(features, newline="") as f:
            self.assertEqual(len(list(csv.reader(f))), 1 + 12, "a header and 12 map sets")

    def test_lab(self):
        out = os.path.join(self.tmp, "lab")
        run = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "..", "scripts", "locale_lab"), "--dataset",
                              self.dataset, "--out", out, "--world", self.world, "--bootstrap", "5"],
                             capture_output=True, text=True, timeout=600)
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(os.path.join(out, "results.json")) as f:
            results = json.load(f)
        self.assertIn(NAME, results["room"]["class_names"])
        self.assertIn(NAME + " door", results["door"]["class_names"])

    def test_locale_database(self):
        database = os.path.join(self.tmp, "building.locales.yaml")
        run = subprocess.run([tool("locale_manager", "build_locale_database"), "--world", self.world, "--dataset",
                              self.dataset, "--out", database], capture_output=True, text=True, timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(database) as f:
            locales = {l["id"]: l for l in yaml.safe_load(f)["locales"]}
        self.assertEqual(locales["room_eb312"]["name"], NAME)
        self.assertEqual(len(locales["room_eb312"]["patterns"]), 3)


if __name__ == "__main__":
    unittest.main()
