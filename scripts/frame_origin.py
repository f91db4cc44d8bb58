#!/usr/bin/python3
"""Publish one static transform, PARENT -> CHILD translated by (x, y, z) m (Debian's ROS has
no tf2_ros static_transform_publisher). wave.launch uses it to place a prefixed scene's own
world (left/world) in the common world frame, so that several scenes show in one rviz.

    python3 scripts/frame_origin.py X Y Z PARENT CHILD
"""
import sys

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped


def main():
    args = rospy.myargv()[1:]
    if len(args) != 5:
        print("usage: frame_origin.py X Y Z PARENT CHILD", file=sys.stderr)
        return 2
    try:
        x, y, z = (float(a) for a in args[:3])
    except ValueError:
        print("frame_origin.py: X Y Z must be numbers (m), got %s" % " ".join(args[:3]), file=sys.stderr)
        return 2
    rospy.init_node("frame_origin", anonymous=True)
    t = TransformStamped()
    t.header.stamp = rospy.Time(0)
    t.header.frame_id, t.child_frame_id = args[3], args[4]
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = x, y, z
    t.transform.rotation.w = 1.0
    br = tf2_ros.StaticTransformBroadcaster()
    br.sendTransform(t)
    rospy.spin()
    return 0


if __name__ == "__main__":
    sys.exit(main())
