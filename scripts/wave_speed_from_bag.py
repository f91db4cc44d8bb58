#!/usr/bin/python3
"""Read a recorded domino_sim bag and write the per-domino wave speeds as CSV and a plot.

    python3 scripts/wave_speed_from_bag.py wave.bag                  # wave.csv, wave.png
    python3 scripts/wave_speed_from_bag.py wave.bag --csv s.csv --png s.png --episode 2

Speeds are the paper's: V_i = 2 (lambda + T) / (t_(i+1) - t_(i-1)), with t_i the first contact
of domino i and i+1 (from the contact events); v_inf is their mean over dominoes 15..N-2.
Needs no devel space: the bag carries the message definitions.
"""
import argparse
import csv
import math
import os
import sys

import rosbag


def analyse(bag_path, episode=None, node="/domino_sim"):
    first, heights, states = {}, {}, {}
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=[node + "/contact_events", node + "/wave_state"]):
            if topic.endswith("wave_state"):
                states[msg.episode] = msg
            elif msg.kind == 0 and msg.body_a > 0 and msg.body_b == msg.body_a + 1:
                key = (msg.episode, msg.body_a)
                if key not in first:
                    first[key] = msg.sim_time
                    heights[key] = msg.height
    if not states:
        raise SystemExit("%s: no %s/wave_state messages (a namespaced node: --node /NS/domino_sim)" % (bag_path, node))
    ep = episode if episode is not None else max(states)
    if ep not in states:
        raise SystemExit("%s: no episode %d (episodes: %s)" % (bag_path, ep, sorted(states)))
    st = states[ep]
    n = st.count
    t = [first.get((ep, i)) for i in range(1, n)]          # t_1 .. t_(N-1)
    h = [heights.get((ep, i)) for i in range(1, n)]
    v = [None] * (n - 1)
    for k in range(1, n - 2):
        if t[k - 1] is not None and t[k + 1] is not None and t[k + 1] > t[k - 1]:
            v[k] = 2.0 * st.pitch / (t[k + 1] - t[k - 1])
    window = [v[i - 1] for i in range(15, n - 1)]
    v_inf = sum(window) / len(window) if window and all(x is not None for x in window) else None
    return ep, st, t, h, v, v_inf


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("bag")
    p.add_argument("--csv", help="output CSV (default: the bag's name with .csv)")
    p.add_argument("--png", help="output plot (default: the bag's name with .png)")
    p.add_argument("--episode", type=int, help="episode to analyse (default: the last one)")
    p.add_argument("--node", default="/domino_sim", help="the recording node's name (e.g. /left/domino_sim)")
    args = p.parse_args()
    base = os.path.splitext(args.bag)[0]
    csv_path, png_path = args.csv or base + ".csv", args.png or base + ".png"

    ep, st, t, h, v, v_inf = analyse(args.bag, args.episode, args.node)
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["domino", "first_contact_with_next_s", "contact_height_m", "speed_m_s"])
        for i in range(1, st.count):
            w.writerow([i, "" if t[i - 1] is None else "%.6f" % t[i - 1],
                        "" if h[i - 1] is None else "%.6f" % h[i - 1],
                        "" if v[i - 1] is None else "%.5f" % v[i - 1]])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xs = [i for i in range(1, st.count) if v[i - 1] is not None]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(xs, [v[i - 1] for i in xs], "o-", label="V_i")
    if v_inf is not None:
        ax.axhline(v_inf, color="gray", ls="--", label="v_inf = %.3f m/s" % v_inf)
    ax.set_xlabel("domino i")
    ax.set_ylabel("wave speed (m/s)")
    ax.set_title("episode %d: %d dominoes, spacing %.3g T, squareness %s"
                 % (ep, st.count, st.spacing_ratio, list(st.squareness)))
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)

    hit = sum(1 for x in t if x is not None)
    print("bag %s, episode %d: %d dominoes, spacing_ratio %.3g, squareness %s"
          % (args.bag, ep, st.count, st.spacing_ratio, list(st.squareness)))
    print("wave reached domino %d of %d; %d first contacts; final status %s"
          % (hit + 1 if hit else 1, st.count, hit, st.status))
    if v_inf is not None:
        print("v_inf (dominoes 15..%d) = %.4f m/s" % (st.count - 2, v_inf))
    print("per-domino speeds: %s, plot: %s" % (csv_path, png_path))
    return 0


if __name__ == "__main__":
    sys.exit(main())
