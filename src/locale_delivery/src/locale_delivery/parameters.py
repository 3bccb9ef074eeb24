"""The delivery planner's parameters, read and checked in one place (the README's table lists them)."""

import math

# name: default. Positive numbers unless listed below.
NUMBERS = {
    "speed": 0.4,             # m/s along the corridor
    "turn_rate": 0.8,         # rad/s
    "door_depth": 1.8,        # m into the room on a door's pattern
    "approach": 1.6,          # m along the corridor before and after a doorway on a door's pattern
    "door_width": 0.9,        # m between the jambs
    "room_loop_reach": 9.0,   # m into the room a scanned loop's points may lie
    "settle": 1.5,            # s standing still to listen to the sonar ring
    "room_margin": 1.0,       # m short of what a beam sees, for a scanned loop's points
    "room_open_depth": 2.2,   # m: a scanned loop reaching less deep follows the walls instead
    "wall_distance": 0.85,    # m from the left wall when following a room's walls
    "room_time": 300.0,       # s a room's loop may take
    "robot_radius": 0.3,      # m
    # m: a leg keeps this clear of what the IR detectors saw below the sonar plane (a little less than the
    # footprint's radius: between footprint and detectors' reach, nothing is seen either way).
    "low_clearance": 0.2,
    "max_heading_fix": 20.0,  # deg: a jamb fix turning the door frame more is a misheard jamb
    "route_tolerance": 0.6,   # m off the route a leg after a cut one may go
    "keep_off": 0.65,         # m: room legs steer off what the sonars aside hear closer
    "fix_tolerance": 0.05,    # m: jamb fixes farther from one rigid frame are a misheard jamb
}
FLAGS = {"repeat_route": True, "second_look": True, "wall_fix": True, "square_fix": True, "learn_drift": True}
NAMES = {"manager": "locale_manager", "localizer": "locale_localizer", "mapper": "himm_mapper",
         "odom_frame": "odom", "mapping_frame": "delivery_locale", "base_frame": "base_link"}


# The robot's sensor topics and mount frames: patterns with the transducer's index {k} or the bumper's {name}
# (the defaults are the simulator's names; a real robot's driver may use others).
TOPICS = [("sonar_topic", "sonar/{k}", "k"), ("ir_topic", "ir/{k}", "k"), ("bumper_topic", "bumper/{name}", "name"),
          ("sonar_frame", "sonar_{k}", "k"), ("ir_frame", "ir_{k}", "k")]
NAMES["odom_topic"] = "odom"


class PlannerParameters:
    """The parameters from `get(name, default)` (rospy.get_param with "~" names, or a dict's get in a
    test). Raises ValueError naming a bad one."""

    def __init__(self, get):
        for name, default in NUMBERS.items():
            value = get(name, default)
            if not (isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0 and
                    math.isfinite(value)):
                raise ValueError("~%s must be a positive number, got %r" % (name, value))
            setattr(self, name, value)
        for name, default in FLAGS.items():
            value = get(name, default)
            if not isinstance(value, bool):
                raise ValueError("~%s must be true or false, got %r" % (name, value))
            setattr(self, name, value)
        for name, default in NAMES.items():
            setattr(self, name, get(name, default))
        # m: a room is mapped in its door's frame shifted this far in (the training grids' layout; 0: the
        # room's grid centred on its doorway, as a laser robot's are taught).
        self.room_grid_shift = get("room_grid_shift", 8.0)
        if not (isinstance(self.room_grid_shift, (int, float)) and not isinstance(self.room_grid_shift, bool) and
                0 <= self.room_grid_shift <= 10):
            raise ValueError("~room_grid_shift must be a number of metres in [0, 10], got %r" % (self.room_grid_shift,))
        self.min_belief = get("min_belief", 0.5)
        if not (isinstance(self.min_belief, (int, float)) and 0 < self.min_belief <= 1):
            raise ValueError("~min_belief must be in (0, 1], got %r" % (self.min_belief,))
        self.max_doors = get("max_doors", 8)
        if not (isinstance(self.max_doors, int) and self.max_doors >= 1):
            raise ValueError("~max_doors must be a whole number >= 1, got %r" % (self.max_doors,))
        self.fix_depths = get("fix_depths", [1.1, 0.6])
        if (not isinstance(self.fix_depths, list) or not 1 <= len(self.fix_depths) <= 4 or
                not all(isinstance(d, (int, float)) and 0.4 <= d <= 1.6 for d in self.fix_depths)):
            raise ValueError("~fix_depths must be a list of 1 to 4 depths in [0.4, 1.6] m, got %r" % (self.fix_depths,))
        self.sonar_count = get("sonar_count", 24)
        if not (isinstance(self.sonar_count, int) and self.sonar_count >= 4 and self.sonar_count % 4 == 0):
            raise ValueError("~sonar_count must be a positive multiple of 4, got %r" % (self.sonar_count,))
        self.ir_count = get("ir_count", 8)
        if not (isinstance(self.ir_count, int) and self.ir_count >= 8 and self.ir_count % 8 == 0):
            raise ValueError("~ir_count must be a positive multiple of 8, got %r" % (self.ir_count,))
        self.bumpers = get("bumpers", ["front", "left", "back", "right"])
        for name, default, field in TOPICS:
            value = get(name, default)
            try:
                ok = isinstance(value, str) and "{%s}" % field in value and not value.format(**{field: 0}).endswith("/")
            except (KeyError, IndexError, ValueError):
                ok = False  # another {field}, an unbalanced brace
            if not ok:
                raise ValueError("~%s must be a name with {%s} in it, got %r" % (name, field, value))
            setattr(self, name, value)
