"""Doors along the corridor, seen from the robot: where the graph's door frames lie in odometry once a
recognised door anchors the building to odometry, and which side of the robot each is on."""

import math

from locale_delivery.geometry import compose, inverse


def door_frame_from_opening(opening, axis):
    """The doorway's frame in odometry (origin at its midpoint, y into the room) from an Opening passed
    while travelling along `axis`: the midpoint lies `wall_distance` to the opening's side."""
    normal = axis + opening.side * math.pi / 2
    cx, cy = opening.centre
    x = cx + opening.wall_distance * math.cos(normal)
    y = cy + opening.wall_distance * math.sin(normal)
    return (x, y, normal - math.pi / 2)


def anchor_from_door(door_in_building, door_in_odom):
    """building <- odom: where odometry sits in the building, given one door seen in both."""
    return compose(door_in_building, inverse(door_in_odom))


def in_odom(anchor, pose_in_building):
    return compose(inverse(anchor), pose_in_building)


def travel_sign(door_in_odom, axis):
    """+1 when travelling along `axis` runs along the door frame's x axis, -1 against it."""
    return 1.0 if math.cos(door_in_odom[2] - axis) >= 0 else -1.0


def door_side(door_in_odom, axis):
    """+1: the door is on the left of a robot travelling along `axis`; -1: on its right."""
    into_room = door_in_odom[2] + math.pi / 2
    return 1.0 if math.sin(into_room - axis) > 0 else -1.0


def along(origin, point, axis):
    return (point[0] - origin[0]) * math.cos(axis) + (point[1] - origin[1]) * math.sin(axis)
