#!/usr/bin/python3
"""Benchmark, not a test: the rome_simulator node's real-time factor with every sensor on and the HIMM
mapper subscribed, read from its /clock against the wall clock. Prints one JSON line."""

import json
import os
import signal
import subprocess
import sys
import time

import rosgraph
import rospy
from rosgraph_msgs.msg import Clock

PORT = 11417  # a master of its own, away from the default one


def main():
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % PORT)
    launch = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "launch", "bench_sim.launch")
    proc = subprocess.Popen(["roslaunch", "-p", str(PORT), launch], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
        deadline = time.time() + 60
        while not rosgraph.is_master_online() and time.time() < deadline:
            time.sleep(0.2)
        rospy.init_node("bench_sim_node", anonymous=True, disable_signals=True)
        latest = [None]
        rospy.Subscriber("/clock", Clock, lambda m: latest.__setitem__(0, (time.time(), m.clock.to_sec())))
        while latest[0] is None and time.time() < deadline:
            time.sleep(0.1)
        if latest[0] is None:
            print("bench_sim_node: no /clock within 60 s", file=sys.stderr)
            return 1
        time.sleep(3.0)  # past start-up
        wall0, sim0 = latest[0]
        time.sleep(10.0)
        wall1, sim1 = latest[0]
        factor = (sim1 - sim0) / (wall1 - wall0)
        print(json.dumps({"bench": "sim_realtime_factor", "ours": round(factor, 1), "peer": 1.0,
                          "unit": "x real time", "ratio": round(factor, 2),
                          "peer_name": "real time (rome_simulator node, every sensor on, himm_mapper subscribed)"}))
        return 0
    finally:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)


if __name__ == "__main__":
    sys.exit(main())
