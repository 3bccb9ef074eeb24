"""Planar tf for the tests: a robot's, a sensor's or a frame's pose as a TransformStamped."""

import math


def planar_transform(parent, child, x, y, yaw=0.0, stamp=None):
    """parent -> child at (x, y) turned by yaw (rad) about z; stamped now unless `stamp` is given."""
    import rospy
    from geometry_msgs.msg import TransformStamped

    t = TransformStamped()
    t.header.stamp = rospy.Time.now() if stamp is None else stamp
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return t
