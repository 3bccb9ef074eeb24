"""The locale teacher: teaching a building live through the mapper and the locale manager.

~start (StartTeaching): the locale's frame from the robot's pose (standing in the doorway facing into the
room) or the pose last placed in rviz; the mapping frame published under odom; the mapper cleared, Scan on.
~teach (TeachLocale): Scan off, the grids saved (the mapper's save_directory) as the locale's next map set,
the locale added (new) or retrained with it (known) through the manager, which saves the database; the
localizer follows the manager and retrains. No world: the teacher knows only what it is told and sees."""

import math
import os
import threading

import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped
from locale_msgs.msg import LocaleGraph, LocaleNode
from locale_msgs.srv import (AddLocale, EditLocale, QueryLocale, SaveLocaleMaps, StartTeaching, StartTeachingResponse,
                             TeachLocale, TeachLocaleResponse)
from std_srvs.srv import SetBool, Trigger

from locale_delivery.geometry import compose, yaw_of
from locale_teach.frames import RouteRecorder, locale_frame_facing, mapping_frame, nearest, next_map_set


def pose_of(transform):
    t = transform.transform
    return (t.translation.x, t.translation.y, yaw_of(t.rotation))


class Failure(Exception):
    pass


class LocaleTeacher:
    def __init__(self):
        get = lambda name, default: rospy.get_param("~" + name, default)
        self.mapper, self.manager = get("mapper", "himm_mapper"), get("manager", "locale_manager")
        self.building_frame, self.odom_frame = get("building_frame", "map"), get("odom_frame", "odom")
        self.base_frame, self.mapping_frame = get("base_frame", "base_link"), get("mapping_frame", "delivery_locale")
        self.room_grid_shift, self.settle = float(get("room_grid_shift", 8.0)), float(get("settle", 1.0))
        if not (self.room_grid_shift >= 0 and math.isfinite(self.room_grid_shift)) or not self.settle >= 0:
            raise ValueError("~room_grid_shift and ~settle must be >= 0, got %r and %r" %
                             (self.room_grid_shift, self.settle))
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.static = tf2_ros.StaticTransformBroadcaster()
        self.lock = threading.Lock()
        self.placed = None    # the last pose placed in rviz (PoseStamped)
        # (type, RouteRecorder) of the locale being taught: its frame (building frame) and the path driven since
        self.started = None
        rospy.Subscriber("~place_frame", PoseStamped, self.on_placed, queue_size=1)
        rospy.Service("~start", StartTeaching, self.on_start)
        rospy.Service("~teach", TeachLocale, self.on_teach)
        rospy.Timer(rospy.Duration(0.2), self.record_route, reset=True)  # goes on after time went back
        rospy.loginfo("[locale_teacher] ready: ~start, ~teach (mapper %s, manager %s, building frame %s)",
                      self.mapper, self.manager, self.building_frame)

    def on_placed(self, msg):
        with self.lock:
            self.placed = msg
        rospy.loginfo("[locale_teacher] frame placed at (%.2f, %.2f) in %s", msg.pose.position.x,
                      msg.pose.position.y, msg.header.frame_id)

    def record_route(self, _):
        with self.lock:
            started = self.started
        if started is None:
            return
        _, recorder = started
        try:
            recorder.add(self.lookup(self.building_frame, self.base_frame, timeout=0.0))  # the timer never waits
        except Failure as e:
            rospy.logwarn_throttle(10.0, "[locale_teacher] the route misses a point: %s" % e)

    def lookup(self, parent, child, timeout=1.0):
        try:
            return pose_of(self.buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(timeout)))
        except tf2_ros.TransformException as e:
            raise Failure("no transform %s -> %s: %s" % (parent, child, e))

    def call(self, name, kind, *args):
        try:
            rospy.wait_for_service(name, timeout=5.0)
            return rospy.ServiceProxy(name, kind)(*args)
        except (rospy.ROSException, rospy.ServiceException) as e:
            raise Failure("service %s failed: %s" % (name, e))

    # ---- step 1 -----------------------------------------------------------------------------------------
    def on_start(self, req):
        try:
            return self.start(req)
        except (Failure, ValueError) as e:
            rospy.logwarn("[locale_teacher] start refused: %s", e)
            return StartTeachingResponse(success=False, message=str(e))

    def start(self, req):
        if req.type not in ("door", "room"):
            raise Failure("a locale is a door or a room, not '%s'" % req.type)
        if req.frame_source == "robot":
            facing = self.lookup(self.building_frame, self.base_frame)
        elif req.frame_source == "placed":
            with self.lock:
                placed = self.placed
            if placed is None:
                raise Failure("nothing placed on %s yet" % rospy.resolve_name("~place_frame"))
            in_parent = (placed.pose.position.x, placed.pose.position.y, yaw_of(placed.pose.orientation))
            parent = placed.header.frame_id or self.building_frame
            facing = in_parent if parent == self.building_frame else compose(
                self.lookup(self.building_frame, parent), in_parent)
        else:
            raise Failure("frame_source is 'robot' or 'placed', not '%s'" % req.frame_source)
        frame = locale_frame_facing(facing)
        odom_from_building = self.lookup(self.odom_frame, self.building_frame)
        mapped = mapping_frame(compose(odom_from_building, frame), req.type, self.room_grid_shift)
        self.call(self.mapper + "/set_scanning", SetBool, False)
        t = TransformStamped()
        t.header.stamp, t.header.frame_id, t.child_frame_id = rospy.Time.now(), self.odom_frame, self.mapping_frame
        t.transform.translation.x, t.transform.translation.y = mapped[0], mapped[1]
        t.transform.rotation.z, t.transform.rotation.w = math.sin(mapped[2] / 2), math.cos(mapped[2] / 2)
        self.static.sendTransform(t)
        rospy.sleep(0.3)  # the new frame reaches the mapper's tf buffer first
        self.call(self.mapper + "/reset", Trigger)
        self.call(self.mapper + "/set_scanning", SetBool, True)
        with self.lock:
            self.started = (req.type, RouteRecorder(frame))
        message = "teaching a %s with its frame at (%.2f, %.2f, %.0f deg) in %s: explore it, then ~teach" % (
            req.type, frame[0], frame[1], math.degrees(frame[2]), self.building_frame)
        rospy.loginfo("[locale_teacher] %s", message)
        return StartTeachingResponse(success=True, message=message, frame=list(frame))

    # ---- step 2 -----------------------------------------------------------------------------------------
    def on_teach(self, req):
        try:
            return self.teach(req)
        except Failure as e:
            rospy.logwarn("[locale_teacher] teach refused: %s", e)
            return TeachLocaleResponse(success=False, message=str(e))

    def teach(self, req):
        with self.lock:
            started = self.started
        if started is None:
            raise Failure("nothing started: call ~start in the locale's doorway first")
        locale_type, recorder = started
        frame, route = recorder.frame, recorder.route()
        if not req.id:
            raise Failure("a locale needs an id")
        known = self.call(self.manager + "/query_locale", QueryLocale, req.id)
        if known.success and known.locale.type != locale_type:
            raise Failure("%s is a %s, this was started as a %s" % (req.id, known.locale.type, locale_type))
        if not known.success and locale_type == "room" and not req.entered_through:
            raise Failure("a new room needs the door it is entered through (entered_through)")
        database = rospy.get_param(self.manager + "/database")
        save_directory = rospy.get_param(self.mapper + "/save_directory",
                                         os.path.join(os.environ.get("ROS_HOME", os.path.expanduser("~/.ros")),
                                                      "locale_maps"))
        patterns = list(known.locale.patterns) if known.success else []
        name = next_map_set(req.id, patterns)
        self.call(self.mapper + "/set_scanning", SetBool, False)
        rospy.sleep(self.settle)  # the mapper inserts what it buffered
        saved = self.call(self.mapper + "/save_locale_maps", SaveLocaleMaps, name)
        if not saved.success:
            raise Failure("the mapper did not save the maps: %s" % saved.message)
        map_set = os.path.relpath(os.path.join(save_directory, name), os.path.dirname(os.path.abspath(database)))
        patterns.append(map_set)
        if known.success:
            r = self.call(self.manager + "/edit_locale", EditLocale, EditLocale._request_class(
                id=req.id, action="retrain", patterns=patterns, rejection_distance=known.locale.rejection_distance))
        else:
            r = self.add(req, locale_type, frame, map_set, route)
        if not r.success:
            raise Failure("the manager refused: %s" % r.message)
        with self.lock:
            self.started = None
        message = "%s %s with map set %s (%d now)" % ("retrained" if known.success else "added", req.id, map_set,
                                                     len(patterns))
        rospy.loginfo("[locale_teacher] %s", message)
        return TeachLocaleResponse(success=True, message=message, map_set=map_set, patterns=len(patterns))

    def add(self, req, locale_type, frame, map_set, route):
        node = LocaleNode(id=req.id, name=req.name or req.id, type=locale_type, frame_x=frame[0], frame_y=frame[1],
                          frame_yaw=frame[2], patterns=[map_set], route_x=[p[0] for p in route],
                          route_y=[p[1] for p in route])
        if locale_type == "room":
            node.entered_through = req.entered_through
        r = self.call(self.manager + "/add_locale", AddLocale, node)
        if not r.success or locale_type != "door":
            return r
        # A new door joins the corridor at the nearest door taught before it (the shortest tree, grown).
        other = nearest(frame, self.taught_doors(exclude=req.id))
        if other is None:
            return r
        return self.call(self.manager + "/edit_locale", EditLocale, EditLocale._request_class(
            id=req.id, action="relate", other=other, kind="corridor"))

    def taught_doors(self, exclude):
        try:
            graph = rospy.wait_for_message(self.manager + "/graph", LocaleGraph, timeout=5.0)
        except rospy.ROSException as e:
            raise Failure("no graph from %s/graph: %s" % (self.manager, e))
        return {n.id: (n.frame_x, n.frame_y, n.frame_yaw) for n in graph.nodes if n.type == "door" and n.id != exclude}
