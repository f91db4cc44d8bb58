#!/usr/bin/python3
"""Physics of two builds side by side: v_inf and contact-onset times of the paper row, per seed.

    /usr/bin/python3 bench/compare_builds.py --base OLD/domino_run --new NEW/domino_run
        [--spacings 1.0,1.8,2.6] [--seeds 8] [--per-seed] [key=value ...]

A change that only moves last bits (a different root, another summation order) makes the wave,
which is chaotic, take another path from the same seed: per seed the two builds then differ by
about as much as two seeds do. What must agree is the statistics: for every spacing it prints the
seed means of v_inf of both builds, their difference, the seed scatter (sd) and the t statistic
of the difference (paired over seeds and as two independent samples), and for the contact-onset
times the mean over dominoes of the seed sd against the mean |new - old| of the same domino and
seed. Runs are domino_run's defaults (the paper row) with spacing_ratio, seed and the extra
key=value arguments; sample_dt = 0 (no tilt samples).
"""
import argparse
import json
import math
import statistics
import subprocess
import tempfile


def run(exe, args):
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run([exe, "--quiet", "--json", f.name, "sample_dt=0"] + args, check=True,
                       stdout=subprocess.DEVNULL)
        return json.load(open(f.name))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--base", required=True, help="domino_run of the reference build")
    p.add_argument("--new", required=True, help="domino_run of the build under test")
    p.add_argument("--spacings", default="1.0,1.8,2.6")
    p.add_argument("--seeds", type=int, default=8, help="seeds 1..N")
    p.add_argument("--per-seed", action="store_true", help="also one row per seed")
    p.add_argument("extra", nargs="*", help="more domino_run key=value arguments")
    a = p.parse_args()
    print("| s | seeds | v_inf old (m/s) | v_inf new (m/s) | new - old | seed sd | paired t | Welch t |"
          " onset: seed sd (ms) | onset: mean abs new - old (ms) | status ok |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for sp in [float(x) for x in a.spacings.split(",")]:
        runs = []
        for seed in range(1, a.seeds + 1):
            args = ["spacing_ratio=%g" % sp, "seed=%d" % seed] + a.extra
            runs.append((seed, run(a.base, args), run(a.new, args)))
        ok = [r for r in runs if r[1]["status"] == "ok" and r[2]["status"] == "ok" and
              r[1]["v_inf"] is not None and r[2]["v_inf"] is not None]
        vb = [r[1]["v_inf"] for r in ok]
        vn = [r[2]["v_inf"] for r in ok]
        d = [y - x for x, y in zip(vb, vn)]
        sd_b, sd_n = statistics.stdev(vb), statistics.stdev(vn)
        paired = statistics.mean(d) / (statistics.stdev(d) / math.sqrt(len(d)))
        welch = statistics.mean(d) / math.sqrt(sd_b ** 2 / len(vb) + sd_n ** 2 / len(vn))
        scatter, moved = [], []
        for i in range(len(ok[0][1]["contact_times"])):
            tb = [r[1]["contact_times"][i] for r in ok if r[1]["contact_times"][i] is not None]
            if len(tb) > 1:
                scatter.append(statistics.stdev(tb))
            moved += [abs(r[2]["contact_times"][i] - r[1]["contact_times"][i]) for r in ok
                      if r[1]["contact_times"][i] is not None and r[2]["contact_times"][i] is not None]
        print("| %.1f | %d | %.5f | %.5f | %+.5f (%+.3f%%) | %.5f | %+.2f | %+.2f | %.3f | %.3f | %d/%d |" % (
            sp, len(ok), statistics.mean(vb), statistics.mean(vn), statistics.mean(d),
            100 * statistics.mean(d) / statistics.mean(vb), sd_b, paired, welch,
            1e3 * statistics.mean(scatter), 1e3 * statistics.mean(moved), len(ok), len(runs)))
        rows += [(sp, seed, b, n) for seed, b, n in runs]
    if a.per_seed:
        print()
        print("| s | seed | v_inf old | v_inf new | new - old | largest abs onset change (ms) | front old/new |")
        print("|---|---|---|---|---|---|---|")
        for sp, seed, b, n in rows:
            dt = [abs(x - y) for x, y in zip(b["contact_times"], n["contact_times"]) if x is not None and y is not None]
            print("| %.1f | %d | %.5f | %.5f | %+.2f%% | %.2f | %d/%d |" % (
                sp, seed, b["v_inf"], n["v_inf"], 100 * (n["v_inf"] - b["v_inf"]) / b["v_inf"],
                1e3 * max(dt) if dt else 0.0, b["front"], n["front"]))


if __name__ == "__main__":
    main()
