"""The one Python reader of world files (locale_world's YAML format, see world_io.h)."""

from locale_world.world_file import Doorway, Room, World, WorldFileError, load_world

__all__ = ["Doorway", "Room", "World", "WorldFileError", "load_world"]
