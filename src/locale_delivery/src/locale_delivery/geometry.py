"""Planar poses (x, y, yaw) as tuples: composition, inverse, and points between frames."""

import math


def wrap(angle):
    """The angle in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def yaw_of(q):
    """The yaw (rad) of a quaternion with fields x, y, z, w."""
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    """a * b: b given in frame a, expressed in a's parent frame."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], wrap(a[2] + b[2]))


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], wrap(-a[2]))


def point_in(frame, x, y):
    """The point (x, y) of `frame`, in the frame's parent."""
    p = compose(frame, (x, y, 0.0))
    return p[0], p[1]


def local_point(frame, x, y):
    """The parent's point (x, y), in `frame`."""
    p = compose(inverse(frame), (x, y, 0.0))
    return p[0], p[1]


def turned_about(frame, x, y, angle):
    """`frame` turned by `angle` about the parent's point (x, y)."""
    c, s = math.cos(angle), math.sin(angle)
    dx, dy = frame[0] - x, frame[1] - y
    return (x + c * dx - s * dy, y + s * dx + c * dy, wrap(frame[2] + angle))


def inside_polygon(polygon, x, y):
    """Whether (x, y) lies inside the polygon [(x, y), ...] (even-odd rule)."""
    result = False
    for (x1, y1), (x2, y2) in zip(polygon, polygon[1:] + polygon[:1]):
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            result = not result
    return result


def segment_distance(p, a, b):
    """The distance of point p from the segment a-b (points as (x, y))."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)
