#!/usr/bin/python3
"""Check that a domino_sim bag's markers replay anywhere and from anywhere:
no marker names a file (no "file://" anywhere in a marker message), and every window of
WINDOW seconds of the bag (default 1) holds a marker of the floor and of every domino.

usage: check_marker_bag.py BAG [--window S] [--topic /domino_sim/markers] [--count N]"""
import argparse
import sys

import rosbag


def main():
    p = argparse.ArgumentParser()
    p.add_argument("bag")
    p.add_argument("--window", type=float, default=1.0)
    p.add_argument("--topic", default="/domino_sim/markers")
    p.add_argument("--count", type=int, default=0, help="dominoes expected (default: from wave_state)")
    p.add_argument("--frame-prefix", default="", help="expected prefix of the marker frame_ids")
    a = p.parse_args()
    seen = {}          # (ns, id) -> [bag times]
    kinds = set()
    count = a.count
    with rosbag.Bag(a.bag) as bag:
        start, end = bag.get_start_time(), bag.get_end_time()
        state_topic = a.topic.rsplit("/", 1)[0] + "/wave_state"
        for topic, raw, t in bag.read_messages(topics=[a.topic], raw=True):
            if b"file://" in raw[1]:
                print("FAIL: a marker message at %.3f names a file (file://)" % t.to_sec())
                return 1
        for topic, msg, t in bag.read_messages(topics=[a.topic, state_topic]):
            if topic == state_topic:
                count = count or msg.count
                continue
            for m in msg.markers:
                if m.action != m.ADD:
                    continue
                if m.mesh_resource:
                    print("FAIL: marker %s/%d has mesh_resource %r" % (m.ns, m.id, m.mesh_resource))
                    return 1
                if not m.header.frame_id.startswith(a.frame_prefix):
                    print("FAIL: marker %s/%d frame %r lacks the prefix %r" % (m.ns, m.id, m.header.frame_id,
                                                                           a.frame_prefix))
                    return 1
                kinds.add(m.type)
                seen.setdefault((m.ns, m.id), []).append(t.to_sec())
    if count <= 0:
        print("FAIL: no wave_state in the bag to tell the domino count")
        return 1
    if end - start < 2 * a.window:
        print("FAIL: the bag spans %.2f s, too short for %.2f s windows" % (end - start, a.window))
        return 1
    want = [("floor", 0)] + [("dominoes", i) for i in range(1, count + 1)]
    worst = (0.0, None)
    for key in want:
        times = seen.get(key)
        if not times:
            print("FAIL: no marker %s/%d in the bag" % key)
            return 1
        # every window [t, t + window] inside the bag holds one: no gap longer than window,
        # counting from the bag's start and to its end (1 ms: ROS stamps of the dt grid)
        edges = [start] + sorted(times) + [end]
        gap = max(b - a_ for a_, b in zip(edges, edges[1:]))
        if gap > worst[0]:
            worst = (gap, key)
        if gap > a.window + 1e-3:
            i = max(range(len(edges) - 1), key=lambda k: edges[k + 1] - edges[k])
            print("FAIL: marker %s/%d missing for %.3f s (bag time %.3f to %.3f, bag %.3f to %.3f)"
                  % (key + (gap, edges[i], edges[i + 1], start, end)))
            return 1
    print("ok: %d dominoes and the floor in every %.2f s window of %.2f s (longest gap %.3f s, %s/%d); "
          "marker types %s; no file://" % (count, a.window, end - start, worst[0], worst[1][0], worst[1][1],
                                           sorted(kinds)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
