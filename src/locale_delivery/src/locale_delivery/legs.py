"""The rules that end a careful leg early: what the sonar ring and the IR detectors say is in the robot's
way. Free of ROS: `CarefulLeg.check` takes the time and the Sensors state."""

import math
from collections import namedtuple

# Why a careful leg ended (LegCut.why). Something low came into the reach of an IR 45 degrees aside after
# it saw nothing: a corner that may pass close, or a table edge up to 0.78 m aside (a binary detector
# cannot tell which).
LOW_ASIDE_AFTER_NOTHING = "an IR 45 degrees aside saw something after nothing"
# The IR 45 degrees one side alone saw something all along 0.15 m of the way: a table edge closer than
# 0.4 m, or a table's corner ahead of that side that has not yet reached the IR at 90 degrees.
LOW_EDGE_ASIDE = "something low close %s of the way"
# The rules of an IR aside: a leg they cut, the robot still on it, may go on to its corner once.
LOW_ASIDE_RULES = frozenset({LOW_ASIDE_AFTER_NOTHING, LOW_EDGE_ASIDE % "left", LOW_EDGE_ASIDE % "right"})

# m from the robot's centre: an echo this close ahead or beside ends a careful leg.
STOP_AHEAD = 0.65
STOP_BESIDE = 0.5
# s without a detection that count as "nothing" (one missed reading of an IR is not).
CLEAR_FOR = 0.3
# m: an edge seen by the IR 45 degrees aside alone over this stretch is closer than the footprint allows.
EDGE_STRETCH = 0.15
# m driven after the front IR first saw something lower than the sonar plane: the leg ends there.
FRONT_IR_REACH = 0.4

LegCut = namedtuple("LegCut", "why by_low beside")
LegCut.__doc__ = """Why a careful leg ended: the rule, whether an IR rule (furniture below the sonar plane) cut
it, and whether a sonar echo close beside did."""


class Aborted(Exception):
    """The goal cannot go on (preempted, shut down, blocked, lost): the message says why."""


class TimeWentBack(Aborted):
    """ROS time went back (a bag played again, the simulator restarted): odometry, the anchor of the building
    and every reading's age are stale."""


class CarefulLeg:
    """The early-stop rules of one leg, with what they remember along it: since when each IR has seen
    nothing, where the front IR first saw something, where an edge aside began.

    A leg stops for an echo within STOP_AHEAD ahead or STOP_BESIDE beside; for something lower than the
    sonar plane FRONT_IR_REACH after the front IR first saw it, at once when it saw it from the start; with
    `low_beside` (room legs) also when an IR 45 degrees aside sees something after nothing, or alone along
    EDGE_STRETCH of the way (a table edge it drives along)."""

    def __init__(self, low_beside):
        self.low_beside = low_beside
        self.restart()

    def restart(self):
        """After a turn on the spot: something else is ahead."""
        self.clear = {}       # "front", "beside", "edge1", "edge-1": since when that IR has seen nothing
        self.seen_clear = {}  # key -> the IR has seen nothing for CLEAR_FOR since the leg began
        self.edge = {}        # side -> where the IR 45 degrees that side began to see what the one at 90 does not
        self.ir_at = None     # where the front IR first detected something after seeing nothing
        self.start = None

    def _was_clear(self, key, detected, now):
        self.clear[key] = None if detected else (self.clear.get(key) if self.clear.get(key) is not None else now)
        return self.clear[key] is not None and now - self.clear[key] >= CLEAR_FOR

    def check(self, now, px, py, sensors):
        """A LegCut when the leg must end here, else None."""
        self.start = self.start or (px, py)
        detected = sensors.ir_front()
        if self.ir_at is None and detected and self.seen_clear.get("front"):
            self.ir_at = (px, py)
        self.seen_clear["front"] = self.seen_clear.get("front") or self._was_clear("front", detected, now)
        # Something low already in front when the leg began: it may be close, do not go on.
        moved = math.hypot(px - self.start[0], py - self.start[1])
        blocked_low = "the IR ahead saw something from the start" if (
            detected and not self.seen_clear["front"] and moved > 0.05) else None
        if self.low_beside:
            low = sensors.ir_diagonal()
            if low and self.seen_clear.get("beside", False):
                blocked_low = blocked_low or LOW_ASIDE_AFTER_NOTHING
            self.seen_clear["beside"] = self.seen_clear.get("beside") or self._was_clear("beside", low, now)
            for side in (1, -1):
                # Along a table edge the IR 45 degrees that side sees it 0.28 to 0.78 m beside the way, the one
                # at 90 degrees 0.4 to 1.1 m: the first alone is an edge closer than 0.4 m.
                diagonal, square = sensors.ir_side(side)
                if self._was_clear("edge%d" % side, diagonal, now) or square:
                    self.edge.pop(side, None)
                elif diagonal or side in self.edge:  # a missed reading does not end the stretch
                    since = self.edge.setdefault(side, (px, py))
                    if math.hypot(px - since[0], py - since[1]) > EDGE_STRETCH:
                        blocked_low = blocked_low or LOW_EDGE_ASIDE % ("left" if side > 0 else "right")
        n = len(sensors.mounts)
        beside = sensors.side_clearance(-n // 4, n // 4)  # -90 .. 90 degrees
        ahead = sensors.front_clearance()
        close_beside = "a sonar echo %.2f m beside" % beside if beside < STOP_BESIDE else None
        why = ("a sonar echo %.2f m ahead" % ahead if ahead < STOP_AHEAD else blocked_low or close_beside or
               ("the IR ahead saw something %.1f m back" % FRONT_IR_REACH if self.ir_at is not None and
                math.hypot(px - self.ir_at[0], py - self.ir_at[1]) > FRONT_IR_REACH else None))
        if not why:
            return None
        return LegCut(why, ahead >= STOP_AHEAD and not beside < STOP_BESIDE, why == close_beside)
