#!/usr/bin/env python3
"""Every package.xml's dependencies are rosdep keys that resolve on Debian 12, and every Python module a
package imports is declared. No master, no network: the keys' resolution against ros/rosdistro's rules
was written by scripts/rosdep_keys.py into test/data/rosdep_debian12.yaml (its commit is named there).

- A key is a package of the workspace, a ROS package this machine has (Debian's ROS packages install
  their package.xml where rospkg finds it), or a system key of the resolution file.
- A system key's Debian packages are installed here or offered by apt (what `rosdep install` would need).
- A third-party module imported by a package's Python files is declared by the key that provides it.
"""

import ast
import glob
import os
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

import rospkg
import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
RESOLUTION = os.path.join(ROOT, "test", "data", "rosdep_debian12.yaml")
REGENERATE = "run scripts/rosdep_keys.py ROSDISTRO_CLONE after changing a package.xml"

# The key that provides a module, for the third-party modules our Python imports.
MODULE_KEYS = {
    "numpy": "python3-numpy", "cv2": "python3-opencv", "sklearn": "python3-sklearn",
    "matplotlib": "python3-matplotlib", "PIL": "python3-pil", "yaml": "python3-yaml",
    "rospkg": "python3-rospkg",
}
# Modules of ROS packages that are not the package's own name.
ROS_MODULES = {"rospy": "rospy", "rostest": "rostest", "rosbag": "rosbag", "roslib": "roslib",
               "actionlib": "actionlib", "tf2_ros": "tf2_ros", "rosunit": "rostest"}


def packages():
    """{name: (directory, [(tag, key)])} of every package.xml of the workspace."""
    out = {}
    for path in sorted(glob.glob(os.path.join(ROOT, "src", "*", "package.xml")) +
                       [os.path.join(ROOT, "test", "package.xml")]):
        root = ET.parse(path).getroot()
        keys = [(e.tag, e.text.strip()) for e in root if e.tag.endswith("depend") and e.text]
        out[root.find("name").text.strip()] = (os.path.dirname(path), keys)
    return out


def python_files(directory):
    """The package's Python files: *.py anywhere, and scripts without an extension whose first line
    names python."""
    files = [p for p in glob.glob(os.path.join(directory, "**", "*.py"), recursive=True)
             if os.path.basename(p) != "setup.py"]  # catkin's setup.py: the catkin buildtool's
    for path in glob.glob(os.path.join(directory, "scripts", "*")):
        if os.path.isfile(path) and "." not in os.path.basename(path):
            with open(path, errors="replace") as f:
                if "python" in f.readline():
                    files.append(path)
    return sorted(files)


def imported_modules(path):
    with open(path) as f:
        tree = ast.parse(f.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name.split(".")[0]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module.split(".")[0]


def apt_has(package):
    installed = subprocess.run(["dpkg-query", "-W", "-f=${Status}", package], capture_output=True, text=True)
    if installed.returncode == 0 and "install ok installed" in installed.stdout:
        return True
    policy = subprocess.run(["apt-cache", "policy", package], capture_output=True, text=True).stdout
    return "Candidate:" in policy and "Candidate: (none)" not in policy


class RosdepKeys(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(RESOLUTION) as f:
            cls.resolution = yaml.safe_load(f)
        cls.packages = packages()
        cls.ros = rospkg.RosPack()

    def ros_package_here(self, key):
        try:
            self.ros.get_path(key)
            return True
        except rospkg.ResourceNotFound:
            return False

    def test_every_key_resolves(self):
        problems = []
        for name, (_, keys) in self.packages.items():
            for tag, key in keys:
                if key in self.packages:
                    continue
                if key in self.resolution["ros"]:
                    if not self.ros_package_here(key):
                        problems.append("%s: <%s>%s: a ROS package this machine does not have" % (name, tag, key))
                elif key not in self.resolution["system"]:
                    problems.append("%s: <%s>%s: not in %s (%s)" % (name, tag, key, RESOLUTION, REGENERATE))
        self.assertEqual(problems, [], "\n".join(problems))

    def test_system_keys_give_debian_12_packages(self):
        missing = ["%s -> %s" % (key, package) for key, debian in sorted(self.resolution["system"].items())
                   for package in debian if not apt_has(package)]
        self.assertEqual(missing, [], "Debian packages neither installed nor offered by apt: %s" % missing)

    def test_python_imports_are_declared(self):
        stdlib = set(sys.stdlib_module_names)
        owner = {}  # module -> the workspace package whose Python files or modules hold it
        for name, (directory, _) in self.packages.items():
            for path in python_files(directory):
                owner.setdefault(os.path.splitext(os.path.basename(path))[0], name)
            for module in glob.glob(os.path.join(directory, "src", "*")):
                owner.setdefault(os.path.basename(module), name)
            owner.setdefault(name + "_py", name)  # a package's binding (locale_lab_py)
        problems = []
        for name, (directory, keys) in self.packages.items():
            declared = {key for _, key in keys} | {name}
            for path in python_files(directory):
                for module in sorted(set(imported_modules(path))):
                    if module in stdlib:
                        continue
                    key = owner.get(module) or MODULE_KEYS.get(module) or ROS_MODULES.get(module) or module
                    if key not in declared:
                        problems.append("%s: %s imports %s: declare <exec_depend> or <test_depend> %s" %
                                        (name, os.path.relpath(path, ROOT), module, key))
        self.assertEqual(problems, [], "\n".join(problems))

    def test_an_unknown_key_is_named(self):
        # The check itself: a key nobody resolved is reported with the package that names it.
        self.packages = dict(self.packages)
        directory, keys = self.packages["locale_features"]
        self.packages["locale_features"] = (directory, keys + [("depend", "libfftw3-dev")])
        with self.assertRaises(AssertionError) as failure:
            self.test_every_key_resolves()
        self.assertIn("locale_features: <depend>libfftw3-dev: not in", str(failure.exception))


if __name__ == "__main__":
    unittest.main()
