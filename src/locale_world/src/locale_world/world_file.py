"""A world file's rooms and doorways for the Python tools (the lab, the delivery bench, the floor-plan
experiment). The C++ loader (locale_world/world_io.h) is the reference: this reads the same format,
version 1, and names the locales as it does (room_<room id>, door_<doorway id>). Surfaces are not read."""

from collections import namedtuple

import yaml

FORMAT_VERSION = 1

Room = namedtuple("Room", "id name polygon doors")
Doorway = namedtuple("Doorway", "id a b room open")


class WorldFileError(RuntimeError):
    """A world file that cannot be read: the message names the file and what is wrong."""


class World:
    def __init__(self, name, rooms, doorways):
        self.name = name
        self.rooms = rooms
        self.doorways = doorways

    def room(self, room_id):
        for r in self.rooms:
            if r.id == room_id:
                return r
        raise KeyError("no room '%s'; the rooms are %s" % (room_id, ", ".join(r.id for r in self.rooms)))

    @staticmethod
    def room_locale(room_id):
        return "room_" + room_id

    @staticmethod
    def door_locale(doorway_id):
        return "door_" + doorway_id

    def door_room_pairs(self):
        """{door locale id: room locale id}: each doorway a room lists paired with it, a doorway that two
        rooms list (one locale) with the room it opens into, as the C++ loader's door locale is."""
        opens_into = {d.id: d.room for d in self.doorways}
        return {self.door_locale(d): self.room_locale(r.id) for r in self.rooms for d in r.doors
                if opens_into.get(d, r.id) == r.id}


MAX_COORDINATE = 1e6  # m: a building lies within a few kilometres of its origin (as the C++ loader)


def _points(value, where):
    if not isinstance(value, list) or not all(isinstance(p, list) and len(p) == 2 for p in value):
        raise ValueError("%s must be a list of [x, y]" % where)
    points = [(float(x), float(y)) for x, y in value]
    for p in points:
        if not all(abs(c) <= MAX_COORDINATE for c in p):  # also false for NaN
            raise ValueError("%s: a point must hold two finite numbers within +-1e6 m, got %r" % (where, list(p)))
    return points


def load_world(path):
    """The world at `path`. Raises WorldFileError naming the file and the item that is wrong."""
    try:
        with open(path) as f:  # libyaml's loader where there is one: a floor plan's world is thousands of walls
            data = yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except OSError as error:
        raise WorldFileError("world file %s: %s" % (path, error.strerror or error))
    except yaml.YAMLError as error:
        raise WorldFileError("world file %s: not YAML: %s" % (path, error))
    if not isinstance(data, dict):
        raise WorldFileError("world file %s: not a mapping" % path)
    version = data.get("format_version")
    if version != FORMAT_VERSION:
        raise WorldFileError("world file %s: format_version %r, this reader knows %d" % (path, version, FORMAT_VERSION))
    rooms, doorways = [], []
    try:
        for i, r in enumerate(data.get("rooms") or []):
            where = "rooms[%d]" % i
            rooms.append(Room(str(r["id"]), str(r.get("name", r["id"])), _points(r["polygon"], where + ".polygon"),
                              [str(d) for d in r.get("doors") or []]))
        for i, d in enumerate(data.get("doorways") or []):
            where = "doorways[%d]" % i
            a, b = _points([d["a"], d["b"]], where + " a and b")
            doorways.append(Doorway(str(d["id"]), a, b, str(d["room"]), bool(d.get("open", True))))
    except (KeyError, TypeError, ValueError) as error:
        raise WorldFileError("world file %s: %s: %s" % (path, where, error))
    return World(str(data.get("name", "")), rooms, doorways)
