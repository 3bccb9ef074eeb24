#!/usr/bin/python3
"""Writes maps/eb_floor3.world.yaml: the default world, a floor like the third floor of the thesis's
Engineering Building. Deterministic: run it again and the same file comes out.

A corridor 2.4 m wide runs east-west; five rooms open north of it and five south, 3 m to 15 m across,
each with one 0.9 m doorway. Furniture: tables (0.75 m, below the sonar ring), cabinets, shelves, an
air-conditioning unit (acoustically smooth), whiteboards (smooth and visually uniform) and posters
(intensity bands the cameras see as vertical edges). Two pairs of rooms are built to be hard to tell
apart: EB 330 / EB 350 (same size and layout, one poster differs) and EB 335 / EB 345 (same size and
layout, only one has the AC unit).
"""

import argparse
import os
import random
import sys

CORRIDOR_Y0, CORRIDOR_Y1 = 0.0, 2.4
WALL_HEIGHT = 2.5
DOOR_WIDTH = 0.9

# name, side (+1 north, -1 south), west x, width (x), depth (y), door offset from the west wall, layout
ROOMS = [
    ("EB 312", +1, 1.0, 3.2, 4.0, 0.4, "office"),
    ("EB 320", +1, 4.6, 6.0, 5.0, 2.5, "seminar"),
    ("EB 330", +1, 11.0, 8.0, 6.0, 1.0, "lab_twin"),
    ("EB 340", +1, 19.4, 12.0, 7.0, 5.5, "lab"),
    ("EB 350", +1, 31.8, 8.0, 6.0, 1.0, "lab_twin"),
    ("EB 315", -1, 1.0, 4.0, 4.0, 2.6, "office"),
    ("EB 325", -1, 5.4, 15.0, 9.0, 7.0, "big_lab"),
    ("EB 335", -1, 20.8, 5.0, 4.0, 0.6, "office_twin"),
    ("EB 345", -1, 26.2, 5.0, 4.0, 0.6, "office_twin"),
    ("EB 360", -1, 31.6, 10.0, 8.0, 4.0, "conference"),
]
CORRIDOR_X1 = 43.0


def r3(v):
    return round(v, 3)


class Builder:
    def __init__(self):
        self.surfaces, self.rooms, self.doorways = [], [], []

    def surface(self, sid, kind, points, height=WALL_HEIGHT, closed=False, smooth=False, intensity=0.55, bands=None,
                windows=None):
        s = {"id": sid, "kind": kind, "points": [[r3(x), r3(y)] for x, y in points], "closed": closed,
             "height": height, "smooth": smooth, "intensity": intensity}
        if bands:
            s["bands"] = [[r3(a), r3(b), v] for a, b, v in bands]
        if windows:  # glass: a laser passes, sonar and cameras see a wall
            s["windows"] = [[r3(a), r3(b)] for a, b in windows]
        self.surfaces.append(s)

    def box(self, sid, kind, x0, y0, x1, y1, height, intensity=0.45, smooth=False, bands=None):
        self.surface(sid, kind, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)], height=height, closed=True,
                     smooth=smooth, intensity=intensity, bands=bands)


def room_geometry(side, x0, width, depth):
    """The room's rectangle: its corridor wall is at the corridor's edge."""
    if side > 0:
        return x0, CORRIDOR_Y1, x0 + width, CORRIDOR_Y1 + depth
    return x0, CORRIDOR_Y0 - depth, x0 + width, CORRIDOR_Y0


