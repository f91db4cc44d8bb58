#!/usr/bin/python3
"""Finish semantics: the wave has ended when the last domino is hit (or none for
end_quiet_time) and nothing moves faster than end_speed, not when every body sleeps; at
real_time_factor 0 the node then idles (no stepping, /clock stands still, the bag stops
growing) until a push or a restart."""
import os
import sys
import time
import unittest

import rospy
import rostest
from std_srvs.srv import Trigger

from common import NODE, Collector, restart


class TestFinish(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.c = Collector(full=True)

    def wait_finished(self, episode, timeout=60):
        return self.c.wait_state(lambda s: s.episode == episode and s.status == "finished", timeout)

    def test_1_ends_when_the_last_domino_is_hit_and_then_idles(self):
        s = self.wait_finished(1)
        self.assertIsNotNone(s, "the wave never finished")
        self.assertEqual(s.end_reason, "last_domino")
        self.assertEqual(s.front, 30)
        self.assertTrue(s.pushed)
        # the wave reaches domino 30 at 0.90 s; the rounded dominoes then lean on each other
        # at ~75 degrees and the leaning stack slides down flat until ~5.1 s (real motion,
        # faster than end_speed; domino_run t_end=auto gives 5.08 s); a domino lying flat
        # then creeps at ~1e-3 m/s, which used to keep "finished" away until 28.7 s
        self.assertLess(s.end_time, 8.0)
        self.assertGreater(s.end_time, 0.9)
        self.assertAlmostEqual(s.sim_time, s.end_time, places=6)
        # idle: /clock and wave_state stand still, and the bag stops growing
        time.sleep(0.5)
        n_clock, last = len(self.c.clock), self.c.clock[-1]
        bag = rospy.get_param(NODE + "/bag")
        size = os.path.getsize(bag)
        time.sleep(2.0)
        self.assertEqual(len(self.c.clock), n_clock, "the clock kept advancing after the wave ended")
        self.assertEqual(self.c.clock[-1], last)
        self.assertEqual(self.c.last_state().sim_time, s.sim_time)
        self.assertLessEqual(os.path.getsize(bag) - size, 64 * 1024, "the bag kept growing")

    def test_2_a_push_sets_it_off_again(self):
        s0 = self.wait_finished(1)
        self.assertIsNotNone(s0)
        before = self.c.state_count()
        res = rospy.ServiceProxy(NODE + "/push", Trigger)()
        self.assertTrue(res.success, res.message)
        # (every state since the push: at real_time_factor 0 the running part lasts ~0.2 s
        # of simulated time, a few ms of wall time, and may be over before the next poll)
        s = self.c.wait_state(lambda s: s.sim_time > s0.sim_time and s.status == "running", 20,
                              since=before)
        self.assertIsNotNone(s, "no running state after the push")
        self.assertEqual(s.end_reason, "running")
        # the fallen row cannot fall again; once nothing moves the episode (whose last domino
        # has been hit) has ended again
        s = self.c.wait_state(lambda s: s.status == "finished" and s.sim_time > s0.sim_time, 30)
        self.assertIsNotNone(s)
        self.assertEqual(s.end_reason, "last_domino")
        self.assertGreater(s.end_time, s0.end_time)

    def test_3_a_restart_runs_to_its_own_end(self):
        ep = self.c.last_state().episode
        res = restart(spacing_ratio=1.8, squareness=[7.0], count=20)
        self.assertTrue(res.success, res.message)
        s = self.wait_finished(ep + 1)
        self.assertIsNotNone(s)
        self.assertEqual(s.end_reason, "last_domino")
        self.assertEqual(s.front, 20)
        self.assertTrue(all(b > a for a, b in zip(self.c.clock, self.c.clock[1:])))


if __name__ == "__main__":
    rospy.init_node("test_finish")
    rostest.rosrun("domino_sim", "test_finish", TestFinish, sys.argv)
