#!/usr/bin/env python3
"""Every command-line tool answers --help with its usage on stdout and exit code 0, without running
its job. No master."""

import os
import subprocess
import unittest

from locale_test_support import tool

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

TOOLS = [
    ("locale_core", "himm_insert_bench"),
    ("locale_features", "dataset_features"), ("locale_features", "figure41"), ("locale_features", "features_bench"),
    ("locale_import", "log_to_maps"), ("locale_import", "revisit_bench"),
    ("locale_localization", "route_bench"),
    ("locale_manager", "build_locale_database"),
    ("locale_mapping", "bag_to_maps"),
    ("locale_sim", "build_dataset"), ("locale_sim", "sim_drive_logs"), ("locale_sim", "sim_bench"),
    ("locale_sim", "vision_bench"),
    ("locale_world", "image_to_world"),
    ("locale_delivery", "deliver"), ("locale_delivery", "delivery_bench.py"),
    ("locale_lab", "locale_lab"), ("locale_lab", "lab_bench.py"), ("locale_lab", "lab_results_bench.py"),
]
SCRIPTS = ["run_floorplans.py", "rosdep_keys.py", "make_default_world.py"]


class ToolsHelp(unittest.TestCase):
    def check(self, command, name):
        run = subprocess.run(command + ["--help"], capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, "%s --help: exit %d\n%s" % (name, run.returncode, run.stderr))
        self.assertIn("usage:", run.stdout.lower(), "%s --help printed no usage on stdout" % name)

    def test_every_tool_has_help(self):
        for package, name in TOOLS:
            with self.subTest(tool=name):
                path = tool(package, name)
                command = ["/usr/bin/python3", path] if name.endswith(".py") or name in ("deliver", "locale_lab") else [path]
                self.check(command, name)

    def test_every_script_has_help(self):
        for name in SCRIPTS:
            with self.subTest(script=name):
                self.check(["/usr/bin/python3", os.path.join(ROOT, "scripts", name)], name)


if __name__ == "__main__":
    unittest.main()
