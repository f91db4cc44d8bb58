#!/usr/bin/python3
"""Bad launch parameters are reported by name and range, and the node runs with defaults;
a retired parameter (pair_window) is a warning."""
import sys
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

from common import NODE, Collector


class TestBadParams(unittest.TestCase):
    def test_reported_and_defaults_used(self):
        c = Collector()
        s = c.wait_state(lambda s: s.sim_time > 0.05, timeout=30)
        self.assertIsNotNone(s, "the node must run")
        self.assertAlmostEqual(s.spacing_ratio, 1.8, msg="a refused spacing keeps the default")
        self.assertEqual(list(s.squareness), [7.0, 7.0, 7.0])
        # the start-up errors are logged and kept in the node's diagnostics
        msg = rospy.wait_for_message("/diagnostics", DiagnosticArray, timeout=20)
        status = [st for st in msg.status if "domino_sim" in st.name][0]
        self.assertEqual(status.level, DiagnosticStatus.WARN)
        errors = " | ".join(kv.value for kv in status.values if kv.key.startswith("parameter error"))
        for part in ("spacing_ratio", "(0, 10]", "squareness", "[2, 40]"):
            self.assertIn(part, errors)
        self.assertNotIn("pair_window", errors, "a retired key is not an error")
        warnings = " | ".join(kv.value for kv in status.values if kv.key.startswith("parameter warning"))
        self.assertIn("pair_window is no longer needed: the broad phase finds every pair of dominoes "
                      "whose bounding boxes overlap; ignored", warnings)


if __name__ == "__main__":
    rospy.init_node("test_bad_params")
    rostest.rosrun("domino_sim", "test_bad_params", TestBadParams, sys.argv)
