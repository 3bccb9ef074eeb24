"""The geometry of teaching a locale, free of ROS: a locale's frame from where the robot stands (or the arrow
placed in rviz), the frame the mapper maps it in, the name of its next map set. Poses are the delivery
planner's (x, y, yaw) tuples (locale_delivery.geometry)."""

import math
import os
import re

from locale_delivery.geometry import compose, local_point, wrap
from locale_delivery.room import route_corners


def locale_frame_facing(pose):
    """The locale frame of a robot (or an rviz arrow) standing in a doorway facing into the room: origin where it
    stands, the frame's y axis along its heading (x along the doorway)."""
    return (pose[0], pose[1], wrap(pose[2] - math.pi / 2))


def mapping_frame(frame, locale_type, room_grid_shift):
    """Where the mapper's grid is centred for a locale whose frame is `frame` (in any parent frame): a door's
    grid on its doorway, a room's `room_grid_shift` m into the room (the training grids' layout)."""
    if locale_type == "door":
        return frame
    if locale_type == "room":
        return compose(frame, (0.0, room_grid_shift, 0.0))
    raise ValueError("a locale is a door or a room, not %r" % (locale_type,))


def next_map_set(locale_id, existing):
    """`<id>_taught<NN>`: one more than the highest such number among the existing map sets' names."""
    pattern = re.compile(r"^%s_taught(\d+)$" % re.escape(locale_id))
    numbers = [int(m.group(1)) for m in (pattern.match(os.path.basename(p)) for p in existing) if m]
    return "%s_taught%02d" % (locale_id, max(numbers, default=0) + 1)


def nearest(frame, others):
    """The id of the nearest of `others` ({id: (x, y, theta)}) to frame's origin, or None."""
    if not others:
        return None
    return min(others, key=lambda i: math.hypot(others[i][0] - frame[0], others[i][1] - frame[1]))


class RouteRecorder:
    """The path driven while a locale is taught, in the locale's frame: what a delivery planner repeats to map
    the room again the way it was taught (LocaleNode route_x, route_y). Poses come in the building frame; a
    point is kept once the robot has moved `spacing` m from the last one kept."""

    def __init__(self, frame, spacing=0.2):
        self.frame, self.spacing, self.points = frame, spacing, []

    def add(self, pose):
        x, y = local_point(self.frame, pose[0], pose[1])
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        if not self.points or math.hypot(x - self.points[-1][0], y - self.points[-1][1]) >= self.spacing:
            self.points.append((x, y))

    def route(self):
        """The route's corners (straight stretches as one leg each), start first."""
        return route_corners(list(self.points))  # a copy: the recorder's timer may be adding one
