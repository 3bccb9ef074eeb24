#!/usr/bin/env python3
"""The rosdep keys of every package.xml of the workspace, resolved for Debian 12 (bookworm) against the
rosdep rules of a rosdistro checkout, written as test/data/rosdep_debian12.yaml for the keys check
(test/scripts/rosdep_keys_check.py, which runs without the rules or a network).

    scripts/rosdep_keys.py ROSDISTRO_DIR [--out test/data/rosdep_debian12.yaml]

ROSDISTRO_DIR: a clone of github.com/ros/rosdistro (its rosdep/base.yaml, rosdep/python.yaml and
noetic/distribution.yaml); the repository's rosdep.yaml (rules for Debian 12 where the upstream ones do
not resolve there) is read after them. A key that is neither a package of the workspace, a ROS package of the noetic
distribution nor a rule of base.yaml / python.yaml with a Debian 12 entry is named and the script exits 1
without writing. Run it again after adding a key to a package.xml.
"""

import argparse
import glob
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
CODENAME = "bookworm"


def package_files(root=ROOT):
    return sorted(glob.glob(os.path.join(root, "src", "*", "package.xml")) +
                  glob.glob(os.path.join(root, "test", "package.xml")))


def read_package(path):
    """(name, [(tag, key)]) of one package.xml: every *depend element's key."""
    root = ET.parse(path).getroot()
    keys = [(e.tag, e.text.strip()) for e in root if e.tag.endswith("depend") and e.text]
    return root.find("name").text.strip(), keys


def debian_packages(rule):
    """The Debian 12 packages of one rule's `debian` entry: a list, or per codename ('*' for any), or per
    installer (apt's `packages`). None: no Debian 12 entry (only other codenames, or null)."""
    if isinstance(rule, list):
        return rule
    if isinstance(rule, dict):
        for codename in (CODENAME, "*"):
            if codename in rule:
                return debian_packages(rule[codename])
        if "apt" in rule:
            return debian_packages(rule["apt"])
        if "packages" in rule:
            return debian_packages(rule["packages"])
    return None


def load_rules(rosdistro):
    def read(path):
        full = os.path.join(rosdistro, path)
        if os.path.isfile(full):
            with open(full) as f:
                return yaml.safe_load(f)
        # A bare clone (no work tree): read the file at HEAD.
        out = subprocess.run(["git", "-C", rosdistro, "show", "HEAD:" + path], capture_output=True, text=True)
        if out.returncode != 0:
            raise SystemExit("rosdep_keys: %s has no %s" % (rosdistro, path))
        return yaml.safe_load(out.stdout)

    rules = {}
    for path in ("rosdep/base.yaml", "rosdep/python.yaml"):
        rules.update(read(path))
    with open(os.path.join(ROOT, "rosdep.yaml")) as f:
        for key, rule in (yaml.safe_load(f) or {}).items():
            rules.setdefault(key, {}).update(rule)
    ros_packages = set()
    for name, repository in read("noetic/distribution.yaml")["repositories"].items():
        release = repository.get("release") or {}
        ros_packages.update(release.get("packages") or ([name] if release else []))
    commit = subprocess.run(["git", "-C", rosdistro, "rev-parse", "HEAD"], capture_output=True, text=True).stdout
    return rules, ros_packages, commit.strip() or "unknown"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("rosdistro", help="a clone of github.com/ros/rosdistro")
    p.add_argument("--out", default=os.path.join(ROOT, "test", "data", "rosdep_debian12.yaml"))
    args = p.parse_args(argv)
    rules, ros_packages, commit = load_rules(args.rosdistro)
    packages = [read_package(path) for path in package_files()]
    workspace = {name for name, _ in packages}
    resolved, ros, problems = {}, set(), []
    for name, keys in packages:
        for tag, key in keys:
            if key in workspace:
                continue
            if key in rules:
                debian = debian_packages(rules[key].get("debian") if isinstance(rules[key], dict) else None)
                if debian:
                    resolved[key] = sorted(debian)
                else:
                    problems.append("%s: <%s>%s</%s>: the rule has no Debian 12 entry" % (name, tag, key, tag))
            elif key in ros_packages:
                ros.add(key)
            else:
                problems.append("%s: <%s>%s</%s>: not a rosdep key (neither a rule of base.yaml or python.yaml "
                                "nor a ROS noetic package)" % (name, tag, key, tag))
    if problems:
        print("\n".join("rosdep_keys: " + m for m in problems), file=sys.stderr)
        return 1
    text = ("# Written by scripts/rosdep_keys.py from ros/rosdistro %s: every rosdep key of the workspace's\n"
            "# package.xml files, system keys with their Debian 12 (%s) packages, ROS keys apart.\n" % (commit, CODENAME))
    text += yaml.safe_dump({"rosdistro_commit": commit, "system": resolved, "ros": sorted(ros)},
                           default_flow_style=None, sort_keys=True)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, args.out)
    print("rosdep_keys: %d system keys, %d ROS keys -> %s" % (len(resolved), len(ros), args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
