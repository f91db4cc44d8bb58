#!/usr/bin/python3
"""Listen to /domino_sim/contact_events and print the wave speed live: each time domino i+1
is first hit, V_i = 2 (lambda + T) / (t_(i+1) - t_(i-1)), the paper's two-spacing speed.

    python3 scripts/live_wave_speed.py            # until Ctrl-C
    python3 scripts/live_wave_speed.py --once     # until the current wave finishes

Exit status: 0 the wave finished (--once) or Ctrl-C; 3 no ROS master or no node within
--connect-timeout, --timeout passed, or the scene is in error; 4 --once on a scene whose wave
had already finished (nothing left to measure: restart it, e.g. restart_and_wait.py). Every
failure is one line on stderr.
"""
import argparse
import os
import socket
import sys
import time

import rosgraph
import rospy
from domino_sim.msg import ContactEvent, WaveState


class LiveSpeed:
    def __init__(self, once):
        self.once = once
        self.first = {}      # (episode, i) -> time of the first contact of domino i and i+1
        self.pitch = {}      # episode -> pitch (m)
        self.done = False
        self.state = None    # the latest wave state
        self.joined = None   # the first wave state received

    def on_state(self, msg):
        self.pitch[msg.episode] = msg.pitch
        self.state = msg
        if self.joined is None:
            self.joined = msg
        if self.once and msg.status == "finished" and (msg.episode, 1) in self.first:
            self.done = True

    def on_event(self, e):
        if e.kind != ContactEvent.BEGIN or e.body_a == 0 or e.body_b != e.body_a + 1:
            return
        key = (e.episode, e.body_a)
        if key in self.first:
            return
        self.first[key] = e.sim_time
        i = e.body_a - 1  # the pair whose speed is now known: t_(i-1) and t_(i+1)
        t0, t1 = self.first.get((e.episode, i - 1)), self.first.get((e.episode, i + 1))
        pitch = self.pitch.get(e.episode)
        line = "episode %d: domino %d hits %d at t = %.4f s, height %.1f mm" % (
            e.episode, e.body_a, e.body_b, e.sim_time, 1e3 * e.height)
        if t0 is not None and t1 is not None and pitch:
            line += "; V_%d = %.3f m/s" % (i, 2.0 * pitch / (t1 - t0))
        print(line, flush=True)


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
                rosgraph.Master("/live_wave_speed").getPid()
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
    p.add_argument("--once", action="store_true", help="exit when the wave has finished")
    p.add_argument("--node", default="/domino_sim")
    p.add_argument("--timeout", type=float, default=None,
                   help="wall seconds to wait at most (default: 120 with --once, else none)")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   help="wall seconds to wait for the master and the node's wave_state (default 10)")
    args = p.parse_args(rospy.myargv()[1:])
    timeout = args.timeout if args.timeout is not None else (120.0 if args.once else 0.0)
    err = master_error(args.connect_timeout)
    if err:
        print("live_wave_speed: " + err, file=sys.stderr)
        return 3
    rospy.init_node("live_wave_speed", anonymous=True)
    live = LiveSpeed(args.once)
    rospy.Subscriber(args.node + "/wave_state", WaveState, live.on_state, queue_size=10)
    rospy.Subscriber(args.node + "/contact_events", ContactEvent, live.on_event, queue_size=10000)
    start = time.monotonic()
    # ROS time is simulated (and stops with the scene): wait on the wall clock
    while not rospy.is_shutdown() and not live.done:
        waited = time.monotonic() - start
        s = live.state
        if s is None and waited > args.connect_timeout:
            print("live_wave_speed: no wave state on %s/wave_state from %s within --connect-timeout %g s "
                  "(is the node running? --node NAME)" % (args.node, rosgraph.get_master_uri(),
                                                         args.connect_timeout), file=sys.stderr)
            return 3
        if s is not None and s.status == "error":
            print("live_wave_speed: episode %d is in error: %s" % (s.episode, s.message), file=sys.stderr)
            return 3
        if args.once and s is not None and s.status == "finished" and live.joined.status == "finished" \
                and s.episode == live.joined.episode and (s.episode, 1) not in live.first:
            print("live_wave_speed: the scene has finished already (episode %d at sim_time %.3f s, wave reached "
                  "domino %d of %d); nothing to measure: restart it (e.g. scripts/restart_and_wait.py)"
                  % (s.episode, s.sim_time, s.front, s.count), file=sys.stderr)
            return 4
        if timeout > 0 and waited > timeout:
            print("live_wave_speed: timeout: %s after --timeout %g s (status %s)"
                  % ("the wave had not finished" if args.once else "stopped", timeout,
                     s.status if s else "unknown"), file=sys.stderr)
            return 3 if args.once else 0
        time.sleep(0.05)
    return 0


if __name__ == "__main__":
    sys.exit(main())
