"""The Python world reader on the committed default world (written by the C++ saveWorld's format) and on
broken files."""

import os
import tempfile
import unittest

from locale_world import WorldFileError, load_world

DEFAULT_WORLD = os.path.join(os.path.dirname(__file__), "..", "..", "..", "maps", "eb_floor3.world.yaml")


class WorldFileTest(unittest.TestCase):
    def test_default_world(self):
        world = load_world(DEFAULT_WORLD)
        self.assertEqual(len(world.rooms), 10)
        self.assertEqual(len(world.doorways), 10)
        self.assertEqual(world.room("eb312").name, "EB 312")
        pairs = world.door_room_pairs()
        self.assertEqual(len(pairs), 10)
        self.assertEqual(pairs["door_d312"], "room_eb312")
        self.assertGreaterEqual(len(world.room("eb312").polygon), 4)

    def test_a_doorway_two_rooms_list_pairs_with_the_room_it_opens_into(self):
        path = self.write("format_version: 1\n"
                          "rooms: [{id: big, name: Big, polygon: [[0, 0], [5, 0], [5, 4], [0, 4]], doors: [d1]},\n"
                          "        {id: small, name: Small, polygon: [[5, 0], [8, 0], [8, 4], [5, 4]], doors: [d1]}]\n"
                          "doorways: [{id: d1, a: [5, 1.5], b: [5, 2.5], room: small}]\n")
        self.assertEqual(load_world(path).door_room_pairs(), {"door_d1": "room_small"})

    def write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".world.yaml", delete=False)
        f.write(text)
        f.close()
        self.addCleanup(os.remove, f.name)
        return f.name

    def test_errors_name_the_file_and_the_item(self):
        missing = os.path.join(tempfile.gettempdir(), "no_such.world.yaml")
        with self.assertRaisesRegex(WorldFileError, "no_such.world.yaml"):
            load_world(missing)
        path = self.write("format_version: 2\n")
        with self.assertRaisesRegex(WorldFileError, "format_version 2"):
            load_world(path)
        path = self.write("format_version: 1\nrooms: [{id: a, name: A, polygon: [[0, 0], [1]]}]\n")
        with self.assertRaisesRegex(WorldFileError, r"rooms\[0\]\.polygon"):
            load_world(path)
        for value in (".inf", ".nan", "1e308"):  # fuzzed copies of the default world were accepted with them
            path = self.write("format_version: 1\nrooms: [{id: a, name: A, polygon: [[0, 0], [%s, 0], [1, 1]]}]\n"
                              % value)
            with self.assertRaisesRegex(WorldFileError, r"rooms\[0\]\.polygon: a point must hold two finite"):
                load_world(path)
        path = self.write("format_version: [1\n")
        with self.assertRaisesRegex(WorldFileError, "not YAML"):
            load_world(path)


if __name__ == "__main__":
    unittest.main()
