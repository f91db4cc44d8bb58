#!/usr/bin/python3
"""Restart the running domino_sim scene with a new spacing and/or squareness, wait for the
wave to finish and print its result.

    python3 scripts/restart_and_wait.py --spacing 2.6 --squareness 4
    python3 scripts/restart_and_wait.py --squareness 3 7 10 --count 40 --seed 2
    python3 scripts/restart_and_wait.py --param mu_dd=0 --param kn=1e5   # any core key, 0 too

Exit status: 0 finished, 2 restart refused (the message names the field), 3 timeout or error
(no ROS master, no node within --connect-timeout, the wave not finished within --timeout, or
the scene in error); every failure is one line on stderr.
"""
import argparse
import os
import socket
import sys
import time

import rosgraph
import rospy
from domino_sim.msg import WaveState
from domino_sim.srv import Restart


def master_error(timeout):
    """"" when the ROS master answers within timeout (wall s), else the reason. Without a
    master rospy.init_node would wait forever."""
    uri = rosgraph.get_master_uri()
    end = time.monotonic() + timeout
    old = socket.getdefaulttimeout()
    socket.setdefaulttimeout(max(1.0, min(5.0, timeout)))
    try:
        while True:
            try:
                rosgraph.Master("/restart_and_wait").getPid()
                return ""
            except Exception as e:  # connection refused, timeout, bad host name
                reason = str(e) or type(e).__name__
            if time.monotonic() >= end:
                return "no ROS master at %s (ROS_MASTER_URI%s) within --connect-timeout %g s: %s" % (
                    uri, "" if os.environ.get("ROS_MASTER_URI") else " unset", timeout, reason)
            time.sleep(0.5)
    finally:
        socket.setdefaulttimeout(old)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--spacing", type=float, default=0.0, help="lambda/T (0 keeps the current)")
    p.add_argument("--squareness", type=float, nargs="+", default=[], help="one value or m n p")
    p.add_argument("--count", type=int, default=0, help="number of dominoes (0 keeps)")
    p.add_argument("--seed", type=int, default=0, help="placement seed (0 keeps)")
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                   help="any key of config/paper.yaml, 0 included (repeatable; after the fields above)")
    p.add_argument("--timeout", type=float, default=120.0, help="wall seconds to wait for the wave")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   help="wall seconds to wait for the master and the node (default 10)")
    p.add_argument("--node", default="/domino_sim", help="the simulator node's name")
    args = p.parse_args(rospy.myargv()[1:])

    err = master_error(args.connect_timeout)
    if err:
        print("restart_and_wait: " + err, file=sys.stderr)
        return 3
    rospy.init_node("restart_and_wait", anonymous=True, disable_signals=False)
    latest = {}

    def on_state(msg):
        latest["msg"] = msg

    rospy.Subscriber(args.node + "/wave_state", WaveState, on_state, queue_size=10)
    try:
        rospy.wait_for_service(args.node + "/restart", timeout=args.connect_timeout)
        before = rospy.wait_for_message(args.node + "/wave_state", WaveState, timeout=args.connect_timeout)
        res = rospy.ServiceProxy(args.node + "/restart", Restart)(
            spacing_ratio=args.spacing, squareness=args.squareness, count=args.count, seed=args.seed,
            mu_dd=0.0, mu_df=0.0, restitution=0.0, omega0=0.0, params=args.param)
    except (rospy.ROSException, rospy.ServiceException) as e:
        print("restart_and_wait: no domino_sim node at %s (service %s/restart, topic %s/wave_state) "
              "within --connect-timeout %g s: %s (is the node running? --node NAME)"
              % (rosgraph.get_master_uri(), args.node, args.node, args.connect_timeout, e), file=sys.stderr)
        return 3
    if not res.success:
        print("restart refused: " + res.message, file=sys.stderr)
        return 2
    print(res.message)
    # ROS time is simulated and may run faster or slower: wait on the wall clock
    end = time.monotonic() + args.timeout
    while not rospy.is_shutdown() and time.monotonic() < end:
        msg = latest.get("msg")
        if msg is not None and msg.episode > before.episode and msg.status in ("finished", "error"):
            if msg.status == "error":
                print("error: " + msg.message, file=sys.stderr)
                return 3
            print("episode %d finished at sim_time %.3f s (%s): wave reached domino %d of %d"
                  % (msg.episode, msg.sim_time, msg.end_reason, msg.front, msg.count))
            if msg.v_inf > 0:
                print("v_inf = %.4f m/s (spacing_ratio %.3g, squareness %s)"
                      % (msg.v_inf, msg.spacing_ratio, list(msg.squareness)))
            return 0
        time.sleep(0.05)
    print("timeout waiting for the wave to finish", file=sys.stderr)
    return 3


if __name__ == "__main__":
    sys.exit(main())
