"""The rules that end a careful leg (locale_delivery.legs) on the Sensors state, fed the messages a robot
with a ring of 24 sonars and 8 IR detectors would send; the planner's parameters and the sensor state."""

import math
import os
import sys
import unittest
from types import SimpleNamespace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "src"))

from locale_delivery.legs import LOW_ASIDE_AFTER_NOTHING, LOW_EDGE_ASIDE, CarefulLeg  # noqa: E402
from locale_delivery.parameters import PlannerParameters  # noqa: E402
from locale_delivery.sensors import Sensors  # noqa: E402

RING = 0.3  # m from the centre to each transducer


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


def ring_robot(clock):
    s = Sensors(24, 8, clock)
    for k in range(24):
        a = 2 * math.pi * k / 24
        s.mounts[k] = (RING * math.cos(a), RING * math.sin(a), math.atan2(math.sin(a), math.cos(a)))
    for k in range(8):
        a = 2 * math.pi * k / 8
        s.ir_mounts[k] = (RING * math.cos(a), RING * math.sin(a), math.atan2(math.sin(a), math.cos(a)))
    return s


def sonar(s, k, distance_from_centre, stamp=1):
    msg = SimpleNamespace(range=distance_from_centre - RING, header=SimpleNamespace(stamp=stamp))
    for _ in range(3):  # the last few echoes
        s.on_sonar(msg, k)


def ir(s, k, detected):
    s.on_ir(SimpleNamespace(range=-math.inf if detected else math.inf, min_range=0.1, max_range=0.8), k)


class CarefulLegTest(unittest.TestCase):
    def setUp(self):
        self.clock = Clock()
        self.s = ring_robot(self.clock)

    def drive(self, leg, distance, step=0.02, before=None):
        """Moves the robot along +x in steps of `step` m, 0.05 s apart; the first cut or None."""
        x = 0.0
        while x <= distance:
            if before:
                before(x)
            cut = leg.check(self.clock.t, x, 0.0, self.s)
            if cut:
                return cut, x
            x += step
            self.clock.t += 0.05
        return None, x

    def test_open_space_never_ends_a_leg(self):
        self.assertEqual(self.drive(CarefulLeg(low_beside=True), 2.0)[0], None)

    def test_an_echo_ahead_ends_it_and_is_no_ir_rule(self):
        sonar(self.s, 0, 0.6)
        cut, _ = self.drive(CarefulLeg(low_beside=False), 1.0)
        self.assertEqual(cut.why, "a sonar echo 0.60 m ahead")
        self.assertFalse(cut.by_low)
        self.assertFalse(cut.beside)

    def test_an_echo_close_beside(self):
        sonar(self.s, 6, 0.45)  # 90 degrees left
        cut, _ = self.drive(CarefulLeg(low_beside=False), 1.0)
        self.assertTrue(cut.beside, cut)
        self.assertFalse(cut.by_low)

    def test_the_front_ir_from_the_start_ends_it_at_once(self):
        ir(self.s, 0, True)
        ir(self.s, 0, True)  # two readings running
        cut, x = self.drive(CarefulLeg(low_beside=False), 1.0)
        self.assertEqual(cut.why, "the IR ahead saw something from the start")
        self.assertTrue(cut.by_low)
        self.assertLess(x, 0.1)

    def test_the_front_ir_after_nothing_ends_it_04_m_on(self):
        detect_from = 0.5

        def front(x):
            ir(self.s, 0, x >= detect_from)

        cut, x = self.drive(CarefulLeg(low_beside=False), 2.0, before=front)
        self.assertEqual(cut.why, "the IR ahead saw something 0.4 m back")
        self.assertAlmostEqual(x - detect_from, 0.44, delta=0.05)  # the second detection, then 0.4 m

    def test_a_single_false_detection_is_not_a_detection(self):
        def once(x):
            ir(self.s, 0, abs(x - 0.5) < 0.01)

        self.assertEqual(self.drive(CarefulLeg(low_beside=True), 1.5, before=once)[0], None)

    def test_the_ir_aside_after_nothing(self):
        def diagonal(x):
            ir(self.s, 1, x >= 0.6)  # 45 degrees left, nothing the sonar there hears

        cut, _ = self.drive(CarefulLeg(low_beside=True), 2.0, before=diagonal)
        self.assertEqual(cut.why, LOW_ASIDE_AFTER_NOTHING)
        self.assertTrue(cut.by_low)
        # A room leg's rules only: a corridor leg drives on.
        self.s = ring_robot(self.clock)
        self.assertEqual(self.drive(CarefulLeg(low_beside=False), 2.0, before=diagonal)[0], None)

    def test_an_edge_seen_from_the_start_by_the_diagonal_alone(self):
        def diagonal(x):
            ir(self.s, 7, True)  # 45 degrees right, all along; the one at 90 degrees sees nothing

        cut, x = self.drive(CarefulLeg(low_beside=True), 2.0, before=diagonal)
        self.assertEqual(cut.why, LOW_EDGE_ASIDE % "right")
        self.assertAlmostEqual(x, 0.16, delta=0.03)

    def test_a_wall_the_sonar_hears_too_is_no_low_obstacle(self):
        sonar(self.s, 3, 0.9)  # the sonar at 45 degrees left hears it within the IR's reach plus 0.1 m

        def diagonal(x):
            ir(self.s, 1, x >= 0.6)

        self.assertEqual(self.drive(CarefulLeg(low_beside=True), 2.0, before=diagonal)[0], None)


