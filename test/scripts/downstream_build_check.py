#!/usr/bin/env python3
"""A package of another workspace builds against locale_core and locale_features with only what they
export (test/downstream_example: find_package(catkin COMPONENTS locale_core locale_features), no
OpenCV, Eigen or MRPT of its own), then runs. The workspace overlays this one (its setup.bash sourced,
as ctest's environment has it)."""

import os
import shutil
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
EXAMPLE = os.path.join(HERE, "..", "downstream_example")


class DownstreamBuild(unittest.TestCase):
    def test_a_downstream_workspace_builds_and_runs(self):
        workspace = tempfile.mkdtemp(prefix="locale_downstream_")
        try:
            package = os.path.join(workspace, "src", "locale_downstream_example")
            # The example carries a CATKIN_IGNORE so that this workspace does not build it: leave it behind.
            shutil.copytree(EXAMPLE, package, ignore=shutil.ignore_patterns("CATKIN_IGNORE"))
            # catkin_make takes the workspace from $PWD, not from the process's directory: name it.
            env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""), PWD=workspace)
            build = subprocess.run(["catkin_make", "--directory", workspace, "-DCATKIN_ENABLE_TESTING=OFF",
                                    "-DCMAKE_BUILD_TYPE=Release"],
                                   cwd=workspace, env=env, capture_output=True, text=True, timeout=600)
            self.assertEqual(build.returncode, 0, build.stdout[-3000:] + build.stderr[-3000:])
            run = subprocess.run([os.path.join(workspace, "devel", "lib", "locale_downstream_example", "grid_moments")],
                                 capture_output=True, text=True, timeout=60)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn("cells 10000 empty 0 mu00 300.0", run.stdout)  # 20 cells of certainty 15
        finally:
            shutil.rmtree(workspace, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
