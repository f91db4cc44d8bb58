#!/usr/bin/python3
"""Faults: subscribers that are slow or vanish never slow the step loop; 1,000 rapid restarts
with a recorder and two subscribers attached keep the node's memory flat and time monotonic."""
import os
import subprocess
import sys
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from domino_sim.msg import ContactEvent
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from common import NODE, Collector, restart


def node_rss_mb():
    """Resident memory of the node (MB), from its pid as the master knows it."""
    uri = rosgraph.Master("/test_faults").lookupNode(NODE)
    pid = xmlrpc.client.ServerProxy(uri).getPid("/test_faults")[2]
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS")




class TestFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.c = Collector(full=True)
        rospy.wait_for_service(NODE + "/restart", timeout=30)
        cls.c.wait_state(lambda s: s.sim_time > 0.2, timeout=30)

    def test_1_slow_and_vanishing_subscribers_do_not_slow_the_steps(self):
        # a subscriber that takes 0.5 s per message, with a queue of one
        slow = lambda m: time.sleep(0.5)
        subs = [rospy.Subscriber(NODE + "/contact_events", ContactEvent, slow, queue_size=1),
                rospy.Subscriber("/tf", TFMessage, slow, queue_size=1),
                rospy.Subscriber(NODE + "/markers", MarkerArray, slow, queue_size=1)]
        # and subscribers in other processes that vanish without a word (SIGKILL)
        env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""))
        procs = [subprocess.Popen(["rostopic", "echo", topic], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, env=env)
                 for topic in (NODE + "/markers", "/tf", NODE + "/contact_events")]
        time.sleep(2.0)
        ep = self.c.last_state().episode
        self.assertTrue(restart(count=30).success)  # a wave under way while they misbehave
        s0 = self.c.wait_state(lambda s: s.episode == ep + 1, 10)
        w0 = time.monotonic()
        for p in procs:
            p.kill()
        time.sleep(3.0)
        s1 = self.c.last_state()
        w1 = time.monotonic()
        for s in subs:
            s.unregister()
        for p in procs:
            p.wait()
        self.assertEqual(s1.episode, s0.episode)
        advanced = (s1.sim_time - s0.sim_time) / (w1 - w0)
        print("simulated s per wall s with slow and vanishing subscribers: %.3f" % advanced)
        # at real_time_factor 1 the node keeps real time (loose bound: the machine is shared)
        self.assertGreater(advanced, 0.7)
        self.assertEqual(s1.message, "")

    def test_2_rapid_restarts_keep_memory_flat_and_time_monotonic(self):
        # 4 dominoes: each restart records the whole drawing (meshes) into the bag; a small
        # scene keeps the bag small and makes a leak per restart stand out
        for k in range(50):  # warm up: allocator pools, bag buffers, connections
            self.assertTrue(restart(count=4, seed=1 + k % 5).success)
        time.sleep(0.5)
        ep0 = self.c.last_state().episode
        rss = [node_rss_mb()]
        t0 = time.monotonic()
        for k in range(1000):
            res = restart(seed=1 + k % 5, spacing_ratio=1.8 + 0.4 * (k % 3))
            self.assertTrue(res.success, res.message)
            if k % 250 == 249:
                rss.append(node_rss_mb())
        elapsed = time.monotonic() - t0
        s = self.c.wait_state(lambda s: s.episode == ep0 + 1000, 10)
        self.assertIsNotNone(s, "the last restart's episode never showed")
        print("1,000 restarts in %.1f s; node RSS (MB) every 250: %s" % (elapsed, ", ".join("%.1f" % r for r in rss)))
        # the bag's index grows by a few bytes per message; anything more is a leak
        self.assertLess(rss[-1] - rss[0], 4.0, "memory grew: %s MB" % rss)
        self.assertLess(rss[-1] - rss[2], 2.0, "memory grows with every restart: %s MB" % rss)
        # time never ran backwards across all those episodes
        clock = list(self.c.clock)
        self.assertGreater(len(clock), 100)
        self.assertTrue(all(b > a for a, b in zip(clock, clock[1:])), "/clock went backwards")
        stamps = [m.header.stamp.to_sec() for m in list(self.c.states)]
        self.assertTrue(all(b >= a for a, b in zip(stamps, stamps[1:])), "wave_state stamps went backwards")
        eps = [m.episode for m in list(self.c.states)]
        self.assertTrue(all(b >= a for a, b in zip(eps, eps[1:])))


if __name__ == "__main__":
    rospy.init_node("test_faults")
    rostest.rosrun("domino_sim", "test_faults", TestFaults, sys.argv)
