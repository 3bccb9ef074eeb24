"""A dataset of locale map sets: the index.csv that build_dataset and log_to_maps write, read by the one
index reader (locale_core/dataset_index.h, through the binding), and the maps it names.

Index columns used: locale_id, locale_name, locale_type (room or door), run, map_name (the map set's
path under the dataset directory, without extension). A map set
with a laser map and no sonar map (locale_import's log_to_maps of a laser-only log) has its laser map
stand in for the sonar's: the laser plugin builds it with the sonar's HIMM rule, beam by beam.
"""

import csv
import os
import sys

import locale_lab_py as lf
from locale_world import WorldFileError, load_world


class DatasetError(RuntimeError):
    pass


class MapSet:
    """One visit's maps of one locale: {sensor: uint8 grid}."""

    def __init__(self, row, maps):
        self.locale_id = row["locale_id"]
        self.locale_name = row["locale_name"]
        self.locale_type = row["locale_type"]
        self.run = row["run"]
        self.map_name = row["map_name"]
        self.maps = maps


def load_dataset(directory, warn=lambda message: print(message, file=sys.stderr), confine_rooms=False):
    """All readable map sets of a dataset. A map set whose files are missing or corrupt is reported by
    name and skipped; a missing or malformed index raises DatasetError naming it. `confine_rooms`: each
    room's maps cut to the room (its free space cut at the doorway; what was seen through it dropped)."""
    index = os.path.join(directory, "index.csv")
    if not os.path.isfile(index):
        raise DatasetError("no dataset index at %s (a build_dataset directory has one)" % index)
    try:
        rows, problems = lf.read_dataset_index(index)
    except RuntimeError as error:
        raise DatasetError(str(error))
    for problem in problems:
        warn("%s %s: skipped" % (index, problem))
    sets, skipped, laser = [], len(problems), 0
    for row in rows:
        folder, name = os.path.split(row["map_name"])
        try:
            maps = lf.load_locale_maps(os.path.join(directory, folder), name,
                                       confine_to_room=confine_rooms and row["locale_type"] == "room")
        except RuntimeError as error:
            warn("%s: map set '%s' unreadable (%s): skipped" % (index, row["map_name"], error))
            skipped += 1
            continue
        if "sonar" not in maps and "laser" in maps:
            maps["sonar"] = maps.pop("laser")
            laser += 1
        sets.append(MapSet(row, maps))
    if not sets:
        raise DatasetError("%s names no readable map set" % index)
    if laser:
        warn("%s: %d map sets have a laser map and no sonar map: the laser map stands in for the sonar's" %
             (index, laser))
    return sets, skipped


def load_datasets(directories, worlds=(), warn=lambda message: print(message, file=sys.stderr), confine_rooms=False):
    """The map sets of one or more datasets, with {door locale id: room locale id} of their worlds
    (`worlds`: none, or one per dataset, in the same order). Several datasets are several buildings in one
    experiment: each locale's id and name then start with its dataset's folder name (`<folder>/`), so two
    buildings' `room_1` stay two locales."""
    if worlds and len(worlds) != len(directories):
        raise DatasetError("give one world file per dataset (%d datasets, %d worlds), or none" %
                           (len(directories), len(worlds)))
    labels = [os.path.basename(os.path.normpath(d)) for d in directories]
    if len(set(labels)) < len(labels):
        labels = ["%d_%s" % (k, label) for k, label in enumerate(labels)]
    sets, skipped, room_of_door = [], 0, {}
    for k, directory in enumerate(directories):
        these, unreadable = load_dataset(directory, warn, confine_rooms)
        pairs = door_room_pairs(worlds[k]) if worlds else {}
        if len(directories) > 1:
            prefix = labels[k] + "/"
            for s in these:
                s.locale_id, s.locale_name = prefix + s.locale_id, prefix + s.locale_name
            pairs = {prefix + door: prefix + room for door, room in pairs.items()}
        sets += these
        skipped += unreadable
        room_of_door.update(pairs)
    return sets, skipped, room_of_door


def leave_out(sets, locale_ids):
    """The map sets of every locale but those named (ids as the experiment names them, with the dataset's
    folder first when there are several). An id no map set has raises DatasetError naming it."""
    known = {s.locale_id for s in sets}
    unknown = [i for i in locale_ids if i not in known]
    if unknown:
        raise DatasetError("--leave-out: no locale %s in the dataset (it has %s)" %
                           (", ".join(unknown), ", ".join(sorted(known))))
    return [s for s in sets if s.locale_id not in set(locale_ids)]


def without_sensors(sets, sensors):
    """The map sets with the maps of `sensors` dropped. The sonar map (or the laser map standing in for it)
    aligns every match and cannot go; a sensor no map set has raises DatasetError naming it."""
    if "sonar" in sensors or "laser" in sensors:
        raise DatasetError("--without-sensors: the sonar map (or a laser map in its place) aligns every match "
                           "and cannot be left out")
    present = set().union(*(s.maps for s in sets)) if sets else set()
    unknown = [x for x in sensors if x not in present]
    if unknown:
        raise DatasetError("--without-sensors: no map set has a %s map (they have %s)" %
                           (", ".join(unknown), ", ".join(sorted(present))))
    for s in sets:
        s.maps = {sensor: grid for sensor, grid in s.maps.items() if sensor not in sensors}
    return sets


def read_feature_table(path, locale_type):
    """A dataset_features CSV's rows of one locale type: (X, y, feature names, class ids); labels 0..n-1
    in sorted locale-id order."""
    import numpy as np

    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["locale_type"] == locale_type]
    if not rows:
        raise DatasetError("%s has no %s rows" % (path, locale_type))
    names = [c for c in rows[0] if c not in ("locale_id", "locale_name", "locale_type", "run", "empty_sensors")]
    ids = sorted({r["locale_id"] for r in rows})
    X = np.array([[float(r[c]) for c in names] for r in rows])
    return X, np.array([ids.index(r["locale_id"]) for r in rows]), names, ids


def door_room_pairs(world_file):
    """{door locale id: room locale id} from a world file's rooms (each lists its doors), using the
    simulator's dataset ids: room_<room id>, door_<door id>. Empty when there is no world file."""
    if not world_file:
        return {}
    try:
        return load_world(world_file).door_room_pairs()
    except WorldFileError as error:
        raise DatasetError(str(error))
