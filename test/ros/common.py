"""Helpers for the domino_sim rostests (each test runs on rostest's own master)."""
import threading
import time

import rospy
import tf2_ros
from domino_sim.msg import ContactEvent, WaveState
from rosgraph_msgs.msg import Clock
from visualization_msgs.msg import MarkerArray

NODE = "/domino_sim"


def restart(**fields):
    """Call the node's restart service; fields not given keep their 0 / empty (keep) value."""
    from domino_sim.srv import Restart
    req = dict(spacing_ratio=0.0, squareness=[], count=0, seed=0, mu_dd=0.0, mu_df=0.0,
               restitution=0.0, omega0=0.0, params=[], layout="")
    req.update(fields)
    return rospy.ServiceProxy(NODE + "/restart", Restart)(**req)


class Collector:
    """Subscribes to the node's outputs and keeps everything it receives; with full=True also
    the markers, /clock and a TF buffer (tf)."""

    def __init__(self, full=False):
        self.lock = threading.Lock()
        self.events = []
        self.states = []
        self.markers = []
        self.clock = []
        rospy.Subscriber(NODE + "/contact_events", ContactEvent, self._on_event, queue_size=100000)
        rospy.Subscriber(NODE + "/wave_state", WaveState, self._on_state, queue_size=1000)
        if full:
            rospy.Subscriber(NODE + "/markers", MarkerArray, self.markers.append, queue_size=100)
            rospy.Subscriber("/clock", Clock, lambda m: self.clock.append(m.clock.to_sec()), queue_size=100000)
            self.tf = tf2_ros.Buffer(cache_time=rospy.Duration(1000))
            self.tf_listener = tf2_ros.TransformListener(self.tf)

    def _on_event(self, m):
        with self.lock:
            self.events.append(m)

    def _on_state(self, m):
        with self.lock:
            self.states.append(m)

    def last_state(self):
        with self.lock:
            return self.states[-1] if self.states else None

    def state_count(self):
        with self.lock:
            return len(self.states)

    def wait_state(self, pred, timeout=60.0, since=None):
        """Wall-clock wait for a wave_state satisfying pred; returns it or None. By default the
        latest state is checked; with since (a state_count() taken earlier) every state received
        from then on, in order, so that one passing faster than the polling is not missed
        (at real_time_factor 0 a short episode runs through in milliseconds)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end and not rospy.is_shutdown():
            if since is None:
                s = self.last_state()
                if s is not None and pred(s):
                    return s
            else:
                with self.lock:
                    fresh = self.states[since:]
                for s in fresh:
                    if pred(s):
                        return s
            time.sleep(0.02)
        return None


def wait_connected(pub_name, timeout=20.0):
    """Wait until the node's publisher has our subscriber (so no message is missed)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        for t, _ in rospy.get_published_topics():
            if t == pub_name:
                return True
        time.sleep(0.05)
    return False


def wall_sleep(seconds):
    time.sleep(seconds)
