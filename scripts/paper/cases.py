#!/usr/bin/python3
"""The runs of the paper reproduction (Lu, Third & Mueller 2014, Section 3), as a manifest.

Usage: cases.py OUT [--quick] [--only CASE,CASE] [--bin DOMINO_RUN]
Writes OUT/manifest.json (every run: case, label, seed, key=value args, JSON path) and prints
one domino_run command per run (for GNU parallel).

Seeds: domino_run's `seed` draws only the 0.5 mm placement deviations (uniform in a disc,
src/core/scene.cpp); the first domino's push is `omega0` (10 rad/s by default). The paper varies
both from run to run, so run k (k = 1..10) uses seed=k and omega0 = OMEGA0[k], spread evenly
over 6..14 rad/s (the paper does not give its values; any push that topples domino 1 gives the
same intrinsic speed, which the steady state confirms).
"""
import json
import os
import sys

SEEDS_FULL = list(range(1, 11))
SEEDS_QUICK = [1, 2, 3]
# the first domino's initial angular velocity (rad/s) of run k
OMEGA0 = {k: round(6.0 + 8.0 * (k - 1) / 9.0, 4) for k in range(1, 21)}
SPACINGS = [1.0, 1.8, 2.6]
# every run stops at the wave's end or after T_MAX simulated seconds (an ellipsoid row can rock
# for minutes; the speeds are complete once the last domino is hit, < 1.3 s for 30 dominoes)
T_MAX = 3.0

HEAT_S = [0.5 + 0.25 * i for i in range(13)]                        # 0.5 .. 3.5
HEAT_B = [2, 2.5, 3, 3.5, 4, 5, 6, 7, 8.5, 10, 13, 16, 20]
HEAT_S_QUICK = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
HEAT_B_QUICK = [2, 3, 4, 7, 10, 20]


# LIGGGHTS' conventions as switches of ours, one at a time and together; every row without the
# placement noise (domino_lg.py places the row exactly), so the runs differ in omega0 only
LIGGGHTS_SWITCHES = [
    ("no noise", {}),
    ("+ line overlap", dict(overlap_model="line")),
    ("+ Verlet", dict(integrator="verlet")),
    ("+ LIGGGHTS tangential cap", dict(tangential_cap="liggghts")),
    ("+ cap at mu F_n only", dict(tangential_cap="total")),
    ("+ all three", dict(overlap_model="line", integrator="verlet", tangential_cap="liggghts")),
]


def fmt(v):
    return ("%g" % v) if isinstance(v, float) else str(v)


def cases(quick):
    seeds = SEEDS_QUICK if quick else SEEDS_FULL
    runs = []

    def add(case, label, args, seeds_=None, tilt=False):
        for k in seeds_ or seeds:
            a = dict(args)
            a.update(seed=k, omega0=OMEGA0[k], t_end="auto", t_end_max=T_MAX)
            if not tilt:
                a["sample_dt"] = 0  # the tilt series only where a figure needs it
            tag = "_".join("%s%s" % (key, fmt(v)) for key, v in args.items()) or "paper"
            runs.append(dict(case=case, label=label, seed=k, args=a,
                             json="runs/%s/%s_seed%d.json" % (case, tag.replace(",", "-"), k)))

    for s in SPACINGS:                                                    # Figs. 2 and 4
        add("spacing", "s=%g" % s, dict(spacing_ratio=s), tilt=True)
    for mu in (0.2, 0.5):                                                 # Fig. 5 (0.11: spacing)
        for s in SPACINGS:
            add("friction", "mu_dd=%g s=%g" % (mu, s), dict(spacing_ratio=s, mu_dd=mu))
    for e in (0.34, 0.74):                                                # e = 0.54: spacing
        for s in SPACINGS:
            add("restitution", "e=%g s=%g" % (e, s), dict(spacing_ratio=s, restitution=e))
    for s in SPACINGS:
        add("dynamic", "dynamic s=%g" % s, dict(spacing_ratio=s, friction_model="dynamic"))
    for b in (2, 3, 4, 7, 10):                                            # Figs. 6 and 7
        add("blockiness", "[%g %g %g]" % (b, b, b), dict(squareness=b, mass_model="cuboid"))
    for name, sw in LIGGGHTS_SWITCHES:                                    # the offset to LIGGGHTS
        for s in SPACINGS:
            a = dict(spacing_ratio=s, position_noise=0)
            a.update(sw)
            add("liggghts", "%s s=%g" % (name, s), a)
    hs, hb = (HEAT_S_QUICK, HEAT_B_QUICK) if quick else (HEAT_S, HEAT_B)
    for s in hs:                                                          # beyond the paper
        for b in hb:
            add("heatmap", "s=%g b=%g" % (s, b),
                dict(spacing_ratio=s, squareness=b, mass_model="cuboid"), seeds_=[1] if quick else [1, 2])
    return runs


def main(argv):
    out = argv[1]
    quick = "--quick" in argv
    only = None
    if "--only" in argv:
        only = set(argv[argv.index("--only") + 1].split(","))
    runs = [r for r in cases(quick) if only is None or r["case"] in only]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(dict(quick=quick, omega0=OMEGA0, t_max=T_MAX, runs=runs), f, indent=1)
    exe = argv[argv.index("--bin") + 1] if "--bin" in argv else "domino_run"
    for r in runs:
        os.makedirs(os.path.dirname(os.path.join(out, r["json"])), exist_ok=True)
        print(" ".join([exe, "--quiet", "--json", os.path.join(out, r["json"])] +
                       ["%s=%s" % (k, fmt(v)) for k, v in r["args"].items()]))


if __name__ == "__main__":
    main(sys.argv)
