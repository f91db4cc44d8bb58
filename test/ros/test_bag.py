#!/usr/bin/python3
"""Recording: a bag written through ~record holds every contact event that wave_state
counted, the TF and the markers; an unwritable path is refused by name and the scene goes on;
an existing file is kept (refused, naming ~record_overwrite) unless record_overwrite is true."""
import hashlib
import os
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
from std_srvs.srv import SetBool, Trigger

from common import NODE, Collector, wait_connected


class TestBag(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.c = Collector()
        rospy.wait_for_service(NODE + "/record", timeout=30)
        cls.record = rospy.ServiceProxy(NODE + "/record", SetBool)
        cls.c.wait_state(lambda s: s.sim_time > 0.05, timeout=30)

    def test_1_unwritable_path_is_refused(self):
        rospy.set_param(NODE + "/bag", "/nonexistent-dir/x.bag")
        s0 = self.c.last_state()
        res = self.record(True)
        self.assertFalse(res.success)
        self.assertIn("/nonexistent-dir/x.bag", res.message)
        self.assertIn("bag", res.message)
        time.sleep(0.3)
        self.assertGreater(self.c.last_state().sim_time, s0.sim_time, "the scene must keep running")

    def test_2_bag_holds_every_counted_event(self):
        path = os.path.join(tempfile.mkdtemp(), "wave.bag")
        rospy.set_param(NODE + "/bag", path)
        res = self.record(True)
        self.assertTrue(res.success, res.message)
        # the row stands (auto_push false); push and record one whole wave
        self.assertTrue(rospy.ServiceProxy(NODE + "/push", Trigger)().success)
        final = self.c.wait_state(lambda s: s.status == "finished", timeout=60)
        self.assertIsNotNone(final)
        res = self.record(False)
        self.assertTrue(res.success, res.message)
        with rosbag.Bag(path) as bag:
            counts = bag.get_type_and_topic_info().topics
            self.assertIn("/tf", counts)
            self.assertIn("/tf_static", counts)
            self.assertIn("/domino_sim/markers", counts)
            states = [m for _, m, _ in bag.read_messages(topics=["/domino_sim/wave_state"])]
            events = [m for _, m, _ in bag.read_messages(topics=["/domino_sim/contact_events"])]
        last = states[-1]
        self.assertEqual(last.status, "finished")
        first = states[0]
        # every event counted between the first and the last recorded state is in the bag
        self.assertEqual(len(events), last.contact_events - first.contact_events)
        self.assertEqual(sorted({(e.body_a, e.body_b) for e in events if e.body_a > 0 and e.body_b == e.body_a + 1}),
                         [(i, i + 1) for i in range(1, last.count)])

    def test_3_existing_file_is_not_overwritten(self):
        path = os.path.join(tempfile.mkdtemp(), "precious.bag")
        with open(path, "wb") as f:
            f.write(b"an earlier run's bag\n" * 1000)
        digest = hashlib.sha256(open(path, "rb").read()).hexdigest()
        rospy.set_param(NODE + "/bag", path)
        rospy.set_param(NODE + "/record_overwrite", False)
        s0 = self.c.last_state()
        res = self.record(True)
        self.assertFalse(res.success, res.message)
        self.assertIn(path, res.message)
        self.assertIn("record_overwrite", res.message)
        self.assertIn("exists", res.message)
        time.sleep(0.3)
        self.assertGreater(self.c.last_state().sim_time, s0.sim_time, "the scene must keep running")
        self.assertEqual(hashlib.sha256(open(path, "rb").read()).hexdigest(), digest, "the file was changed")
        # asked for: replaced by a readable bag
        rospy.set_param(NODE + "/record_overwrite", True)
        res = self.record(True)
        self.assertTrue(res.success, res.message)
        time.sleep(0.5)
        res = self.record(False)
        self.assertTrue(res.success, res.message)
        with rosbag.Bag(path) as bag:
            self.assertGreater(bag.get_message_count(), 0)
        rospy.set_param(NODE + "/record_overwrite", False)


if __name__ == "__main__":
    rospy.init_node("test_bag")
    rostest.rosrun("domino_sim", "test_bag", TestBag, sys.argv)
