"""The delivery mission: an actionlib server of locale_msgs/Deliver.

Deliver to room R: find a doorway with the sonar ring and recognise it (the building is then anchored to
odometry), plan on the locale graph (locale_manager ~plan_route), drive along the corridor to R's door,
recognise it (re-planning when it is another door), enter, map the room and recognise it. Success only
when the room recognised is R. It drives on odometry and sonar alone (no map, no ground truth); every
locale is mapped in the frame the robot perceived for it, as the training runs were."""

import math

import actionlib
import diagnostic_updater
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
import tf2_ros
from geometry_msgs.msg import Point, TransformStamped
from locale_msgs.msg import DeliverAction, DeliverFeedback, DeliverResult, LocaleBelief, LocaleGraph
from locale_msgs.srv import PlanRoute, RecogniseLocale
from std_srvs.srv import SetBool, Trigger
from visualization_msgs.msg import Marker, MarkerArray

from locale_delivery.corridor import CorridorTracker, fresh_detectors, follow_corridor, turn_round_in
from locale_delivery.doorway import fix_beyond_doorway, pass_doorway, recentre_on_doorway
from locale_delivery.geometry import compose, point_in, wrap
from locale_delivery.legs import Aborted, TimeWentBack
from locale_delivery.motion import Robot
from locale_delivery.odometry_drift import HeadingDrift
from locale_delivery.room_loop import explore_room
from locale_delivery.route import along, anchor_from_door, door_frame_from_opening, door_side, in_odom, travel_sign
from locale_delivery.sensors import Sensors, read_mounts, subscribe

# m: a doorway seen within this of where the anchor puts the target door is it; none by PASSED_BY past
# that point and the robot localizes again.
EXPECTED_WITHIN = 1.2
PASSED_BY = 1.5
# m: the door frame of a second pass of the doorway is averaged with the first's when this close to it.
SAME_DOORWAY = 0.6


