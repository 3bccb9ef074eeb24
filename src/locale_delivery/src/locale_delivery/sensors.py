"""What the planner knows of its sensors: the latest odometry, sonar, IR and bumper readings, and where the
transducers sit on the base. The state is plain Python (fed by `on_*` from messages, so it can be filled in a
test without a master); `subscribe` and `read_mounts` connect it to ROS."""

import math
import threading
from collections import deque

from locale_delivery.geometry import wrap, yaw_of

# A binary IR detection counts from this many readings running (0.1 s apart): a false detection is one
# reading in 500, furniture stays in a beam for many.
IR_READINGS_RUNNING = 2


class Sensors:
    """The latest readings. `clock()` gives the time (s) IR readings are stamped with on arrival."""

    def __init__(self, sonar_count, ir_count, clock):
        self.lock = threading.Lock()
        self.clock = clock
        self.sonar_count = sonar_count
        self.ir_count = ir_count  # evenly round the base, counter-clockwise from ahead
        self.pose = None
        self.sonar = {}   # index -> (range from the transducer, stamp)
        self.recent = {}  # index -> the last few ranges: half the echoes can come back long (multipath)
        self.ir = {}      # index -> how many readings running have detected something (0: the last did not)
        self.ir_reach = {}  # index -> (min_range, max_range) of its last reading
        self.ir_mounts = {}  # IR index -> (x, y, yaw) in the base frame
        self.ir_queue = deque(maxlen=400)  # (time, index, detected, min_range, max_range), for ir_readings()
        self.contact = {}
        self.mounts = {}  # sonar index -> (x, y, yaw) in the base frame
        self.odom_arrival = None  # clock() at the last odometry message
        self.sonar_arrival = {}   # index -> clock() at its last usable range

    # ---- inputs ---------------------------------------------------------------------------------------------
    def on_odom(self, msg):
        yaw = yaw_of(msg.pose.pose.orientation)
        with self.lock:
            self.pose = (msg.pose.pose.position.x, msg.pose.pose.position.y, yaw)
            self.odom_arrival = self.clock()

    def on_sonar(self, msg, k):
        """False for a NaN range (ignored)."""
        if math.isnan(msg.range):
            return False
        with self.lock:
            self.sonar[k] = (msg.range, msg.header.stamp)
            self.sonar_arrival[k] = self.clock()
            self.recent.setdefault(k, deque(maxlen=3)).append(msg.range)
        return True

    def on_ir(self, msg, k):
        with self.lock:
            detected = msg.range == -math.inf or (math.isfinite(msg.range) and msg.range <= msg.max_range)
            self.ir[k] = self.ir.get(k, 0) + 1 if detected else 0
            self.ir_reach[k] = (msg.min_range, msg.max_range)
            self.ir_queue.append((self.clock(), k, detected, msg.min_range, msg.max_range))

    def on_bumper(self, msg, name):
        with self.lock:
            self.contact[name] = msg.contact

    def forget_arrivals(self):
        """After ROS time went back: every arrival time lies ahead of the clock, so none says how fresh."""
        with self.lock:
            self.odom_arrival = None
            self.sonar_arrival.clear()
            self.ir_queue.clear()

    def health(self, max_age=1.0):
        """(odometry's age in s or None if never, sonars heard within max_age s): what the planner drives on."""
        now = self.clock()
        with self.lock:
            odom_age = None if self.odom_arrival is None else now - self.odom_arrival
            heard = sum(1 for t in self.sonar_arrival.values() if now - t <= max_age)
        return odom_age, heard

    # ---- sonar ----------------------------------------------------------------------------------------------
    def centre_distance(self, k):
        """Range of sonar k from the robot's centre (inf without an echo), and its stamp."""
        with self.lock:
            r, stamp = self.sonar.get(k, (math.inf, None))
        x, y, _ = self.mounts[k]
        return r + math.hypot(x, y), stamp

    def near(self, k):
        """The nearest of sonar k's last few echoes, from the robot's centre: for obstacles, where a long
        (multipath) echo must not hide something close."""
        with self.lock:
            r = min(self.recent.get(k, (math.inf,)))
        x, y, _ = self.mounts[k]
        return r + math.hypot(x, y)

    def front_clearance(self, ahead=1):
        """The nearest recent echo among the front sonar and its `ahead` neighbours each way, from the centre."""
        n = len(self.mounts)
        return min(self.near(k % n) for k in range(-ahead, ahead + 1))

    def side_clearance(self, first, last):
        """The nearest recent echo of sonars first..last (indices, counter-clockwise, may wrap), from the centre."""
        n = len(self.mounts)
        return min(self.near(k % n) for k in range(first, last + 1))

    def side_sonars(self):
        """The sonars square to the left and to the right of ahead."""
        n = len(self.mounts)
        return n // 4, 3 * n // 4

    def jamb_beams(self):
        """The sonars 30 and 45 degrees left of ahead, and right: those that hear a doorway's jambs' edges
        from 0.3 to 1.7 m in front of it."""
        n = len(self.mounts)
        return (n // 12, n // 8), (n - n // 12, n - n // 8)

    def beams_towards(self, bearing):
        """The sonars whose beams (30 degrees wide) hold `bearing` (rad, counter-clockwise from ahead) within
        15 degrees of their axis: for a jamb's edge, the nearest echo among them is the jamb (the door's wall
        beyond it is farther) though the robot be 10 degrees off the heading it believes; beams farther out
        reach a room's side walls beside the door."""
        return tuple(k for k, (_, _, yaw) in self.mounts.items() if abs(wrap(yaw - bearing)) < math.radians(15))

    # ---- IR -------------------------------------------------------------------------------------------------
    def _ir_detects(self, k):
        return self.ir.get(k % self.ir_count, 0) >= IR_READINGS_RUNNING

    def ir_front(self):
        """The IR detector ahead sees something."""
        with self.lock:
            return self._ir_detects(0)

    def ir_diagonal(self):
        """An IR detector 45 degrees left or right of ahead sees something the sonar there does not hear."""
        return self.ir_side(1)[0] or self.ir_side(-1)[0]

    def ir_side(self, side):
        """What the IR detectors 45 and 90 degrees to the left (side 1) or right (-1) see, as two booleans;
        for the one at 45 degrees only what is below the sonar plane (furniture, not a wall)."""
        n = self.ir_count
        diagonal = side * n // 8 % n
        with self.lock:
            seen = self._ir_detects(diagonal), self._ir_detects(side * n // 4)
        return seen[0] and self._below_sonar(diagonal), seen[1]

    def ir_raw(self):
        """Per IR detector, whether its last reading detected something."""
        with self.lock:
            return {k: n > 0 for k, n in self.ir.items()}

    def _below_sonar(self, k):
        # What IR k sees is below the sonar plane when the sonar of its bearing hears nothing within the IR's
        # reach plus 0.1 m: a wall or cabinet beside the way is heard by both, a table edge by the IR alone.
        if k not in self.ir_mounts or k not in self.ir_reach:
            return True  # no geometry: every detection counts
        x, y, bearing = self.ir_mounts[k]
        n = len(self.mounts)
        sonar = int(round(bearing / (2 * math.pi) * n)) % n
        return self.near(sonar) > math.hypot(x, y) + self.ir_reach[k][1] + 0.1

    def ir_readings(self, max_age=0.15):
        """The IR readings since the last call, no older than max_age s (older ones were taken while the
        robot turned, elsewhere): (bearing, near, far, detected, below_sonar) each, with the detector's reach
        from the robot's centre; below_sonar: the sonar of that bearing has no echo within its reach plus
        0.1 m (furniture below the sonar plane, not a wall)."""
        with self.lock:
            readings, self.ir_queue = list(self.ir_queue), deque(maxlen=self.ir_queue.maxlen)
        now = self.clock()
        out = []
        for stamp, k, detected, low, high in readings:
            if now - stamp > max_age or k not in self.ir_mounts:
                continue
            x, y, bearing = self.ir_mounts[k]
            ring = math.hypot(x, y)
            out.append((bearing, ring + low, ring + high, detected, self._below_sonar(k)))
        return out

    # ---- bumpers --------------------------------------------------------------------------------------------
    def bumped(self):
        """The bumpers in contact, comma-separated ("" when none)."""
        with self.lock:
            return ", ".join(sorted(name for name, pressed in self.contact.items() if pressed))


def subscribe(sensors, p, warn):
    """The sensors' topics, named by the parameters' patterns (relative names resolve in the node's
    namespace): odom_topic, sonar_topic, ir_topic and bumper_topic for each transducer and bumper."""
    import rospy
    from locale_msgs.msg import BumperState
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import Range

    def on_sonar(msg, k):
        if not sensors.on_sonar(msg, k):
            warn("%s: NaN range ignored" % p.sonar_topic.format(k=k))

    subscribers = [rospy.Subscriber(p.sonar_topic.format(k=k), Range, on_sonar, k, queue_size=5)
                   for k in range(sensors.sonar_count)]
    subscribers += [rospy.Subscriber(p.ir_topic.format(k=k), Range, sensors.on_ir, k, queue_size=5)
                    for k in range(sensors.ir_count)]
    subscribers += [rospy.Subscriber(p.bumper_topic.format(name=name), BumperState, sensors.on_bumper, name,
                                     queue_size=5)
                    for name in p.bumpers]
    subscribers.append(rospy.Subscriber(p.odom_topic, Odometry, sensors.on_odom, queue_size=5))
    return subscribers


def read_mounts(sensors, base_frame, sonar_frame="sonar_{k}", ir_frame="ir_{k}"):
    """The sonar and IR mounts (x, y, yaw in the base frame) from tf: frames sonar_<k> and ir_<k>.
    Raises RuntimeError naming the frame that has no transform within 30 s."""
    import rospy
    import tf2_ros

    buffer = tf2_ros.Buffer()
    tf2_ros.TransformListener(buffer)
    for prefix, pattern, n, mounts in (("sonar", sonar_frame, sensors.sonar_count, sensors.mounts),
                                       ("ir", ir_frame, sensors.ir_count, sensors.ir_mounts)):
        for k in range(n):
            frame = pattern.format(k=k)
            try:
                t = buffer.lookup_transform(base_frame, frame, rospy.Time(0), rospy.Duration(30.0)).transform
            except tf2_ros.TransformException as e:
                raise RuntimeError("no transform %s -> %s for the %s mounts: %s" % (base_frame, frame, prefix, e))
            mounts[k] = (t.translation.x, t.translation.y, yaw_of(t.rotation))