class SensorsTest(unittest.TestCase):
    def test_readings(self):
        s = ring_robot(Clock())
        self.assertFalse(s.on_sonar(SimpleNamespace(range=math.nan, header=SimpleNamespace(stamp=1)), 0))
        self.assertEqual(s.centre_distance(0), (math.inf, None))
        s.on_bumper(SimpleNamespace(contact=True), "left")
        s.on_bumper(SimpleNamespace(contact=True), "front")
        self.assertEqual(s.bumped(), "front, left")
        self.assertEqual(s.side_sonars(), (6, 18))
        self.assertEqual(s.jamb_beams(), ((2, 3), (22, 21)))
        self.assertEqual(s.beams_towards(0.0), (0,))


class ParametersTest(unittest.TestCase):
    def test_defaults_and_bad_values(self):
        p = PlannerParameters(lambda name, default: default)
        self.assertEqual(p.speed, 0.4)
        self.assertEqual(p.fix_depths, [1.1, 0.6])
        self.assertTrue(p.repeat_route)
        self.assertEqual((p.room_grid_shift, p.room_loop_reach), (8.0, 9.0))
        centred = PlannerParameters(lambda name, default: 0.0 if name == "room_grid_shift" else default)
        self.assertEqual(centred.room_grid_shift, 0.0)  # a laser robot's rooms, centred on their doorways
        for name, value in (("speed", -1.0), ("room_time", math.inf), ("wall_fix", "yes"), ("min_belief", 1.5),
                            ("fix_depths", [0.2]), ("sonar_count", 10), ("max_doors", 0), ("keep_off", True),
                            ("room_grid_shift", -1.0), ("room_grid_shift", math.nan), ("room_loop_reach", 0.0)):
            with self.assertRaisesRegex(ValueError, "~" + name):
                PlannerParameters(lambda n, default, name=name, value=value: value if n == name else default)

    def test_the_robots_topic_and_frame_names(self):
        p = PlannerParameters(lambda name, default: default)  # the simulator's
        self.assertEqual((p.sonar_topic.format(k=7), p.ir_topic.format(k=2), p.bumper_topic.format(name="front"),
                          p.sonar_frame.format(k=0), p.odom_topic), ("sonar/7", "ir/2", "bumper/front", "sonar_0", "odom"))
        given = {"sonar_topic": "/pioneer/sonar_ring/{k}/range", "sonar_frame": "sonar{k}_link"}
        p = PlannerParameters(lambda name, default: given.get(name, default))
        self.assertEqual((p.sonar_topic.format(k=23), p.sonar_frame.format(k=3)),
                         ("/pioneer/sonar_ring/23/range", "sonar3_link"))
        for name, value in (("sonar_topic", "sonar/"), ("ir_topic", "ir/{name}"), ("bumper_topic", "bumper/{k}"),
                            ("sonar_frame", "sonar_{k"), ("ir_frame", 3)):
            with self.assertRaisesRegex(ValueError, "~" + name):
                PlannerParameters(lambda n, default, name=name, value=value: value if n == name else default)


if __name__ == "__main__":
    unittest.main()
