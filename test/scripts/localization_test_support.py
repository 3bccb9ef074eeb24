"""Shared by the localization rostests: the package tools, and a locale database trained on a small
dataset the simulator builds (no downloaded data)."""

import os
import subprocess

import roslib.packages


def tool(package, name):
    """An executable of a package, found as roslaunch finds it (Debian's ROS has no rosrun)."""
    return roslib.packages.find_node(package, name)[0]


def start_node(package, executable, name, params):
    """Sets the node's private params and starts it in the background (stop it with stop_node). Its
    output goes to <ROS log directory>/<name>.out (what a failed rostest is diagnosed from)."""
    import rospkg
    import rospy

    for key, value in params.items():
        rospy.set_param("/%s/%s" % (name, key), value)
    log_dir = rospkg.get_log_dir()
    os.makedirs(log_dir, exist_ok=True)
    with open(os.path.join(log_dir, name + ".out"), "w") as out:
        env = dict(os.environ, ROSCONSOLE_STDOUT_LINE_BUFFERED="1")  # roscpp's lines as they come
        return subprocess.Popen([tool(package, executable), "__name:=" + name], stdout=out,
                                stderr=subprocess.STDOUT, env=env)


def stop_node(process):
    process.terminate()
    process.communicate(timeout=10)


def build_dataset(world, robot, out, runs, seed):
    subprocess.run([tool("locale_sim", "build_dataset"), "--world", world, "--robot", robot, "--runs", str(runs),
                    "--seed", str(seed), "--jobs", "2", "--out", out], check=True, capture_output=True, timeout=300)


def trained_database(directory, world, robot, runs=3, seed=5):
    """build_dataset (runs per locale, seed) into directory/train, then build_locale_database with it as the
    training patterns: returns the database file's path."""
    train = os.path.join(directory, "train")
    build_dataset(world, robot, train, runs, seed)
    database = os.path.join(directory, "db.yaml")
    subprocess.run([tool("locale_manager", "build_locale_database"), "--world", world, "--dataset", train,
                    "--out", database], check=True, capture_output=True, timeout=60)
    return database
