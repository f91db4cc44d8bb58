#!/usr/bin/python3
"""Two namespaced nodes with different frame prefixes on one master: each publishes its own
prefixed TF frames (all reachable from the common world frame through its origin), its
markers in its own frames, its wave state under its namespace; only one /clock."""
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from domino_sim.msg import WaveState
from visualization_msgs.msg import MarkerArray

SCENES = {"left": ("left/", 5, -0.1), "right": ("right/", 7, 0.1)}


class TestTwoScenes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = tf2_ros.Buffer(cache_time=rospy.Duration(1000))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.markers = {ns: [] for ns in SCENES}
        for ns in SCENES:
            rospy.Subscriber("/%s/domino_sim/markers" % ns, MarkerArray, cls.markers[ns].append, queue_size=100)

    def test_wave_states_under_their_namespaces(self):
        for ns, (_, count, _) in SCENES.items():
            s = rospy.wait_for_message("/%s/domino_sim/wave_state" % ns, WaveState, timeout=30)
            self.assertEqual(s.count, count, ns)
            self.assertEqual(s.header.frame_id, SCENES[ns][0] + "world")

    def test_both_sets_of_frames(self):
        deadline = time.time() + 40
        missing = None
        while time.time() < deadline:
            missing = []
            for ns, (prefix, count, y) in SCENES.items():
                for i in range(1, count + 1):
                    f = "%sdomino_%d" % (prefix, i)
                    if not self.tf.can_transform("world", f, rospy.Time(0)):
                        missing.append(f)
            if not missing:
                break
            time.sleep(0.2)
        self.assertEqual(missing, [], "frames not reachable from world")
        frames = self.tf.all_frames_as_yaml()
        for ns, (prefix, count, y) in SCENES.items():
            # the origin places the scene's world; domino 1 stands at its y
            t = self.tf.lookup_transform("world", prefix + "domino_1", rospy.Time(0))
            self.assertAlmostEqual(t.transform.translation.y, y, delta=0.02, msg=ns)
            self.assertTrue(self.tf.can_transform(prefix + "world", prefix + "floor", rospy.Time(0)), ns)
            self.assertNotIn("%sdomino_%d:" % (prefix, count + 1), frames)
        # no unprefixed domino frame: the names of the default scene are not used
        self.assertNotIn("\ndomino_1:", "\n" + frames)

    def test_markers_in_their_own_frames(self):
        deadline = time.time() + 30
        while time.time() < deadline and not all(self.markers.values()):
            time.sleep(0.1)
        for ns, (prefix, count, _) in SCENES.items():
            self.assertTrue(self.markers[ns], "no markers from " + ns)
            frames = {m.header.frame_id for a in self.markers[ns] for m in a.markers}
            self.assertTrue(frames, ns)
            for f in frames:
                self.assertTrue(f.startswith(prefix), "%s: marker frame %r" % (ns, f))
            ids = {m.id for a in self.markers[ns] for m in a.markers if m.ns == "dominoes"}
            self.assertEqual(ids, set(range(1, count + 1)), ns)

    def test_one_clock(self):
        pubs = dict(rosgraph.Master("/test_two_scenes").getSystemState()[0])
        self.assertEqual(pubs.get("/clock"), ["/left/domino_sim"])


if __name__ == "__main__":
    rospy.init_node("test_two_scenes")
    rostest.rosrun("domino_sim", "test_two_scenes", TestTwoScenes, sys.argv)
