"""The room loop: waypoints through a room from one sonar scan taken at its entry (no map needed)."""

import math


def loop_points(ranges, yaws, margin=1.0, max_reach=9.0, entry_depth=0.75):
    """Waypoints (x, y) in the door frame (y into the room) of a loop through the room, from a sonar scan
    taken at the entry (0, entry_depth) facing into the room.

    ranges[k], yaws[k]: sonar k's range from the robot's centre (inf: no echo) and its bearing,
    counter-clockwise from ahead, for an evenly spaced ring of n sonars, n a multiple of 12. Along the
    beams 90 (along the door's wall), 60, 30 and 0 degrees either side of ahead, a point short of what the
    beam sees by `margin`, at most 70 % of its range and max_reach, and short of what a neighbouring beam
    sees close beside the leg (nearer than the base's 0.3 m plus half the margin from it); swept from
    right to left, like the training runs' loops through free points ordered round the room. A beam that
    sees something close (furniture in front of the door) gives no point."""
    n = len(ranges)
    step = max(1, n // 12)  # 30 degrees
    spacing = 2 * math.pi / n

    def seen(k):
        r = ranges[k % n]
        return min(r, 12.0) if math.isfinite(r) else 8.0  # no echo at all: a smooth wall, or far

    points = []
    for k in range(-3 * step, 3 * step + 1, step):
        reach = min(0.7 * seen(k), seen(k) - margin, max_reach)
        for j in (k - 1, k + 1):
            if seen(j) < reach and seen(j) * math.sin(spacing) < 0.3 + 0.5 * margin:
                reach = min(reach, seen(j) - margin)
        if reach < 0.8:
            continue
        a = yaws[k % n]
        points.append((-reach * math.sin(a), entry_depth + reach * math.cos(a)))
    return points
