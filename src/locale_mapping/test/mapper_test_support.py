"""What the mapper rostests share: the test robot's tf, reading builders and grid cells."""

import math

import rospy
import tf2_ros
from locale_msgs.msg import BumperState, MapperStatus
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import Range

from locale_test_support import wait_until
from locale_test_support.transforms import planar_transform as transform  # noqa: F401 (the tests import it from here)

MAPPER = "/himm_mapper"
GRID_WIDTH = 100


def occupancy(certainty):
    """The documented mapping: CV 0 -> -1, CV 1..15 -> round((CV - 1) * 100 / 14)."""
    return -1 if certainty == 0 else int(math.floor((certainty - 1) * 100.0 / 14.0 + 0.5))


class TestRobot:
    """The robot of config/mapper_test.yaml, standing still at (0.1, 0.1) in odom (cell 50, 50).

    sonar_0: 0.4 m ahead, facing +x   -> transducer at (0.5, 0.1), cell (52, 50)
    sonar_1: 0.4 m left, facing +y    -> transducer at (0.1, 0.5), cell (50, 52)
    ir_0:    0.4 m behind, facing -x  -> detector at (-0.3, 0.1)
    bumper_front: 0.32 m right (-y)   -> contact point (0.1, -0.22), cell (50, 48)
    """

    def __init__(self):
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.pubs = {
            "sonar_0": rospy.Publisher("/sonar/0", Range, queue_size=100),
            "sonar_1": rospy.Publisher("/sonar/1", Range, queue_size=100),
            "ir_0": rospy.Publisher("/ir/0", Range, queue_size=100),
            "bumper_front": rospy.Publisher("/bumper/front", BumperState, queue_size=100),
        }
        self.grids = {}
        self.status = None
        for name in ("sonar", "infrared", "bumper", "vision"):
            rospy.Subscriber("%s/%s/grid" % (MAPPER, name), OccupancyGrid, self._on_grid, name)
        rospy.Subscriber(MAPPER + "/status", MapperStatus, self._on_status)

    def _on_grid(self, msg, name):
        self.grids[name] = msg

    def _on_status(self, msg):
        self.status = msg

    def publish_tf(self):
        self.static_tf.sendTransform([
            transform("odom", "base_link", 0.1, 0.1, 0.0),
            transform("base_link", "sonar_0", 0.4, 0.0, 0.0),
            transform("base_link", "sonar_1", 0.0, 0.4, math.pi / 2),
            transform("base_link", "ir_0", -0.4, 0.0, math.pi),
            transform("base_link", "bumper_front", 0.0, -0.32, -math.pi / 2),
        ])

    def wait_for_mapper(self, timeout=30.0):
        return wait_until(lambda: all(p.get_num_connections() > 0 for p in self.pubs.values()) and
                          self.status is not None, timeout)

    def sonar(self, index, value, frame=None, stamp=None, min_range=0.15, max_range=10.0):
        msg = Range(radiation_type=Range.ULTRASOUND, field_of_view=math.radians(30), min_range=min_range,
                    max_range=max_range, range=value)
        msg.header.frame_id = frame if frame is not None else "sonar_%d" % index
        msg.header.stamp = stamp if stamp is not None else rospy.Time.now()
        self.pubs["sonar_%d" % index].publish(msg)

    def infrared(self, value, min_range=0.05, max_range=0.45):
        msg = Range(radiation_type=Range.INFRARED, field_of_view=math.radians(5), min_range=min_range,
                    max_range=max_range, range=value)
        msg.header.frame_id, msg.header.stamp = "ir_0", rospy.Time.now()
        self.pubs["ir_0"].publish(msg)

    def bumper(self, contact):
        msg = BumperState(contact=contact)
        msg.header.frame_id, msg.header.stamp = "bumper_front", rospy.Time.now()
        self.pubs["bumper_front"].publish(msg)

    def sensor_status(self, name):
        if self.status is None:
            return None
        return next((s for s in self.status.sensors if s.name == name), None)


def cell(grid, x, y):
    return grid.data[y * grid.info.width + x]


def sensed_cells(grid):
    """{(x, y): occupancy} of the cells ever sensed; {} for a grid not received yet (None)."""
    if grid is None:
        return {}
    return {(i % grid.info.width, i // grid.info.width): v for i, v in enumerate(grid.data) if v >= 0}
