#!/usr/bin/python3
"""Condensed tables of bench/onset_error's per-run JSON (doc/onset.md).

    build/devel/lib/domino_sim/onset_error --json /tmp/onset.json > /tmp/onset.md
    /usr/bin/python3 bench/onset_tables.py /tmp/onset.json

Per case, integrator and dt: for the main output of the case, the mean over onset phases of
the relative error against the reference (the bias), its sd over phases (the scatter) and the
root mean square (what one collision at a random phase is off by), for each correction; the
share of the mean square that is phase scatter; and for AB3 the error against tau/dt.
"""
import json
import math
import statistics
import sys

MAIN = {"floor_flat": "e", "floor_edge": "Jx", "floor_edge_slip": "Jz", "pair_face": "e",
        "pair_corner": "JBx", "pair_corner_slip": "JBx"}


def main():
    runs = json.load(open(sys.argv[1]))["runs"]
    groups = {}
    for r in runs:
        groups.setdefault((r["case"], r["integrator"], r["dt"], r["correction"]), []).append(r)
    cases = list(dict.fromkeys(r["case"] for r in runs))
    integs = list(dict.fromkeys(r["integrator"] for r in runs))
    corrs = list(dict.fromkeys(r["correction"] for r in runs))
    dts = sorted({r["dt"] for r in runs})
    for case in cases:
        out = MAIN[case]
        print("\n%s, %s: error in %% (bias = mean over phases, sd over phases, rms; * = a recontact "
              "within the collision in some phase)\n" % (case, out))
        print("| integrator | dt (s) | " + " | ".join("%s bias | %s sd | %s rms" % (c, c, c) for c in corrs)
              + " | share of the mean square that is phase scatter (none) |")
        print("|---|---|" + "---|---|---|" * len(corrs) + "---|")
        for integ in integs:
            for dt in dts:
                cells, share = [], ""
                for c in corrs:
                    g = groups.get((case, integ, dt, c))
                    if not g:
                        cells.append(" | | ")
                        continue
                    e = [100 * x[out + "_err"] for x in g]
                    b, sd = statistics.mean(e), statistics.stdev(e)
                    rms = math.sqrt(statistics.mean(x * x for x in e))
                    star = "*" if any(x["recontact"] for x in g) else ""
                    cells.append("%+.3f%s | %.3f | %.3f" % (b, star, sd, rms))
                    if c == "none":
                        share = "%.0f%%" % (100 * sd * sd * (len(e) - 1) / len(e) / (rms * rms)) if rms > 0 else ""
                print("| %s | %g | %s | %s |" % (integ, dt, " | ".join(cells), share))
    # the error against the phase, AB3
    for case, dt in (("floor_flat", 2e-4), ("pair_face", 1e-4), ("floor_flat", 5e-5)):
        out = MAIN[case]
        rows = {c: sorted(groups.get((case, "ab3", dt, c), []), key=lambda x: x["tau_over_dt"]) for c in corrs}
        if not rows.get("none"):
            continue
        print("\n%s, AB3, dt = %g s: %s error (%%) against tau/dt (onset to the first step that sees it)\n" % (case, dt, out))
        print("| tau/dt | " + " | ".join(corrs) + " |")
        print("|---|" + "---|" * len(corrs))
        for k in range(0, len(rows["none"]), 2):
            print("| %.3f | " % rows["none"][k]["tau_over_dt"] + " | ".join(
                "%+.2f" % (100 * rows[c][k][out + "_err"]) for c in corrs) + " |")


if __name__ == "__main__":
    main()
