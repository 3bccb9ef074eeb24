"""Nodes and tools of the workspace, started as roslaunch would (Debian's ROS has no rosrun)."""

import os
import subprocess

import roslib.packages


def tool(package, name):
    """An executable of a package, found as roslaunch finds it."""
    return roslib.packages.find_node(package, name)[0]


def _set_params(name, params):
    import rospy

    for key, value in params.items():
        rospy.set_param("/%s/%s" % (name, key), value)


def run_node(package, executable, name, params, timeout=20.0):
    """Sets params under /name and starts the node; returns (its exit code, or None if it kept running for
    `timeout` s, and what it printed)."""
    _set_params(name, params)
    proc = subprocess.Popen([tool(package, executable), "__name:=" + name], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        out, _ = proc.communicate(timeout=timeout)
        return proc.returncode, out
    except subprocess.TimeoutExpired:
        proc.terminate()
        out, _ = proc.communicate()
        return None, out


def start_node(package, executable, name, params):
    """Sets the node's private params and starts it in the background (stop it with stop_node). Its output
    goes to <ROS log directory>/<name>.out (what a failed rostest is diagnosed from)."""
    import rospkg

    _set_params(name, params)
    log_dir = rospkg.get_log_dir()
    os.makedirs(log_dir, exist_ok=True)
    with open(os.path.join(log_dir, name + ".out"), "w") as out:
        env = dict(os.environ, ROSCONSOLE_STDOUT_LINE_BUFFERED="1")  # roscpp's lines as they come
        return subprocess.Popen([tool(package, executable), "__name:=" + name], stdout=out,
                                stderr=subprocess.STDOUT, env=env)


def stop_node(process):
    process.terminate()
    process.communicate(timeout=10)
