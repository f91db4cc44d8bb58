#!/usr/bin/python3
"""Layouts in the node: frames in layout order, markers of each domino's own size, pushing any
domino (service and rviz's /clicked_point), and switching layouts through the restart service
(a file or YAML text), with bad layouts refused naming the element."""
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PointStamped
from visualization_msgs.msg import Marker

from domino_sim.srv import PushDomino

from common import NODE, Collector, restart


def push(domino, direction="", omega=0.0):
    return rospy.ServiceProxy(NODE + "/push_domino", PushDomino)(domino=domino, direction=direction, omega=omega)


def lookup(buf, frame, timeout=10.0):
    """The latest transform world -> frame, waiting on the wall clock (the simulated clock
    stands still while the node idles, so a rospy.Duration timeout would never pass)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            return buf.lookup_transform("world", frame, rospy.Time(0)).transform.translation
        except Exception:
            time.sleep(0.05)
    raise AssertionError("no transform world -> " + frame)


class TestLayout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.c = Collector(full=True)
        rospy.wait_for_service(NODE + "/push_domino", timeout=30)
        cls.c.wait_state(lambda s: s.count > 0, timeout=30)

    def test_1_frames_and_markers_follow_the_layout(self):
        s = self.c.last_state()
        self.assertEqual(s.count, 76)
        self.assertFalse(s.pushed)
        self.assertLess(lookup(self.c.tf, "domino_76").y, -0.01)  # the last branch curves right
        # the grown fork domino (2.07 x) is drawn bigger than domino 1
        end = time.monotonic() + 10
        sizes = {}
        while time.monotonic() < end and not (1 in sizes and 10 in sizes):
            for a in list(self.c.markers):
                for m in a.markers:
                    if m.ns == "dominoes" and m.type == Marker.TRIANGLE_LIST and m.points:
                        sizes[m.id] = max(p.z for p in m.points)
            time.sleep(0.1)
        self.assertIn(1, sizes)
        self.assertIn(10, sizes)
        self.assertAlmostEqual(sizes[10] / sizes[1], 1.2 ** 4, delta=0.02)

    def test_2_push_any_domino(self):
        for kw, parts in [(dict(domino=0), ["domino", "[1, 76]"]), (dict(domino=77), ["domino", "77", "[1, 76]"]),
                          (dict(domino=3, direction="up"), ["direction", "up"]),
                          (dict(domino=3, omega=-1.0), ["omega", "[0, 200]"])]:
            res = push(**kw)
            self.assertFalse(res.success, kw)
            for p in parts:
                self.assertIn(p, res.message, kw)
        # domino 36 is the first of the middle branch: pushing it fires that branch only
        n0 = len(self.c.events)
        res = push(36)
        self.assertTrue(res.success, res.message)
        s = self.c.wait_state(lambda s: s.status == "finished", 60)
        self.assertIsNotNone(s)
        hit = {(e.body_a, e.body_b) for e in self.c.events[n0:] if e.kind == e.BEGIN and e.body_a > 0}
        self.assertIn((50, 51), hit)
        self.assertNotIn((1, 2), hit)
        self.assertNotIn((11, 12), hit)

    def test_3_clicked_point_pushes_the_nearest_domino(self):
        ep = self.c.last_state().episode
        self.assertTrue(restart(layout=rospy.get_param(NODE + "/layout")).success)
        self.c.wait_state(lambda s: s.episode == ep + 1, 10)
        n0 = len(self.c.events)
        p = lookup(self.c.tf, "domino_1")
        pub = rospy.Publisher("/clicked_point", PointStamped, queue_size=1, latch=True)
        msg = PointStamped()
        msg.header.frame_id = "world"
        msg.point.x, msg.point.y = p.x + 0.003, p.y - 0.002
        time.sleep(0.5)
        pub.publish(msg)
        s = self.c.wait_state(lambda s: s.episode == ep + 1 and s.status == "finished", 60)
        self.assertIsNotNone(s, "the click set nothing off")
        self.assertTrue(s.pushed)
        hit = {(e.body_a, e.body_b) for e in self.c.events[n0:] if e.kind == e.BEGIN and e.body_a > 0}
        self.assertIn((1, 2), hit)
        self.assertIn((75, 76), hit)  # the right branch to its end

    def test_4_restart_switches_layouts_from_text_and_refuses_bad_ones(self):
        ep = self.c.last_state().episode
        res = restart(layout="path:\n  - straight: {count: 5}\n  - arc: {radius: 0.2, angle: 45}\n")
        self.assertTrue(res.success, res.message)
        s = self.c.wait_state(lambda s: s.episode == ep + 1, 10)
        self.assertIsNotNone(s)
        self.assertGreater(s.count, 5)
        for layout, parts in [("path:\n  - straight: {count: 5, colour: red}\n", ["path[0].straight", "colour"]),
                              ("/no/such/file.yaml", ["layout", "cannot read"])]:
            res = restart(layout=layout)
            self.assertFalse(res.success)
            for p in parts:
                self.assertIn(p, res.message)
            time.sleep(0.2)
            self.assertEqual(self.c.last_state().episode, ep + 1)
        # back to the straight row
        res = restart(count=12, params=["layout="])
        self.assertTrue(res.success, res.message)
        s = self.c.wait_state(lambda s: s.episode == ep + 2, 10)
        self.assertEqual(s.count, 12)


if __name__ == "__main__":
    rospy.init_node("test_layout")
    rostest.rosrun("domino_sim", "test_layout", TestLayout, sys.argv)
