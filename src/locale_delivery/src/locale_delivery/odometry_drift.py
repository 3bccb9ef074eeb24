"""How odometry's heading drifts, learned from the walls' heading fixes (room.WallFix)."""

import math


class HeadingDrift:
    """Odometry's heading error grows with the distance driven (the wheels' radii are a little off: the
    simulated ROME's by 0.1 % each way, 0.23 degrees a metre) and with the angle turned (the wheel base:
    1 %, a degree a right angle). Each heading fix of a wall measures what built up since the last one;
    this fits the two rates to those fixes by least squares, held towards none by `prior` (a fix or two
    moves them only part of the way), and predicts the error of each motion, so that the door frame is
    turned as the robot goes between the walls (a loop that turns five times along 7 m with no wall beside
    it drifts a fifth of a metre off its route without it). The rates are kept from room to room (they
    belong to the robot); restart() begins a new stretch at a fresh door frame."""

    def __init__(self, prior=(4.0, 1.0), max_per_metre=math.radians(1.0), max_per_radian=0.05, samples=20):
        self.prior = prior  # ridge weights (m^2, rad^2): how much evidence moves a rate off zero
        self.max_per_metre, self.max_per_radian, self.keep = max_per_metre, max_per_radian, samples
        self.samples = []   # (distance, turned, the frame's turn measured over them)
        self.per_metre = self.per_radian = 0.0
        self.restart()

    def restart(self):
        """A new door frame (fixed on the jambs): what built up before no longer shows in it."""
        self.distance = self.turned = self.predicted = 0.0

    def moved(self, distance, turned):
        """The robot drove `distance` (m) and turned `turned` (rad, counter-clockwise) by odometry since
        the last call. Returns the turn (rad) to give the door frame for it now, about the robot."""
        self.distance += distance
        self.turned += turned
        turn = self.per_metre * distance + self.per_radian * turned
        self.predicted += turn
        return turn

    def fixed(self, turn):
        """A wall turned the door frame by `turn` (rad) beyond what moved() had given it since the last
        fix: a sample of the whole turn over the motion since, and the rates fitted again."""
        if self.distance > 0.5 or abs(self.turned) > 0.3:
            self.samples = (self.samples + [(self.distance, self.turned, self.predicted + turn)])[-self.keep:]
            self._fit()
        self.distance = self.turned = self.predicted = 0.0

    def _fit(self):
        # Normal equations of sum (f - a d - b t)^2 + prior_a a^2 + prior_b b^2.
        sdd = self.prior[0] + sum(d * d for d, _, _ in self.samples)
        stt = self.prior[1] + sum(t * t for _, t, _ in self.samples)
        sdt = sum(d * t for d, t, _ in self.samples)
        sdf = sum(d * f for d, _, f in self.samples)
        stf = sum(t * f for _, t, f in self.samples)
        det = sdd * stt - sdt * sdt
        a = (stt * sdf - sdt * stf) / det
        b = (sdd * stf - sdt * sdf) / det
        self.per_metre = max(-self.max_per_metre, min(self.max_per_metre, a))
        self.per_radian = max(-self.max_per_radian, min(self.max_per_radian, b))
