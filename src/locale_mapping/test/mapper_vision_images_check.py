#!/usr/bin/python3
"""rostest: the vision plugin rejects bad images with a reason and locates edges in good ones."""

import time
import unittest

import rospy
import rostest
import tf2_ros
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image

from locale_test_support import wait_until
from locale_test_support.camera_images import FOCAL, HEIGHT, WIDTH, stripes_image as image
from mapper_test_support import TestRobot, sensed_cells, transform


class MapperVisionImages(unittest.TestCase):
    def test_bad_images_rejected_good_ones_used(self):
        rospy.init_node("mapper_vision_images_check")
        robot = TestRobot()  # for the status subscription
        images = rospy.Publisher("/camera/left/image_raw", Image, queue_size=50)
        info = rospy.Publisher("/camera/left/camera_info", CameraInfo, queue_size=5, latch=True)
        odom = rospy.Publisher("/odom", Odometry, queue_size=50)
        tf = tf2_ros.TransformBroadcaster()
        static = tf2_ros.StaticTransformBroadcaster()
        # A left-looking camera: its optical frame under base_link (z axis to the robot's left).
        optical = transform("base_link", "camera_left_optical", 0.0, 0.2, 0.0)
        # Yaw 90 degrees, then the REP-103 optical rotation RPY(-90, 0, -90): z along +y of base_link.
        (optical.transform.rotation.x, optical.transform.rotation.y, optical.transform.rotation.z,
         optical.transform.rotation.w) = (-0.7071068, 0.0, 0.0, 0.7071068)
        static.sendTransform([optical])
        wait_until(lambda: images.get_num_connections() > 0, 20.0)

        def status():
            return robot.sensor_status("vision")

        # 1. No camera_info yet.
        images.publish(image(rospy.Time.now(), [100]))
        self.assertTrue(wait_until(lambda: status() is not None and status().rejected_bad_input == 1))
        cam = CameraInfo(width=WIDTH, height=HEIGHT)
        cam.K = [FOCAL, 0, WIDTH / 2, 0, FOCAL, HEIGHT / 2, 0, 0, 1]
        info.publish(cam)
        time.sleep(0.5)
        # 2. Wrong encoding; 3. wrong width; 4. no odometry yet.
        images.publish(image(rospy.Time.now(), [100], encoding="mono16"))
        images.publish(image(rospy.Time.now(), [100], width=200))
        images.publish(image(rospy.Time.now(), [100]))
        self.assertTrue(wait_until(lambda: status().rejected_bad_input == 4), "status: %s" % status())

        # Good images: the robot drives forward at 0.5 m/s and the camera looks left, so the camera moves
        # to its own right and still edges move left in the image: a stripe at 2 m, f v / 2 = 61.5 px/s.
        for k in range(30):
            now = rospy.Time.now()
            tf.sendTransform(transform("odom", "base_link", 0.5 * 0.1 * k, 0.0, 0.0))
            o = Odometry()
            o.header.stamp, o.header.frame_id = now, "odom"
            o.pose.pose.orientation.w = 1.0
            o.twist.twist.linear.x = 0.5
            odom.publish(o)
            time.sleep(0.02)
            images.publish(image(now, [230 - 6.15 * k, 140 - 6.15 * k]))
            time.sleep(0.08)
        self.assertTrue(wait_until(lambda: status().readings_used >= 2), "status: %s" % status())
        self.assertEqual(status().rejected_bad_input, 4, "good images are not rejected")
        self.assertTrue(wait_until(lambda: len(sensed_cells(robot.grids.get("vision"))) > 5))


if __name__ == "__main__":
    rostest.rosrun("locale_mapping", "mapper_vision_images", MapperVisionImages)
