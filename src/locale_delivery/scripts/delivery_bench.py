#!/usr/bin/python3
"""Randomised deliveries in the simulated building, judged by ground truth.

Each run restarts the simulated robot at a random pose in the corridor (rome_simulator ~set_pose: odometry
restarted, so the robot does not know where it is), resets the localizer's belief and sends the delivery
planner a random room with relocalize. A run is *delivered* when the planner reports success and the
robot's true position is inside the target room, *wrong* when it reports success anywhere else, *failed*
when it reports failure. Each recognition on the way is judged against the locale the robot truly stood in
(the room whose polygon held it when it was deepest inside the locale it mapped; for a door, that room's
door): the belief's most likely locale (with the topological priors) and the nearest training pattern
(without them). Prints one JSON line per run and a summary line, and merges the summary into
`results.json` under "delivery" after every run (written atomically; "runs" of "of" tells how far it got)."""

import argparse
import bisect
import json
import math
import os
import random
import sys
import tempfile
import threading
import time

import actionlib
import rospy
from locale_msgs.msg import BumperState, DeliverAction, DeliverGoal
from locale_msgs.srv import SetPose
from nav_msgs.msg import Odometry
from locale_delivery.geometry import inside_polygon
from locale_world import WorldFileError, load_world
from std_srvs.srv import Trigger


class GroundTruth:
    def __init__(self, bumpers):
        self.lock = threading.Lock()
        self.times, self.poses = [], []
        self.contacts = 0
        self._pressed = {}
        rospy.Subscriber("ground_truth", Odometry, self._on_truth, queue_size=50)
        for name in bumpers:
            rospy.Subscriber("bumper/" + name, BumperState, self._on_bumper, name, queue_size=10)

    def _on_truth(self, msg):
        with self.lock:
            self.times.append(msg.header.stamp.to_sec())
            self.poses.append((msg.pose.pose.position.x, msg.pose.pose.position.y))

    def _on_bumper(self, msg, name):
        with self.lock:
            if msg.contact and not self._pressed.get(name, False):
                self.contacts += 1
            self._pressed[name] = msg.contact

    def at(self, stamp):
        with self.lock:
            k = min(bisect.bisect_left(self.times, stamp), len(self.times) - 1)
            return self.poses[k] if k >= 0 else None

    def latest(self):
        with self.lock:
            return self.poses[-1] if self.poses else None


def write_results(path, summary):
    """Merges summary into the JSON file under "delivery", atomically (a temporary file renamed)."""
    data = {}
    if os.path.exists(path):
        try:
            with open(path) as f:
                data = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit("delivery_bench: %s is not valid JSON (%s); not overwriting it" % (path, e))
    data["delivery"] = summary
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".results.", suffix=".json")
    with os.fdopen(fd, "w") as f:
        json.dump(data, f, indent=2)
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description="randomised deliveries judged by ground truth")
    parser.add_argument("--world", required=True, help="the world YAML the simulator runs")
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--results", default="", help="results.json to merge the summary into")
    parser.add_argument("--timeout", type=float, default=900.0, help="s of ROS time per delivery")
    args = parser.parse_args(rospy.myargv()[1:])
    if args.runs < 1:
        sys.exit("delivery_bench: --runs must be at least 1")
    try:
        rooms = {r.id: r for r in load_world(args.world).rooms}
    except WorldFileError as error:
        sys.exit("delivery_bench: %s" % error)
    corridor_x = (1.0, 42.0)  # the default building's corridor: y 0 .. 2.4

    rospy.init_node("delivery_bench")
    truth = GroundTruth(["front", "left", "back", "right"])
    client = actionlib.SimpleActionClient("delivery_planner/deliver", DeliverAction)
    if not client.wait_for_server(rospy.Duration(60.0)):
        sys.exit("delivery_bench: no action server delivery_planner/deliver")
    for name in ("rome_simulator/set_pose", "locale_localizer/reset_belief"):
        rospy.wait_for_service(name, timeout=60.0)
    set_pose = rospy.ServiceProxy("rome_simulator/set_pose", SetPose)
    reset_belief = rospy.ServiceProxy("locale_localizer/reset_belief", Trigger)

    rng = random.Random(args.seed)
    counts = dict(delivered=0, wrong=0, failed=0)
    right_with = right_without = recognitions = rejected = 0
    times, contacts = [], 0
    wall_start = time.time()
    for run in range(args.runs):
        room_id = rng.choice(sorted(rooms))
        x, y = rng.uniform(*corridor_x), rng.uniform(0.9, 1.5)
        yaw = rng.choice((0.0, math.pi)) + rng.uniform(-0.1, 0.1)
        response = set_pose(x, y, yaw)
        if not response.success:
            sys.exit("delivery_bench: set_pose refused: " + response.message)
        reset_belief()
        rospy.sleep(1.0)
        bumps_before = truth.contacts
        client.send_goal(DeliverGoal(room=rooms[room_id].name, relocalize=True))
        if not client.wait_for_result(rospy.Duration(args.timeout)):
            client.cancel_goal()
            client.wait_for_result(rospy.Duration(30.0))
        result = client.get_result()
        end = truth.latest()
        in_target = end is not None and inside_polygon(rooms[room_id].polygon, *end)
        delivered = result is not None and result.delivered
        outcome = ("delivered" if in_target else "wrong") if delivered else "failed"
        counts[outcome] += 1
        judged = []
        for believed, nearest, stamp, unknown in (zip(result.recognised, result.nearest, result.observed_at,
                                                       result.rejected) if result else []):
            where = truth.at(stamp.to_sec())
            true_room = next((r for r in rooms.values() if where and inside_polygon(r.polygon, *where)), None)
            if true_room is None:
                continue  # not inside any room: nothing to judge against
            is_room = believed.startswith("room_") or nearest.startswith("room_")
            true_id = "room_" + true_room.id if is_room else "door_" + true_room.doors[0]
            judged.append((true_id, believed, nearest))
            recognitions += 1
            rejected += unknown
            right_with += believed == true_id
            right_without += nearest == true_id
        contacts += truth.contacts - bumps_before
        if result is not None:
            times.append(result.duration)
        print(json.dumps({"bench": "delivery_run", "run": run, "target": "room_" + room_id,
                          "start": [round(x, 2), round(y, 2), round(yaw, 2)],
                          "end": [round(v, 2) for v in end] if end else None, "outcome": outcome,
                          "message": result.message if result else "no result",
                          "duration_s": round(result.duration, 1) if result else None,
                          "recognitions": judged, "replans": result.replans if result else 0,
                          "bumper_contacts": truth.contacts - bumps_before}), flush=True)
        # The summary so far, after every run: an interrupted bench keeps what it measured.
        summary = {"runs": run + 1, "of": args.runs, "delivered": counts["delivered"], "wrong": counts["wrong"],
                   "failed": counts["failed"],
                   "accuracy_with_priors": round(right_with / recognitions, 4) if recognitions else None,
                   "accuracy_without_priors": round(right_without / recognitions, 4) if recognitions else None,
                   "recognitions": recognitions, "rejected_as_unknown": rejected,
                   "mean_time_s": round(sum(times) / len(times), 1) if times else None,
                   "bumper_contacts": contacts, "seed": args.seed, "wall_time_s": round(time.time() - wall_start, 1)}
        if args.results:
            write_results(args.results, summary)
    print(json.dumps(dict(bench="delivery", **summary)), flush=True)

if __name__ == "__main__":
    main()
