#!/usr/bin/python3
"""Limits of layouts, measured with the batch tool (doc/layouts.md):
  1. the smallest radius of a half turn (180 deg arc between two straight runs of 8) that the
     wave still goes round, per spacing, over seeds;
  2. the largest growth factor per domino that still carries the wave down 4 and 8 dominoes.
Usage: bench/layout_limits.py [path/to/domino_run] [--seeds N]"""
import json
import os
import subprocess
import sys
import tempfile

args = sys.argv[1:]
SEEDS = 3
if "--seeds" in args:
    k = args.index("--seeds")
    SEEDS = int(args[k + 1])
    del args[k:k + 2]
EXE = args[0] if args else "build/devel/lib/domino_sim/domino_run"


def run(layout_text, *kv):
    with tempfile.TemporaryDirectory() as d:
        lay, out = os.path.join(d, "l.yaml"), os.path.join(d, "r.json")
        open(lay, "w").write(layout_text)
        p = subprocess.run([EXE, "layout=" + lay, "t_end=auto", "t_end_max=20", "sample_dt=0", *kv,
                            "--json", out, "--quiet"], capture_output=True, text=True)
        if p.returncode == 2:
            return None  # refused (e.g. overlap at the start)
        return json.load(open(out))


def turn(radius, s, seed):
    j = run("path:\n  - straight: {count: 8}\n  - arc: {radius: %g, angle: 180}\n  - straight: {count: 8}\n" % radius,
            "spacing_ratio=%g" % s, "seed=%d" % seed)
    if j is None:
        return "refused"
    return "round" if j["layout"]["branches"][0]["reached"] else "stops"


print("half turns (180 deg): the smallest radius the wave goes round in every seed (%d seeds)" % SEEDS)
print("| spacing s | radius (mm): outcome over seeds |")
print("|---|---|")
for s in (1.0, 1.8, 2.6):
    cells = []
    for r_mm in (10, 12, 14, 16, 18, 20, 25, 30, 40):
        outs = [turn(r_mm / 1000.0, s, seed) for seed in range(1, SEEDS + 1)]
        cells.append("%d: %s" % (r_mm, "/".join(sorted(set(outs)))))
    print("| %.1f | %s |" % (s, ", ".join(cells)))

print()
print("growth per domino: how many dominoes the wave hits (s = 1.8, stiffness scaled with size)")
print("| growth | of 4 | of 8 |")
print("|---|---|---|")
for g in (1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 2.0):
    row = []
    for n in (4, 8):
        j = run("path:\n  - straight: {count: %d, growth: %g}\n" % (n, g))
        if j is None:
            row.append("refused")
        elif j["status"] != "ok":
            row.append("blow-up (%d hit)" % j["layout"]["hit"])
        else:
            row.append("%d" % j["layout"]["hit"])
    print("| %.1f | %s |" % (g, " | ".join(row)))
