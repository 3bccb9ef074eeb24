#!/usr/bin/python3
"""rostest: the same drive as a bag (tf, tf_static, LaserScan), a CARMEN log (ODOM, FLASER) and an MRPT
rawlog: `rosbag play --clock` into himm_mapper's LaserPlugin (the live path), bag_to_maps (the bag
offline, also with the odometry as nav_msgs/Odometry instead of tf) and log_to_maps (the logs offline)
give the same laser map, file for file, with the same range limit and no-return rule (the mapper's
configuration, log_to_maps' options). Two drives: a box-shaped room with an open doorway written here
(beams through it have no return: +Inf in the bag, 81.91 in the log), and a run of EB 312's exploration
driven in our simulator (sim_drive_logs: drifting odometry, a laser ray-cast in the building), whose bag
is made from its CARMEN log. A camera drive as a bag, its images raw and compressed (PNG, as image_transport's
compressed plugin records them), live and offline: one vision map."""

import math
import os
import shutil
import subprocess
import tempfile
import unittest

import rosbag
import rospy
import rostest
from locale_msgs.msg import MapperStatus
from locale_msgs.srv import SaveLocaleMaps
from nav_msgs.msg import Odometry
from std_srvs.srv import Trigger
from sensor_msgs.msg import CameraInfo, CompressedImage, LaserScan
from tf2_msgs.msg import TFMessage

from locale_test_support import tool, wait_until
from locale_test_support.transforms import planar_transform
from locale_test_support.camera_images import FOCAL, HEIGHT, WIDTH, stripes_image

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
ROOM = (-1.5, -1.5, 2.5, 1.5)  # the walls: x0, y0, x1, y1 (m, in odom)
DOORWAY = (-0.4, 0.4)  # an opening in the x1 wall: y from, to
POSES = [(0.0, 0.0, 0.0), (0.4, 0.1, 0.2), (0.8, -0.2, -0.3), (1.1, 0.3, 0.6), (0.5, 0.5, 2.4)]
MOUNT = 0.25  # the laser, ahead of the robot's centre
BEAMS = 181
MAX_RANGE = 8.0
NO_RETURN = 81.91  # how the log writes a beam with no return
# As in config/mapper_bag_test.yaml's laser: echoes beyond 3 m only clear to 3 m, no-returns clear 1 m.
LIMITS = ["--range-limit", "3", "--no-return-clear", "1"]


def box_range(x, y, heading):
    """The distance from (x, y) along `heading` to the room's walls; +Inf out through the doorway."""
    dx, dy = math.cos(heading), math.sin(heading)
    best = math.inf
    for wall, d, origin in ((ROOM[0], dx, x), (ROOM[2], dx, x), (ROOM[1], dy, y), (ROOM[3], dy, y)):
        if abs(d) > 1e-12:
            t = (wall - origin) / d
            if t > 0 and t < best:
                best = t
    if abs(dx) > 1e-12 and abs(x + best * dx - ROOM[2]) < 1e-9 and DOORWAY[0] < y + best * dy < DOORWAY[1]:
        return math.inf
    return best


def transform(stamp, parent, child, pose):
    return planar_transform(parent, child, *pose, stamp=stamp)


def drive():
    """Per pose: its time, the robot's pose, the laser's pose and the scan's ranges (float32 values)."""
    import numpy as np
    out = []
    for k, (x, y, th) in enumerate(POSES):
        lx, ly = x + MOUNT * math.cos(th), y + MOUNT * math.sin(th)
        ranges = [float(np.float32(box_range(lx, ly, th - math.pi / 2 + i * math.pi / (BEAMS - 1))))
                  for i in range(BEAMS)]
        out.append((10.0 + k, (x, y, th), (lx, ly, th), ranges))
    return out


def png(image):
    """A mono8 sensor_msgs/Image as image_transport's compressed plugin publishes it in PNG."""
    import cv2
    import numpy as np
    pixels = np.frombuffer(image.data, dtype=np.uint8).reshape(image.height, image.width)
    ok, data = cv2.imencode(".png", pixels)
    assert ok
    msg = CompressedImage(format="mono8; png compressed ", data=data.tobytes())
    msg.header = image.header
    return msg