def furnish(b, rid, layout, x0, y0, x1, y1, side, variant):
    """Furniture in room coordinates measured from the corridor wall ("front") to the back wall."""
    depth = y1 - y0
    front = y1 if side < 0 else y0    # the corridor wall
    back = y0 if side < 0 else y1
    into = 1 if side > 0 else -1      # from the corridor wall into the room

    def at(u, v):
        """u: metres east of the west wall; v: metres from the corridor wall into the room."""
        return x0 + u, front + into * v

    def rect(sid, kind, u0, v0, u1, v1, height, **kw):
        ax, ay = at(u0, v0)
        bx, by = at(u1, v1)
        b.box(sid, kind, min(ax, bx), min(ay, by), max(ax, bx), max(ay, by), height, **kw)

    width = x1 - x0
    if layout in ("office", "office_twin"):
        rect(rid + "_desk", "table", 0.3, depth - 1.1, 1.9, depth - 0.3, 0.75, intensity=0.4)
        rect(rid + "_cabinet", "cabinet", width - 0.6, 1.2, width - 0.1, 2.1, 1.8, intensity=0.3)
        if layout == "office_twin" and variant == "ac":
            rect(rid + "_ac", "ac_unit", width - 1.3, depth - 0.7, width - 0.1, depth - 0.1, 1.0, smooth=True,
                 intensity=0.8)
    elif layout == "seminar":
        rect(rid + "_table", "table", 1.5, 1.6, 4.5, 3.2, 0.75, intensity=0.4)
        rect(rid + "_shelf", "cabinet", 0.1, depth - 0.5, 2.5, depth - 0.1, 2.0, intensity=0.35,
             bands=[(0.3, 0.5, 0.15), (1.0, 1.2, 0.8), (1.6, 1.9, 0.15)])
    elif layout == "lab_twin":
        rect(rid + "_bench1", "table", 1.0, 2.0, 3.4, 2.8, 0.9, intensity=0.4)
        rect(rid + "_bench2", "table", 4.4, 2.0, 6.8, 2.8, 0.9, intensity=0.4)
        rect(rid + "_rack", "cabinet", width - 0.7, depth - 1.8, width - 0.1, depth - 0.2, 1.9, intensity=0.25)
        rect(rid + "_cabinet", "cabinet", 0.1, depth - 0.6, 1.3, depth - 0.1, 1.8, intensity=0.3)
    elif layout == "lab":
        for k in range(3):
            rect("%s_bench%d" % (rid, k), "table", 1.5 + 3.3 * k, 2.5, 4.0 + 3.3 * k, 3.3, 0.9, intensity=0.4)
        rect(rid + "_ac", "ac_unit", width - 1.4, depth - 0.8, width - 0.1, depth - 0.1, 1.2, smooth=True,
             intensity=0.8)
        rect(rid + "_shelves", "cabinet", 0.1, 4.0, 0.6, 6.5, 2.0, intensity=0.3)
    elif layout == "big_lab":
        for k in range(4):
            rect("%s_table%d" % (rid, k), "table", 2.0 + 3.2 * k, 3.0, 4.2 + 3.2 * k, 4.0, 0.75, intensity=0.4)
        for k in range(3):
            rect("%s_rack%d" % (rid, k), "cabinet", 2.0 + 4.0 * k, 6.5, 3.2 + 4.0 * k, 7.3, 2.0, intensity=0.25)
        rect(rid + "_ac", "ac_unit", width - 1.5, depth - 0.8, width - 0.1, depth - 0.1, 1.2, smooth=True,
             intensity=0.8)
    elif layout == "conference":
        rect(rid + "_table", "table", 2.5, 2.5, 7.5, 5.0, 0.75, intensity=0.35)
        rect(rid + "_credenza", "cabinet", 3.0, depth - 0.5, 7.0, depth - 0.1, 1.1, intensity=0.3)
    # Every room has a whiteboard 2 cm in front of one side wall: smooth and uniformly bright.
    board_u = 0.02 if layout not in ("lab", "big_lab") else width - 0.02
    a, c = at(board_u, 1.0), at(board_u, min(depth - 0.3, 1.0 + min(2.4, depth - 1.5)))
    b.surface(rid + "_whiteboard", "whiteboard", [a, c], height=2.0, smooth=True, intensity=0.95)


def poster_bands(rng, length, count, variant_shift=0.0):
    bands, placed = [], 0
    while placed < count:
        start = rng.uniform(0.4, max(0.5, length - 1.4)) + variant_shift
        w = rng.uniform(0.5, 1.0)
        if all(start > e + 0.2 or start + w < s - 0.2 for s, e, _ in bands) and start + w < length - 0.2:
            bands.append((start, start + w, rng.choice([0.15, 0.25, 0.85])))
            placed += 1
    return sorted(bands)


