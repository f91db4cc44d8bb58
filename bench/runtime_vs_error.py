#!/usr/bin/python3
"""Run time against error at s = 1.0, 1.8, 2.6 (issue 7), with a log-log plot.

    /usr/bin/python3 bench/runtime_vs_error.py [--seeds 4] [--out bench/runtime_vs_error.json]
        [--png doc/accuracy_runtime.png] [--check-dt 5e-6]
        [--integrators ab3,verlet,euler,ab3:least,ab3:onset] [--check-spacings 1.0,1.8,2.6 --check-seeds 1,2,3,4]
    /usr/bin/python3 bench/runtime_vs_error.py --from bench/runtime_vs_error.json   # table/plot only

For every spacing, seed, integrator and time step it runs the paper row (domino_run defaults
apart from spacing_ratio, integrator, dt, seed; sample_dt = 1 ms) and compares it with the
reference run of the same spacing and seed: AB3 at the smallest dt. Per setting it reports

  * the error of the seed mean of v_inf against the seed mean of the references (signed),
  * the mean over seeds of |per-seed v_inf error|, the number of seeds with a positive error,
    and the standard error of the per-seed errors (sd / sqrt(seeds)),
  * the mean over seeds and dominoes of |t_i - t_i(ref)| for the contact-onset times,
  * the largest |tilt - tilt(ref)| of any domino at any 1 ms sample, as a mean over seeds,
  * CPU s per simulated s (cpu_s / sim_time from domino_run's own timer), mean over seeds.

With --check-dt it also runs AB3 at that (finer) step for the spacing and seeds of
--check-spacings / --check-seeds and compares it with the reference the same way: the check
that the reference has converged. A run whose status is not "ok" (blow-up) is marked unstable.
Prints Markdown tables; writes the per-run summaries as JSON and a log-log PNG (one panel per
spacing, one curve per integrator, x = CPU s per simulated s, y = |v_inf error of the seed mean|).
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

FLOOR = 0.03  # % : the plot's floor; errors below it are far below the seed noise
HERE = os.path.dirname(os.path.abspath(__file__))


def run(exe, args):
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run(["nice", "-n", "10", exe, "--quiet", "--json", f.name, "sample_dt=0.001"] + args,
                       check=False, stdout=subprocess.DEVNULL)
        return json.load(open(f.name))


def treatment_args(treatment):
    """The domino_run keys of a contact treatment (the part after ':' in --integrators): an
    overlap model (line, least), onset (onset_correction=midpoint, doc/onset.md), or
    key=value; several joined by '+'."""
    out = []
    for t in filter(None, treatment.split("+")):
        if "=" in t:
            out.append(t)
        elif t == "onset":
            out.append("onset_correction=midpoint")
        else:
            out.append("overlap_model=" + t)
    return out


def compare(r, ref):
    """Per-run summary of r against the reference run ref (same spacing and seed)."""
    out = {"status": r["status"], "v_inf": r["v_inf"], "v_ref": ref["v_inf"],
           "cpu_per_sim_s": r["cpu_s"] / r["sim_time"], "steps": r["steps"]}
    if r["status"] != "ok":
        return out
    out["v_err"] = (r["v_inf"] - ref["v_inf"]) / ref["v_inf"]
    dts = [abs(x - y) for x, y in zip(r["contact_times"], ref["contact_times"]) if x is not None and y is not None]
    out["onset_err_s"] = statistics.mean(dts) if dts else None
    out["onset_missing"] = sum((x is None) != (y is None) for x, y in zip(r["contact_times"], ref["contact_times"]))
    ta, tb = r["tilt"]["t"], ref["tilt"]["t"]
    n = min(len(ta), len(tb))
    assert all(abs(ta[k] - tb[k]) < 1e-9 for k in range(n)), "tilt sample times differ"
    da, db = r["tilt"]["deg"], ref["tilt"]["deg"]
    out["tilt_err_deg"] = max(abs(a - b) for k in range(n) for a, b in zip(da[k], db[k]))
    return out


def summarize(runs):
    ok = [x for x in runs if x["status"] == "ok"]
    s = {"seeds": len(runs), "stable": len(ok) == len(runs),
         "cpu": statistics.mean(x["cpu_per_sim_s"] for x in runs)}
    if not ok or len(ok) < len(runs):
        return s
    e = [x["v_err"] for x in ok]
    vm, vr = statistics.mean(x["v_inf"] for x in ok), statistics.mean(x["v_ref"] for x in ok)
    s.update(v_mean=vm, err_of_mean=(vm - vr) / vr, mean_abs_err=statistics.mean(abs(x) for x in e),
             positive=sum(x > 0 for x in e), se=(statistics.stdev(e) / math.sqrt(len(e)) if len(e) > 1 else 0.0),
             per_seed=e,
             onset_ms=1e3 * statistics.mean(x["onset_err_s"] for x in ok),
             onset_missing=sum(x["onset_missing"] for x in ok),
             tilt_deg=statistics.mean(x["tilt_err_deg"] for x in ok))
    return s


def table(data):
    lines = ["| s | integrator | dt (s) | v_inf mean (m/s) | error of seed mean | mean abs per-seed error | seeds > 0 | SE of per-seed error | mean abs onset error (ms) | largest tilt error (deg) | CPU s per simulated s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(data["summary"], key=lambda k: (float(k.split("|")[0]), k.split("|")[1], float(k.split("|")[2]))):
        sp, integ, dt = key.split("|")
        s = data["summary"][key]
        if not s["stable"]:
            lines.append("| %s | %s | %g | unstable | | | | | | | %.3f |" % (sp, integ, float(dt), s["cpu"]))
            continue
        lines.append("| %s | %s | %g | %.4f | %+.2f%% | %.2f%% | %d/%d | %.2f%% | %.2f%s | %.2f | %.3f |" % (
            sp, integ, float(dt), s["v_mean"], 100 * s["err_of_mean"], 100 * s["mean_abs_err"], s["positive"],
            s["seeds"], 100 * s["se"], s["onset_ms"],
            (" (%d unmatched)" % s["onset_missing"]) if s["onset_missing"] else "", s["tilt_deg"], s["cpu"]))
    return "\n".join(lines)


def compact(data):
    """One row per (integrator, dt), the spacings side by side: error of the seed mean (SE), onset error, CPU."""
    keys = [k.split("|") for k in data["summary"]]
    sps = sorted({float(k[0]) for k in keys})
    combos = sorted({(k[1], float(k[2])) for k in keys})
    h = "| integrator | dt (s) | " + " | ".join("v_inf error s=%g (SE)" % sp for sp in sps) + " | " + \
        " | ".join("onset err s=%g (ms)" % sp for sp in sps) + " | " + " | ".join("CPU s/sim s s=%g" % sp for sp in sps) + " |"
    lines = [h, "|" + "---|" * (2 + 3 * len(sps))]
    for integ, dt in combos:
        ss = [data["summary"].get("%g|%s|%g" % (sp, integ, dt)) for sp in sps]
        if any(x is None for x in ss):
            continue
        if not all(x["stable"] for x in ss):
            lines.append("| %s | %g | unstable |" % (integ, dt))
            continue
        lines.append("| %s | %g | " % (integ, dt) + " | ".join("%+.2f%% (%.2f)" % (100 * x["err_of_mean"], 100 * x["se"]) for x in ss)
                     + " | " + " | ".join("%.2f" % x["onset_ms"] for x in ss) + " | " + " | ".join("%.3f" % x["cpu"] for x in ss) + " |")
    return "\n".join(lines)


def recommend(data, bound=0.005):
    """Fastest (integrator, dt) whose |error of the seed mean| is within bound at every spacing."""
    best = None
    combos = {(k.split("|")[1], float(k.split("|")[2])) for k in data["summary"]}
    for integ, dt in combos:
        ss = [v for k, v in data["summary"].items() if k.split("|")[1] == integ and float(k.split("|")[2]) == dt]
        if dt == data["ref_dt"] or not all(s["stable"] for s in ss):
            continue
        if all(abs(s["err_of_mean"]) <= bound for s in ss):
            cpu = max(s["cpu"] for s in ss)
            if best is None or cpu < best[2]:
                best = (integ, dt, cpu)
    return best


def plot(data, png):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print("no plot: matplotlib does not import (%s)" % e, file=sys.stderr)
        return
    spacings = sorted({float(k.split("|")[0]) for k in data["summary"]})
    integs = sorted({k.split("|")[1] for k in data["summary"]})
    fig, axes = plt.subplots(1, len(spacings), figsize=(4.2 * len(spacings), 3.8), sharey=True, squeeze=False)
    for ax, sp in zip(axes[0], spacings):
        for integ, mk in zip(integs, "osD^v"):
            pts = sorted((float(k.split("|")[2]), v) for k, v in data["summary"].items()
                         if float(k.split("|")[0]) == sp and k.split("|")[1] == integ and v["stable"]
                         and float(k.split("|")[2]) != data["ref_dt"])
            if not pts:
                continue
            x = [v["cpu"] for _, v in pts]
            y = [max(abs(v["err_of_mean"]) * 100, FLOOR) for _, v in pts]
            se2 = [2 * v["se"] * 100 for _, v in pts]
            ax.errorbar(x, y, yerr=[[0] * len(y), se2], marker=mk, capsize=2, lw=1.2, elinewidth=0.6, label=integ,
                        ls="--" if ":" in integ else "-")
            for (dt, _), xx, yy in zip(pts, x, y):
                ax.annotate("%g" % dt, (xx, yy), fontsize=6, xytext=(2, 2), textcoords="offset points")
        ax.axhline(0.5, color="k", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(FLOOR * 0.8, 4)
        ax.set_title("s = %g" % sp)
        ax.set_xlabel("CPU s per simulated s")
        ax.grid(True, which="both", lw=0.3)
    axes[0][0].set_ylabel("|v_inf error of seed mean| (%)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Run time against error (ref: AB3 dt = %g s, %d seeds; dashed: 0.5%%; bars: +2 SE of the per-seed errors; below %g%% drawn at %g%%)"
                 % (data["ref_dt"], data["seeds"], FLOOR, FLOOR), fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote %s" % png, file=sys.stderr)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--exe", default=os.path.join(HERE, "..", "build", "devel", "lib", "domino_sim", "domino_run"))
    p.add_argument("--seeds", type=int, default=4)
    p.add_argument("--spacings", default="1.0,1.8,2.6")
    p.add_argument("--dts", default="1e-5,2.5e-5,5e-5,1e-4,2e-4", help="the smallest is the reference (AB3)")
    p.add_argument("--integrators", default="ab3,verlet,euler",
                   help="integrator or integrator:treatment, a contact treatment not run at the reference dt: "
                        "an overlap_model (ab3:line), onset (onset_correction=midpoint) or key=value, '+'-joined")
    p.add_argument("--check-dt", type=float, default=5e-6)
    p.add_argument("--check-spacings", default="1.8")
    p.add_argument("--check-seeds", default="1,2,3,4")
    p.add_argument("--out", default=os.path.join(HERE, "runtime_vs_error.json"))
    p.add_argument("--png", default=os.path.join(HERE, "..", "doc", "accuracy_runtime.png"))
    p.add_argument("--from", dest="load", help="read the per-run JSON of an earlier sweep instead of running")
    p.add_argument("extra", nargs="*", help="key=value for every run")
    a = p.parse_args()
    if a.load:
        data = json.load(open(a.load))
    else:
        dts = sorted(float(x) for x in a.dts.split(","))
        ref_dt = dts[0]
        data = {"ref_dt": ref_dt, "seeds": a.seeds, "extra": a.extra, "runs": {}, "check": []}
        for sp in [float(x) for x in a.spacings.split(",")]:
            for seed in range(1, a.seeds + 1):
                base = ["spacing_ratio=%g" % sp, "seed=%d" % seed] + a.extra
                ref = run(a.exe, base + ["integrator=ab3", "dt=%g" % ref_dt])
                assert ref["status"] == "ok", "reference run failed"
                for integ in a.integrators.split(","):
                    name, _, treatment = integ.partition(":")
                    for dt in dts:
                        if treatment and dt == ref_dt:
                            continue  # a contact-treatment variant is not run at the reference step
                        r = ref if (integ == "ab3" and dt == ref_dt) else \
                            run(a.exe, base + ["integrator=" + name, "dt=%g" % dt] + treatment_args(treatment))
                        data["runs"].setdefault("%g|%s|%g" % (sp, integ, dt), []).append(dict(compare(r, ref), seed=seed))
                if a.check_dt and sp in [float(x) for x in a.check_spacings.split(",")] \
                        and str(seed) in a.check_seeds.split(","):
                    r = run(a.exe, base + ["integrator=ab3", "dt=%g" % a.check_dt])
                    data["check"].append(dict(compare(r, ref), seed=seed, spacing=sp, dt=a.check_dt))
                print("s = %g seed %d done" % (sp, seed), file=sys.stderr)
        data["summary"] = {k: summarize(v) for k, v in data["runs"].items()}
        json.dump(data, open(a.out, "w"), indent=1)
    print(table(data))
    print("\nThe same, the spacings side by side:\n")
    print(compact(data))
    if data.get("check"):
        c = data["check"]
        print("\nConverged reference: AB3 at dt = %g s against the reference (dt = %g s), same seed:" % (c[0]["dt"], data["ref_dt"]))
        print("\n| s | seed | v_inf (dt = %g) | v_inf (ref) | error | mean abs onset error (ms) | largest tilt error (deg) | CPU s per simulated s |" % c[0]["dt"])
        print("|---|---|---|---|---|---|---|---|")
        for sp in sorted({x["spacing"] for x in c}):
            cs = [x for x in c if x["spacing"] == sp]
            for x in cs:
                print("| %g | %d | %.4f | %.4f | %+.2f%% | %.2f | %.2f | %.3f |" % (
                    sp, x["seed"], x["v_inf"], x["v_ref"], 100 * x["v_err"], 1e3 * x["onset_err_s"], x["tilt_err_deg"],
                    x["cpu_per_sim_s"]))
            m = summarize(cs)
            print("| %g | **mean** | %.4f | %.4f | %+.2f%% (SE %.2f%%, %d/%d > 0) | %.2f | %.2f | %.3f |" % (
                sp, m["v_mean"], statistics.mean(x["v_ref"] for x in cs), 100 * m["err_of_mean"], 100 * m["se"],
                m["positive"], m["seeds"], m["onset_ms"], m["tilt_deg"], m["cpu"]))
    best = recommend(data)
    if best:
        print("\nRecommended: %s at dt = %g s (largest CPU s per simulated s over the spacings %.3f)" % best)
    else:
        print("\nNo setting stays within 0.5% at every spacing.")
    plot(data, a.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