class ImportBagMatchesLogs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("import_bag_matches_log_check")
        cls.tmp = tempfile.mkdtemp(prefix="import_bag_")
        cls.status = {}
        for mapper in ("himm_mapper", "himm_mapper_compressed"):
            rospy.Subscriber("/%s/status" % mapper, MapperStatus,
                             lambda m, mapper=mapper: cls.status.__setitem__(mapper, m))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def write_bag(self, path, scans, beams=BEAMS, stand=True, odometry=False):
        """odometry: the robot's pose as nav_msgs/Odometry on /odom instead of tf (a bag recorded without it)."""
        def pose_at(stamp, robot):
            if not odometry:
                bag.write("/tf", TFMessage([transform(stamp, "odom", "base_link", robot)]), stamp)
                return
            t = transform(stamp, "odom", "base_link", robot)
            odom = Odometry(child_frame_id="base_link")
            odom.header = t.header
            odom.pose.pose.position.x, odom.pose.pose.position.y = robot[0], robot[1]
            odom.pose.pose.orientation = t.transform.rotation
            bag.write("/odom", odom, stamp)

        with rosbag.Bag(path, "w") as bag:
            start = rospy.Time.from_sec(scans[0][0] - 1.0)
            bag.write("/tf_static", TFMessage([transform(start, "base_link", "laser", (MOUNT, 0.0, 0.0))]), start)
            for t, robot, _, ranges in scans:
                for dt in (-0.1, 0.0, 0.1) if stand else (0.0,):  # the box drive stands at each pose a moment
                    pose_at(rospy.Time.from_sec(t + dt), robot)
                stamp = rospy.Time.from_sec(t)
                scan = LaserScan(angle_min=-math.pi / 2, angle_max=math.pi / 2, angle_increment=math.pi / (beams - 1),
                                 range_min=0.05, range_max=MAX_RANGE, ranges=ranges)
                scan.header.stamp, scan.header.frame_id = stamp, "laser"
                bag.write("/scan", scan, stamp)
            end = rospy.Time.from_sec(scans[-1][0] + 1.0)  # a last pose, so that the clock runs past the last scan
            pose_at(end, scans[-1][1])

    def write_carmen(self, path, scans):
        with open(path, "w") as f:
            f.write("# CARMEN Logfile\nPARAM robot_frontlaser_offset %r\n" % MOUNT)
            for t, robot, laser, ranges in scans:
                f.write("ODOM %r %r %r 0 0 0 %r host %r\n" % (robot + (t, t)))
                f.write("FLASER %d %s %r %r %r %r %r %r %r host %r\n" % (
                    (BEAMS, " ".join("%.9g" % (r if math.isfinite(r) else NO_RETURN) for r in ranges)) +
                    laser + robot + (t, t)))

    def play_and_save(self, bag, name, readings, sensor="laser", rate=4, mapper="himm_mapper"):
        """The bag played into a cleared mapper; the saved map's bytes (of `sensor`)."""
        self.assertTrue(wait_until(lambda: mapper in self.status, 30.0, period=0.1), "no status of " + mapper)
        rospy.ServiceProxy("/%s/reset" % mapper, Trigger)()
        # -d 1: a second after advertising each topic, for the mapper to connect; else the bag's one
        # /tf_static message can go out before it listens (1 run in 10: every reading "unknown frame").
        play = subprocess.run(["rosbag", "play", "--clock", "-q", "-d", "1", "-r", str(rate), bag],
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(play.returncode, 0, play.stderr)
        status = lambda: next((s for s in self.status[mapper].sensors if s.name == sensor), None)
        wait_until(lambda: status() is not None and status().readings_used >= readings, 10.0, period=0.1)
        self.assertEqual(status().readings_used, readings, "status %s" % status())
        saved = rospy.ServiceProxy("/%s/save_locale_maps" % mapper, SaveLocaleMaps)(name=name)
        self.assertTrue(saved.success, saved.message)
        with open(next(p for p in saved.files if p.endswith("%s_%s.pgm" % (name, sensor))), "rb") as f:
            return f.read()

    def offline(self, log, name, scans, limits=LIMITS):
        run = subprocess.run([tool("locale_import", "log_to_maps"), log, self.tmp, name, "--frame", "0,0,0"] + limits,
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        self.assertIn("inserted %d scans" % scans, run.stdout)
        with open(os.path.join(self.tmp, name + "_laser.pgm"), "rb") as f:
            return f.read()

    def offline_bag(self, bag, name, expect="", sensor="laser", config="mapper_bag_test.yaml"):
        """The bag through bag_to_maps with the live mapper's configuration file (no master)."""
        config = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "config", config)
        run = subprocess.run([tool("locale_mapping", "bag_to_maps"), bag, self.tmp, name, "--config", config],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        self.assertIn(expect, run.stdout)
        self.last_offline_output = run.stdout + run.stderr
        with open(os.path.join(self.tmp, "%s_%s.pgm" % (name, sensor)), "rb") as f:
            return f.read()

    def assert_same(self, live, replayed, what):
        self.assertGreater(sum(1 for v in live[-10000:] if v != 255), 200, "the map is nearly empty")
        differing = sum(1 for u, v in zip(live, replayed) if u != v)
        self.assertEqual(differing, 0, "%d of %d bytes differ between the bag's and the %s's maps" %
                         (differing, len(live), what))

    def test_1_a_box_room_as_a_bag_and_a_carmen_log(self):
        scans = drive()
        bag, log = os.path.join(self.tmp, "drive.bag"), os.path.join(self.tmp, "drive.clf")
        self.write_bag(bag, scans)
        self.write_carmen(log, scans)
        self.assertGreater(sum(1 for _, _, _, ranges in scans for r in ranges if math.isinf(r)), 10,
                           "no beam leaves through the doorway")
        live = self.play_and_save(bag, "bag_drive", BEAMS * len(scans))
        self.assert_same(live, self.offline(log, "log_drive", len(scans)), "CARMEN log")
        # The limits act: without them the doorway's beams clear 8 m and far walls get their hits.
        unlimited = self.offline(log, "log_drive_unlimited", len(scans), limits=[])
        self.assertGreater(sum(1 for u, v in zip(live, unlimited) if u != v), 50)
        self.assert_same(live, self.offline_bag(bag, "offline_bag_drive"), "bag read offline")
        # The same drive recorded with the odometry as nav_msgs/Odometry, not tf.
        odometry_bag = os.path.join(self.tmp, "drive_odometry.bag")
        self.write_bag(odometry_bag, scans, odometry=True)
        self.assert_same(live, self.offline_bag(odometry_bag, "offline_odometry_drive",
                                                "/odom: %d nav_msgs/Odometry messages" % (3 * len(scans) + 1)),
                         "bag with Odometry read offline")

    def test_2_a_simulated_drive_as_a_bag_a_carmen_log_and_a_rawlog(self):
        prefix = os.path.join(self.tmp, "eb312")
        run = subprocess.run([tool("locale_sim", "sim_drive_logs"), "--world",
                              os.path.join(ROOT, "maps", "eb_floor3.world.yaml"), "--robot",
                              os.path.join(ROOT, "src", "locale_sim", "config", "rome.yaml"), "--locale", "room_eb312",
                              "--seed", "5", "--out", prefix], capture_output=True, text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        # The bag from the CARMEN log's lines: ODOM as odom -> base_link, FLASER as the scan; its clock
        # 100 s on, after the first test's bag (the mapper's tf buffer would clear on a jump back).
        scans = []
        with open(prefix + ".clf") as f:
            for line in f:
                fields = line.split()
                if fields and fields[0] == "ODOM":
                    robot = tuple(float(v) for v in fields[1:4])
                elif fields and fields[0] == "FLASER":
                    n = int(fields[1])
                    scans.append((100.0 + float(fields[-3]), robot, None, [float(v) for v in fields[2:2 + n]]))
        self.assertGreater(len(scans), 100)
        bag = prefix + ".bag"
        self.write_bag(bag, scans, beams=len(scans[0][3]), stand=False)
        live = self.play_and_save(bag, "bag_eb312", len(scans[0][3]) * len(scans))
        self.assert_same(live, self.offline(prefix + ".clf", "clf_eb312", len(scans)), "CARMEN log")
        self.assert_same(live, self.offline(prefix + ".rawlog", "rawlog_eb312", len(scans)), "rawlog")
        self.assert_same(live, self.offline_bag(bag, "offline_bag_eb312"), "bag read offline")

    def write_camera_bag(self, path, t0, compressed=False, frames=150, speed=0.5):
        """A left-looking camera driven past stripes 2 m and 3 m away from time t0: images (raw, or PNG on
        <topic>/compressed) with their camera_info, nav_msgs/Odometry and tf; with compressed, one image that
        does not decode after the last frame."""
        info = CameraInfo(width=WIDTH, height=HEIGHT)
        info.K = [FOCAL, 0, WIDTH / 2, 0, FOCAL, HEIGHT / 2, 0, 0, 1]
        info.header.frame_id = "camera_left_optical"
        with rosbag.Bag(path, "w") as b:
            start = rospy.Time.from_sec(t0 - 1.0)
            # The optical frame's z axis along the robot's +y (REP-103 optical axes).
            optical = transform(start, "base_link", "camera_left_optical", (0.0, 0.2, 0.0))
            optical.transform.rotation.x, optical.transform.rotation.z = -0.7071068, 0.0
            optical.transform.rotation.w = 0.7071068
            b.write("/tf_static", TFMessage([optical]), start)
            for k in range(-10, frames + 10):  # odometry from a second before the first image
                stamp = rospy.Time.from_sec(t0 + 0.1 * k)
                robot = (speed * 0.1 * k, 0.0, 0.0)
                b.write("/tf", TFMessage([transform(stamp, "odom", "base_link", robot)]), stamp)
                odom = Odometry(child_frame_id="base_link")
                odom.header.stamp, odom.header.frame_id = stamp, "odom"
                odom.pose.pose.position.x, odom.pose.pose.orientation.w = robot[0], 1.0
                odom.twist.twist.linear.x = speed
                b.write("/odom", odom, stamp)
                if 0 <= k < frames:
                    # Edges move left in the image by f v / depth: 6.15 px a frame at 2 m, 4.1 at 3 m.
                    columns = ([c - 6.15 * k for c in range(250, 1200, 80)] +
                               [c - 4.1 * k for c in range(180, 800, 130)])
                    # Its camera_info just before it: the bag's order of messages stamped alike is not kept.
                    info.header.stamp = stamp
                    b.write("/camera/left/camera_info", info, stamp - rospy.Duration(0.001))
                    image = stripes_image(stamp, columns)
                    if compressed:
                        b.write("/camera/left/image_raw/compressed", png(image), stamp)
                    else:
                        b.write("/camera/left/image_raw", image, stamp)
                elif k == frames and compressed:
                    garbage = CompressedImage(format="mono8; png compressed ", data=b"not a png")
                    garbage.header.stamp, garbage.header.frame_id = stamp, "camera_left_optical"
                    b.write("/camera/left/image_raw/compressed", garbage, stamp)

    def test_3_a_camera_drive_as_a_bag(self):
        """The camera drive: rosbag play into the vision plugin and bag_to_maps, the same vision map; its
        images compressed, the same map again, live and offline."""
        bag = os.path.join(self.tmp, "camera.bag")
        self.write_camera_bag(bag, 2000.0)  # its clock after the other bags'
        offline = self.offline_bag(bag, "offline_camera", "vision: ", sensor="vision")
        tool_output = self.last_offline_output
        used = int(tool_output.split("vision: ")[1].split(" readings used")[0])
        self.assertGreater(used, 40, tool_output)
        # In real time: a frame the plugin's queue drops (a starved mapper) would shift every EPI window.
        live = self.play_and_save(bag, "bag_camera", used, sensor="vision", rate=1)
        self.assertGreater(sum(1 for v in live[-10000:] if v != 255), 20, "the vision map is nearly empty")
        differing = sum(1 for u, v in zip(live, offline) if u != v)
        self.assertEqual(differing, 0, "%d bytes differ between the live and the offline vision maps" % differing)

        # Compressed, 100 s later (the mappers' tf buffers would clear on a jump back): the map of the raw
        # images of that drive, offline and live.
        raw_later, compressed = os.path.join(self.tmp, "camera_later.bag"), os.path.join(self.tmp, "camera_png.bag")
        self.write_camera_bag(raw_later, 2100.0)
        self.write_camera_bag(compressed, 2100.0, compressed=True)
        offline_raw = self.offline_bag(raw_later, "offline_camera_later", "vision: ", sensor="vision")
        used = int(self.last_offline_output.split("vision: ")[1].split(" readings used")[0])
        offline_compressed = self.offline_bag(compressed, "offline_camera_png", "vision: %d readings used" % used,
                                              sensor="vision", config="mapper_bag_compressed_test.yaml")
        self.assertIn("does not decode", self.last_offline_output)
        differing = sum(1 for u, v in zip(offline_compressed, offline_raw) if u != v)
        self.assertEqual(differing, 0, "%d bytes differ between the compressed and the raw bag's offline vision "
                         "maps" % differing)
        live_compressed = self.play_and_save(compressed, "bag_camera_png", used, sensor="vision", rate=1,
                                             mapper="himm_mapper_compressed")
        differing = sum(1 for u, v in zip(live_compressed, offline_raw) if u != v)
        self.assertEqual(differing, 0, "%d bytes differ between the compressed bag's live vision map and the raw "
                         "bag's" % differing)
        vision = next(s for s in self.status["himm_mapper_compressed"].sensors if s.name == "vision")
        self.assertGreaterEqual(vision.rejected_bad_input, 1, "the image that does not decode is not counted")

if __name__ == "__main__":
    rostest.rosrun("locale_integration_tests", "import_bag_matches_log", ImportBagMatchesLogs)