def main(path):
    b = Builder()
    rng = random.Random(312)
    north_gaps, south_gaps = [], []
    for name, side, x0, width, depth, door_offset, layout in ROOMS:
        rid = "eb" + name.split()[1]
        rx0, ry0, rx1, ry1 = room_geometry(side, x0, width, depth)
        front_y = ry0 if side > 0 else ry1
        back_y = ry1 if side > 0 else ry0
        dx0, dx1 = x0 + door_offset, x0 + door_offset + DOOR_WIDTH
        (north_gaps if side > 0 else south_gaps).append((dx0, dx1))
        # Posters: the twins share their poster pattern (one seed per pair) but for one band.
        poster_rng = random.Random({"lab_twin": 330, "office_twin": 335}.get(layout, rng.randrange(1 << 30)))
        back_bands = poster_bands(poster_rng, width, 2 if width > 4 else 1)
        if name == "EB 350":
            back_bands[-1] = (back_bands[-1][0], back_bands[-1][1], 0.85 if back_bands[-1][2] < 0.5 else 0.15)
        side_bands = poster_bands(poster_rng, depth, 1)
        # Walls: the back and the two sides. The front is the corridor wall, broken at the doorway.
        # The back wall is the outside wall: a window in its middle.
        window = min(2.0, width / 3)
        b.surface(rid + "_back", "wall", [(rx0, back_y), (rx1, back_y)], bands=back_bands,
                  windows=[((width - window) / 2, (width + window) / 2)])
        b.surface(rid + "_west", "wall", [(rx0, ry0), (rx0, ry1)], bands=side_bands)
        b.surface(rid + "_east", "wall", [(rx1, ry0), (rx1, ry1)])
        variant = "ac" if name == "EB 345" else ""
        furnish(b, rid, layout, rx0, ry0, rx1, ry1, side, variant)
        b.rooms.append({"id": rid, "name": name,
                        "polygon": [[r3(rx0), r3(ry0)], [r3(rx1), r3(ry0)], [r3(rx1), r3(ry1)], [r3(rx0), r3(ry1)]],
                        "doors": ["d" + rid[2:]]})
        b.doorways.append({"id": "d" + rid[2:], "a": [r3(dx0), r3(front_y)], "b": [r3(dx1), r3(front_y)],
                           "room": rid, "open": True})

    # Corridor walls, broken at the doorways; door frames are dark bands beside each opening.
    for y, gaps, tag in ((CORRIDOR_Y1, north_gaps, "n"), (CORRIDOR_Y0, south_gaps, "s")):
        edges = [0.0] + [v for g in sorted(gaps) for v in g] + [CORRIDOR_X1]
        for k in range(0, len(edges), 2):
            a, c = edges[k], edges[k + 1]
            length = c - a
            bands = []
            if k > 0:
                bands.append((0.0, 0.12, 0.12))          # frame east of the previous door
            if k + 2 < len(edges):
                bands.append((length - 0.12, length, 0.12))  # frame west of the next door
            if length > 3.0:
                mid = length / 2
                bands.append((mid - 0.4, mid + 0.4, 0.8))    # notice board
            b.surface("corridor_%s%d" % (tag, k // 2), "wall", [(a, y), (c, y)], bands=sorted(bands))
    b.surface("corridor_west", "wall", [(0.0, CORRIDOR_Y0), (0.0, CORRIDOR_Y1)])
    b.surface("corridor_east", "wall", [(CORRIDOR_X1, CORRIDOR_Y0), (CORRIDOR_X1, CORRIDOR_Y1)], smooth=True,
              intensity=0.7, windows=[(0.0, CORRIDOR_Y1 - CORRIDOR_Y0)])  # a glass door at the end of the corridor

    write(path, b)


def write(path, b):
    def flow(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, (int, float)):
            return repr(v)
        if isinstance(v, str):
            return '"%s"' % v if " " in v else v
        if isinstance(v, list):
            return "[" + ", ".join(flow(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{" + ", ".join("%s: %s" % (k, flow(x)) for k, x in v.items()) + "}"
        raise TypeError(v)

    lines = ["# The default world: generated by scripts/make_default_world.py (do not edit by hand).",
             "format_version: 1", 'name: "EB floor 3"',
             "defaults: {rough_specular_threshold_deg: 70, smooth_specular_threshold_deg: 15, door_height: 2.1,"
             " door_locale_radius: 3.0}", "surfaces:"]
    lines += ["  - " + flow(s) for s in b.surfaces]
    lines.append("rooms:")
    lines += ["  - " + flow(r) for r in b.rooms]
    lines.append("doorways:")
    lines += ["  - " + flow(d) for d in b.doorways]
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)
    print("wrote %s: %d surfaces, %d rooms, %d doorways" % (path, len(b.surfaces), len(b.rooms), len(b.doorways)))


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.strip().split("\n\n")[0])
    p.add_argument("out", nargs="?", default="maps/eb_floor3.world.yaml",
                   help="the world file to write (default: maps/eb_floor3.world.yaml)")
    main(p.parse_args().out)