class DeliveryMission:
    def __init__(self, parameters):
        p = self.p = parameters
        self.sensors = Sensors(p.sonar_count, p.ir_count, rospy.get_time)
        self.subscribers = subscribe(self.sensors, p,
                                     lambda text: rospy.logwarn_throttle(10.0, "[delivery_planner] " + text))
        read_mounts(self.sensors, p.base_frame, p.sonar_frame, p.ir_frame)
        self.server = actionlib.SimpleActionServer("~deliver", DeliverAction, self.execute, auto_start=False)
        self.robot = Robot(self.sensors, p, self.server.is_preempt_requested)
        self.graph = None
        self.belief = None
        rospy.Subscriber(p.manager + "/graph", LocaleGraph, self._on_graph, queue_size=1)
        rospy.Subscriber(p.localizer + "/belief", LocaleBelief, self._on_belief, queue_size=1)
        self.marker_pub = rospy.Publisher("~plan_markers", MarkerArray, queue_size=1, latch=True)
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.publish_mapping_frame((0.0, 0.0, 0.0))
        self.anchor = None   # building <- odom, from the last recognised door
        self.current = None  # that door's graph node
        self.inside = None   # the door frame (odometry) of the room the robot delivered to and stands in
        self.drift = HeadingDrift()  # odometry's heading drift, learned on the rooms' walls from goal to goal
        self.state, self.results, self.last_message = "idle", {"delivered": 0, "failed": 0}, ""
        self.diagnostics = diagnostic_updater.Updater()
        self.diagnostics.setHardwareID(rospy.get_name())
        self.diagnostics.add("delivery", self.diagnose)
        # reset: a timer whose time went back (a bag looping) goes on instead of ending its thread.
        self.diagnostics_timer = rospy.Timer(rospy.Duration(1.0), self._diagnostics_tick, reset=True)
        self.server.start()
        self.robot.info("ready: ~deliver (manager %s, localizer %s, mapper %s)", p.manager, p.localizer, p.mapper)

    def _diagnostics_tick(self, event):
        if event.last_real is not None and event.current_real < event.last_real:
            self.diagnostics.force_update()  # the updater would wait for the time it set ahead, maybe never
        else:
            self.diagnostics.update()

    # ---- inputs ---------------------------------------------------------------------------------------------
    def _on_graph(self, msg):
        self.graph = msg

    def _on_belief(self, msg):
        self.belief = msg

    def node(self, locale_id):
        for n in self.graph.nodes:
            if n.id == locale_id:
                return n
        return None

    def call(self, name, kind, *args):
        try:
            rospy.wait_for_service(name, timeout=10.0)
            return rospy.ServiceProxy(name, kind)(*args)
        except (rospy.ROSException, rospy.ServiceException) as e:
            raise Aborted("service %s failed: %s" % (name, e))

    # ---- mapping and recognition ----------------------------------------------------------------------------
    def publish_mapping_frame(self, frame):
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = self.p.odom_frame
        t.child_frame_id = self.p.mapping_frame
        t.transform.translation.x, t.transform.translation.y = frame[0], frame[1]
        t.transform.rotation.z, t.transform.rotation.w = math.sin(frame[2] / 2), math.cos(frame[2] / 2)
        self.static_tf.sendTransform(t)

    def start_mapping(self, frame):
        self.call(self.p.mapper + "/set_scanning", SetBool, False)
        self.publish_mapping_frame(frame)
        self.robot.stop(0.3)  # the new frame reaches the mapper's tf buffer first
        self.call(self.p.mapper + "/reset", Trigger)
        self.call(self.p.mapper + "/set_scanning", SetBool, True)

    def recognise(self, hint):
        self.call(self.p.mapper + "/set_scanning", SetBool, False)
        self.robot.stop(self.p.settle)  # the mapper inserts what it buffered and publishes the grids
        self.feedback(DeliverFeedback.RECOGNISING)
        response = self.call(self.p.localizer + "/recognise", RecogniseLocale, hint, "")
        if not response.success:
            raise Aborted("recognition failed: " + response.message)
        self.belief = b = response.belief
        most_likely = b.locale_ids[max(range(len(b.probabilities)), key=b.probabilities.__getitem__)]
        self.recognitions.append((most_likely, response.nearest, rospy.Time.from_sec(self.deepest), b.unknown))
        self.robot.info("recognised %s (p %.2f, nearest pattern %s at %.3f%s)", b.most_likely,
                        b.most_likely_probability, response.nearest, response.nearest_distance,
                        ", rejected" if b.unknown else "")
        self.nearest = response.nearest
        return b

    def map_door(self, opening, tracker, detectors):
        """The training runs' door pattern in the door's perceived frame: from `approach` before the doorway
        along the corridor, in to door_depth, back out, on along the corridor. The doorway is passed once more
        on the way back to the pattern's start, and its frame is the mean of the two passes (the sonar's delay
        shifts each pass's midpoint the way the robot drives). Returns the frame and belief."""
        robot, p = self.robot, self.p
        first = door_frame_from_opening(opening, tracker.axis)
        t = travel_sign(first, tracker.axis)
        self.feedback(DeliverFeedback.MAPPING_DOOR)
        robot.stop()
        back = point_in(first, -t * p.approach, -1.2)
        turn_round_in(robot, tracker, detectors)
        again = []

        def at_start(pose, seen):
            if seen is not None and seen.side == -opening.side:
                frame = door_frame_from_opening(seen, tracker.axis)
                if math.hypot(frame[0] - first[0], frame[1] - first[1]) < SAME_DOORWAY:
                    again.append(frame)
            return along(pose, back, tracker.axis) <= 0.0

        follow_corridor(robot, tracker, detectors, at_start, turn_round=False)  # short of it at a corridor's end
        door = first
        if again:
            second = again[-1]
            yaw = first[2] + wrap(second[2] - first[2]) / 2
            door = ((first[0] + second[0]) / 2, (first[1] + second[1]) / 2, wrap(yaw))
        tracker.reverse()
        robot.turn_to(tracker.axis)
        self.start_mapping(door)
        robot.drive_to(door, -t * 0.3, -1.1, careful=False)
        pass_doorway(robot, door, -0.7, 0.7)
        robot.drive_to(door, 0.0, p.door_depth)
        self.deepest = robot.now()
        pass_doorway(robot, door, 0.7, -0.7)
        robot.drive_to(door, t * p.approach, -1.2)  # short of it at a corridor's end
        robot.turn_to(tracker.axis)
        tracker.restart()
        detectors.update(fresh_detectors())
        return door, self.recognise("door")

    def leave_room(self):
        """Back out through the door the robot came in by, to the corridor's centre line, facing along it."""
        self.feedback(DeliverFeedback.LEAVING)
        door, fixes = recentre_on_doorway(self.robot, self.inside, inward=False)
        self.inside = door  # a pass ended by a contact leaves the robot in the doorway: the next goal leaves again
        pass_doorway(self.robot, door, 0.7, -0.7)
        self.inside = None
        self.robot.drive_to(door, 0.0, -1.2, careful=False)
        door = fix_beyond_doorway(self.robot, door, fixes)
        self.robot.turn_to(door[2])

    def map_room(self, door, room):
        """Enter through the door and map the room on a loop round its middle back to the entry (what the
        training runs drive); mapped in the room's frame shifted room_grid_shift into it (the room grid of the
        training runs). The door frame, checked on the jambs, is the one the next goal leaves by. A map too far
        from every training map to say anything (rejected: a leg cut short by furniture, a loop driven off its
        route) is made once more (second_look), from the door frame checked on the jambs again: the belief
        then multiplies the two recognitions."""
        robot = self.robot
        self.feedback(DeliverFeedback.ENTERING)
        door, fixes = recentre_on_doorway(robot, door, inward=True)
        # From here on, the next goal starts by leaving through this door (from the doorway too, when a
        # contact ends the pass).
        self.inside = door
        pass_doorway(robot, door, -0.7, 0.75)
        door = self.inside = fix_beyond_doorway(robot, door, fixes)
        route = list(zip(room.route_x, room.route_y))
        for look in range(2 if self.p.second_look else 1):
            if look:
                robot.info("the room map is beyond the rejection distance: mapping %s once more", room.id)
                self.feedback(DeliverFeedback.ENTERING)
                door, _ = recentre_on_doorway(robot, door, inward=False)
                self.inside = door
            self.start_mapping(compose(door, (0.0, self.p.room_grid_shift, 0.0)))
            self.feedback(DeliverFeedback.MAPPING_ROOM)
            door, self.deepest = explore_room(robot, door, room.id, route, self.drift)
            self.inside = door
            belief = self.recognise("room")
            if not belief.unknown:
                break
        return belief

    # ---- the action -----------------------------------------------------------------------------------------
    def diagnose(self, stat):
        """/diagnostics: the goal's state, the deliveries so far, and the inputs the planner drives on."""
        odom_age, heard = self.sensors.health()
        if odom_age is None or odom_age > 1.0:
            stat.summary(DiagnosticStatus.WARN if self.state == "idle" else DiagnosticStatus.ERROR,
                         "no odometry" + ("" if odom_age is None else " for %.1f s" % odom_age))
        elif heard < (self.p.sonar_count + 1) // 2:
            stat.summary(DiagnosticStatus.WARN, "%d of %d sonars heard in the last second" % (heard, self.p.sonar_count))
        else:
            stat.summary(DiagnosticStatus.OK, self.state)
        stat.add("state", self.state)
        stat.add("deliveries delivered", str(self.results["delivered"]))
        stat.add("deliveries failed", str(self.results["failed"]))
        stat.add("last result", self.last_message)
        stat.add("odometry age (s)", "never" if odom_age is None else "%.2f" % odom_age)
        stat.add("sonars heard", "%d of %d" % (heard, self.p.sonar_count))
        stat.add("anchored at door", self.current.id if self.current is not None else "")
        return stat

    def feedback(self, state):
        self.state = state
        f = DeliverFeedback()
        f.state = state
        f.plan, f.directions = list(self.plan_ids), list(self.plan_directions)
        f.expected = self.expected
        if self.belief is not None:
            f.belief = self.belief
        self.server.publish_feedback(f)

    def show_plan(self):
        markers = MarkerArray()
        line = Marker()
        line.header.frame_id = self.graph.header.frame_id
        line.header.stamp = rospy.Time.now()
        line.ns, line.id, line.type = "delivery_plan", 0, Marker.LINE_STRIP
        line.action = Marker.ADD if self.plan_ids else Marker.DELETE
        line.pose.orientation.w = 1.0
        line.scale.x = 0.12
        line.color.r, line.color.g, line.color.b, line.color.a = 1.0, 0.4, 0.0, 0.9
        for locale_id in self.plan_ids:
            n = self.node(locale_id)
            if n is None:
                continue
            depth = 2.0 if n.type == "room" else -1.2  # rooms 2 m in, doors on the corridor's centre line
            x, y = point_in((n.frame_x, n.frame_y, n.frame_yaw), 0.0, depth)
            line.points.append(Point(x=x, y=y, z=0.1))
        markers.markers.append(line)
        self.marker_pub.publish(markers)

    def set_plan(self, start, target):
        response = self.call(self.p.manager + "/plan_route", PlanRoute, start, target)
        if not response.success:
            raise Aborted("no route from %s to %s: %s" % (start, target, response.message))
        self.plan_ids, self.plan_directions = list(response.locales), list(response.directions)
        self.show_plan()

    def resolve_room(self, text):
        for n in self.graph.nodes:
            if n.type == "room" and text in (n.id, n.name):
                return n
        rooms = ", ".join("%s (%s)" % (n.id, n.name) for n in self.graph.nodes if n.type == "room")
        raise Aborted("unknown room '%s'; the rooms are: %s" % (text, rooms))

    def execute(self, goal):
        self.robot.start_goal()
        self.recognitions, self.plan_ids, self.plan_directions, self.expected = [], [], [], ""
        self.deepest = self.robot.now()
        self.replans = 0
        self.nearest, self.verification = "", ""
        start = rospy.Time.now()
        result = DeliverResult()
        try:
            if self.graph is None:
                raise Aborted("no locale graph from %s/graph yet" % self.p.manager)
            room = self.resolve_room(goal.room)
            door = self.node(room.entered_through)
            if door is None:
                raise Aborted("room %s has no door in the graph" % room.id)
            if goal.relocalize:
                self.anchor = self.current = self.inside = None
            self.robot.free_from_contact()
            result.delivered = self.deliver(room, door)
            result.room = room.id if result.delivered else ""
            result.message = ("delivered to %s (%s): %s" % (room.id, room.name, self.verification)
                              if result.delivered else "not verified: " + self.verification)
        except Aborted as e:
            self.robot.command(0.0, 0.0)
            result.delivered, result.message = False, str(e)
            if isinstance(e, TimeWentBack):  # odometry may have restarted: where the building lies is unknown
                self.anchor = self.current = self.inside = None
                self.sensors.forget_arrivals()
        result.recognised = [r[0] for r in self.recognitions]
        result.nearest = [r[1] for r in self.recognitions]
        result.observed_at = [r[2] for r in self.recognitions]
        result.rejected = [r[3] for r in self.recognitions]
        result.replans = self.replans
        result.duration = (rospy.Time.now() - start).to_sec()
        self.plan_ids = []
        self.show_plan()
        self.robot.info("%s (%.0f s, %d recognitions, %d re-plans)", result.message, result.duration,
                        len(self.recognitions), self.replans)
        self.state, self.last_message = "idle", result.message
        self.results["delivered" if result.delivered else "failed"] += 1
        if self.server.is_preempt_requested():
            self.server.set_preempted(result, result.message)
        elif result.delivered:
            self.server.set_succeeded(result, result.message)
        else:
            self.server.set_aborted(result, result.message)

    def verify_room(self, belief, room):
        """Verified when the posterior's most likely room is the target (the door's evidence flowed to its room
        through the graph, times the room map's likelihood) with at least min_belief. A room map beyond the
        rejection distance carries no evidence and leaves the posterior at the prior: then the target must
        also be its nearest training pattern (delivery maps are made along another path than the training
        runs, so they can lie farther from every pattern than training maps do)."""
        p = dict(zip(belief.locale_ids, belief.probabilities))
        rooms = [n.id for n in self.graph.nodes if n.type == "room"]
        best = max(rooms, key=lambda r: p.get(r, 0.0))
        self.verification = "posterior %.2f for %s, nearest pattern %s%s" % (
            p.get(best, 0.0), best, self.nearest, " (beyond the rejection distance)" if belief.unknown else "")
        if best != room.id:
            return False
        return self.nearest == room.id if belief.unknown else p[best] >= self.p.min_belief

    def confident_door(self, belief):
        n = self.node(belief.most_likely)
        if belief.unknown or n is None or n.type != "door" or belief.most_likely_probability < self.p.min_belief:
            return None
        return n

    def deliver(self, room, target):
        robot = self.robot
        if self.inside is not None:
            self.leave_room()
        tracker = CorridorTracker(robot.pose()[2])
        detectors = fresh_detectors()
        for _ in range(self.p.max_doors):
            if self.anchor is None:
                # Lost: the next doorway along the corridor, whichever it is, tells where the robot is.
                self.expected = ""
                self.feedback(DeliverFeedback.LOCALIZING)
                opening = follow_corridor(robot, tracker, detectors, lambda pose, o: o is not None)
            else:
                opening = self.drive_to_door(target, room, tracker, detectors)
                if opening is None:
                    self.replans += 1
                    robot.warn("no doorway where %s should be: localizing again", target.id)
                    self.anchor = self.current = None
                    continue
            seen, belief = self.map_door(opening, tracker, detectors)
            door = self.confident_door(belief)
            if door is None:
                self.anchor = self.current = None
                continue
            self.anchor = anchor_from_door((door.frame_x, door.frame_y, door.frame_yaw), seen)
            if self.expected and door.id != self.expected:
                self.replans += 1
                robot.warn("expected %s, recognised %s: re-planning", self.expected, door.id)
            self.current = door
            self.set_plan(door.id, room.id)
            if door.id == target.id:
                self.expected = room.id
                belief = self.map_room(seen, room)
                return self.verify_room(belief, room)
        raise Aborted("gave up after %d doorways without reaching %s" % (self.p.max_doors, target.id))

    def drive_to_door(self, target, room, tracker, detectors):
        """Along the corridor towards the target's door as the anchor puts it in odometry: the doorway seen on
        its side within EXPECTED_WITHIN of there, or None when the robot passed PASSED_BY beyond it."""
        goal_odom = in_odom(self.anchor, (target.frame_x, target.frame_y, target.frame_yaw))
        self.expected = target.id
        if self.current is not None:
            self.set_plan(self.current.id, room.id)
        self.feedback(DeliverFeedback.DRIVING)
        if along(self.robot.pose(), goal_odom, tracker.axis) < 0:  # face the target door's way along the corridor
            turn_round_in(self.robot, tracker, detectors)
        side = door_side(goal_odom, tracker.axis)

        def arrived(pose, opening):
            if (opening is not None and opening.side == side and
                    abs(along(opening.centre, goal_odom, tracker.axis)) < EXPECTED_WITHIN):
                return True
            return along(pose, goal_odom, tracker.axis) < -PASSED_BY

        return follow_corridor(self.robot, tracker, detectors, arrived)
