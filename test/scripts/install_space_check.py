#!/usr/bin/env python3
"""`catkin_make install` (this build's install target) and then roslaunch from the install space, in a clean
environment that has only the install space and Debian's ROS: the stack's packages resolve there, not in the
source tree; localization_sim.launch starts the simulator, the mapper, the locale manager and the localizer,
whose belief covers the built-in building's 20 locales; every launch file resolves its includes, arguments
and nodes there.

    install_space_check.py BUILD_DIR INSTALL_PREFIX
"""

import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import yaml

BUILD, PREFIX = sys.argv[1], sys.argv[2]
SOURCE = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


class InstallSpace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""))
        install = subprocess.run(["cmake", "--build", BUILD, "--target", "install", "--", "-j2"], env=env,
                                 capture_output=True, text=True, timeout=1200)
        assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
        cls.home = tempfile.mkdtemp(prefix="locale_install_home_")
        cls.port = free_port()
        # Nothing of the build's environment: the install space on top of Debian's ROS in /usr.
        cls.env = {"HOME": cls.home, "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "ROS_HOME": cls.home + "/ros",
                   "ROS_MASTER_URI": "http://localhost:%d" % cls.port}
        cls.database = os.path.join(PREFIX, "share", "locale_bringup", "maps", "eb_floor3.locales.yaml")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.home, ignore_errors=True)

    def installed(self, command, timeout=60):
        # local_setup: the install space without the workspaces it was configured on top of (a build
        # configured with devel/setup.bash sourced chains its devel space and sources there).
        return subprocess.run(["bash", "-c", "source %s/local_setup.bash && %s" % (PREFIX, command)], env=self.env,
                              capture_output=True, text=True, timeout=timeout)

    def test_1_packages_resolve_in_the_install_space(self):
        r = self.installed("echo $ROS_PACKAGE_PATH; for p in locale_bringup locale_mapping locale_localization "
                           "locale_sim_ros locale_delivery; do rospack find $p; done")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.split()
        for entry in lines[0].split(":"):
            self.assertTrue(entry.startswith(PREFIX) or entry.startswith("/usr"),
                            "the install space's package path reaches %s (a parent workspace?)" % entry)
        for found in lines[1:]:
            self.assertTrue(found.startswith(os.path.join(PREFIX, "share")), found)
        # The command-line tools on the PATH (locale_bringup's environment hook), from the install space.
        r = self.installed("which log_to_maps build_locale_database deliver teach bag_to_maps")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        for found in r.stdout.split():
            self.assertTrue(found.startswith(os.path.join(PREFIX, "lib")), found)
        for f in ("launch/localization_sim.launch", "launch/localization_robot.launch", "rviz/localization.rviz",
                  "maps/eb_floor3.world.yaml"):
            self.assertTrue(os.path.isfile(os.path.join(PREFIX, "share", "locale_bringup", f)), f)

    def test_2_every_launch_file_resolves(self):
        required = {"localization_robot.launch": "database:=%s rviz:=true teach:=true" % self.database,
                    "localization_sim.launch": "database:=%s" % self.database,
                    "localization_nodes.launch": "database:=%s planner:=true" % self.database,
                    "delivery_bench.launch": "database:=%s results:=%s/results.json" % (self.database, self.home)}
        expected = {"localization_robot.launch": ["/himm_mapper", "/locale_manager", "/locale_localizer",
                                                  "/delivery_planner", "/locale_teacher", "/rviz"],
                    "localization_sim.launch": ["/rome_simulator", "/himm_mapper", "/locale_localizer", "/rviz"],
                    "delivery_bench.launch": ["/rome_simulator", "/delivery_planner", "/delivery_bench"],
                    "demo_mapping.launch": ["/rome_simulator", "/himm_mapper", "/mapping_summary"]}
        launch_dir = os.path.join(PREFIX, "share", "locale_bringup", "launch")
        files = sorted(f for f in os.listdir(launch_dir) if f.endswith(".launch"))
        self.assertGreaterEqual(len(files), 8, files)
        for name in files:
            r = self.installed("roslaunch --nodes locale_bringup %s %s" % (name, required.get(name, "")))
            self.assertEqual(r.returncode, 0, "%s: %s" % (name, r.stdout + r.stderr))
            for node in expected.get(name, []):
                self.assertIn(node, r.stdout.split(), name)

    def test_2b_the_robots_names_reach_the_planner(self):
        r = self.installed("roslaunch --dump-params locale_bringup localization_robot.launch database:=%s "
                           "sonar_topic:=/pioneer/sonar{k}/range sonar_frame:=sonar{k}_link odom_topic:=/pioneer/odom "
                           "base_frame:=base_footprint bumper_topic:=/pioneer/bumper_{name} laser_topic:=/pioneer/scan "
                           "min_rejection_distance:=0.1" % self.database)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        params = yaml.safe_load(r.stdout)
        self.assertEqual(params["/delivery_planner/sonar_topic"], "/pioneer/sonar{k}/range")
        self.assertEqual(params["/delivery_planner/sonar_frame"], "sonar{k}_link")
        self.assertEqual(params["/delivery_planner/odom_topic"], "/pioneer/odom")
        self.assertEqual(params["/delivery_planner/base_frame"], "base_footprint")
        self.assertEqual(params["/locale_localizer/base_frame"], "base_footprint")
        # The mapper hears the same robot: its configuration's topics renamed by the same patterns.
        self.assertEqual(params["/himm_mapper/sonar/topic_pattern"], "/pioneer/sonar{k}/range")
        self.assertEqual(params["/himm_mapper/bumper/topic_pattern"], "/pioneer/bumper_{name}")
        self.assertEqual(params["/himm_mapper/laser/topic_pattern"], "/pioneer/scan")
        self.assertEqual(params["/himm_mapper/vision/odom_topic"], "/pioneer/odom")
        self.assertEqual(params["/locale_localizer/min_rejection_distance"], 0.1)

    def test_3_the_simulated_building_runs_from_the_install_space(self):
        launch = subprocess.Popen(
            ["bash", "-c", "source %s/local_setup.bash && exec roslaunch -p %d locale_bringup localization_sim.launch "
             "database:=%s rviz:=false planner:=false teleop:=false" % (PREFIX, self.port, self.database)],
            env=self.env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
        try:
            deadline, belief = time.time() + 90, None
            while time.time() < deadline and belief is None:
                r = self.installed("rostopic echo -n 1 /locale_localizer/belief", timeout=30)
                if r.returncode == 0 and "locale_ids" in r.stdout:
                    belief = r.stdout
                else:
                    time.sleep(1.0)
            self.assertIsNotNone(belief, "no belief from the installed localizer")
            message = yaml.safe_load(belief.split("\n---")[0])
            self.assertEqual(len(message["locale_ids"]), 20, belief)
            self.assertIn("door_d330", message["locale_ids"])
            nodes = self.installed("rosnode list").stdout.split()
            for node in ("/rome_simulator", "/himm_mapper", "/locale_manager", "/locale_localizer"):
                self.assertIn(node, nodes)
            status = self.installed("rostopic echo -n 1 /himm_mapper/status", timeout=30)
            self.assertIn("sonar", status.stdout, status.stdout + status.stderr)
        finally:
            os.killpg(launch.pid, signal.SIGINT)
            try:
                output, _ = launch.communicate(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(launch.pid, signal.SIGKILL)
                output, _ = launch.communicate()
        self.assertNotIn("[FATAL]", output)
        self.assertNotIn("process has died", output, output[-3000:])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[3:])
