#!/usr/bin/python3
"""Side by side (issue 7): our batch tool, LIGGGHTS (superquadric DEM) and Bullet (boxes) on the
paper scene, interleaved A B A B on this machine; CPU time ratios, v_inf and per-domino speed
scatter against our converged reference.

    /usr/bin/python3 bench/peers/run_peers.py [--rounds 3] [--spacings 1.8] [--markdown]
        [--liggghts /tmp/lgbuild/liggghts] [--domino-lg ../shared/peers/liggghts/domino_lg.py]
        [--bullet build/devel/lib/domino_sim/bullet_dominoes] [--exe .../domino_run]
        [--ours-extra "integrator=verlet dt=2e-4"] [--reference compute|sweep] [--out FILE.json]

Build first: `build_pkg --target bench_peers` (domino_run and bullet_dominoes) and, for LIGGGHTS,
`bash ../shared/peers/liggghts/build.sh`. A peer whose binary is missing is skipped with a message.

The scene (../shared/peers/README.md): 30 dominoes 7.7 x 21.9 x 43.2 mm, 631 kg/m3, gap s T,
mu 0.11 domino-domino and 0.90 floor, domino 1 spun at 10 rad/s about its leading bottom edge,
1.5 s simulated. Touch time t_i: first contact of dominoes i and i+1; V_i = 2 pitch /
(t_(i+1) - t_(i-1)), pitch = (s + 1) T; V_inf = mean of V_i over i = 15..28. This script
recomputes V_i and V_inf from each engine's touch times with that one definition (and checks
them against the engine's own v_inf).

Per spacing:
  1. the converged reference (--reference compute, the default): our batch tool, AB3 at
     dt = 1e-5 s, seeds 1..--ref-seeds (8), and once without placement noise (the peers have
     none); or (--reference sweep) the v_inf seed mean stored in bench/runtime_vs_error.json
     (no per-domino speeds there).
  2. LIGGGHTS once with a contact dump every step (cevery=1), for its touch times: dumping
     slows it down, so this run is not timed.
  3. --rounds rounds, each running every engine once in the same order (A B C A B C ...):
     ours at the paper setting (the tool's defaults: AB3, dt = 5e-5 s; seed = the round number),
     ours at each --ours-extra setting, LIGGGHTS without dumps (every=30000, for timing), Bullet
     (1/240 s, --bullet-iters iterations; its touch times come from the same runs).

CPU time is the child's own (os.wait4 rusage, user + system, including the children it waited
for): the whole process for every engine (start-up, input, output). For LIGGGHTS the child is
domino_lg.py, so its Python start-up and input writing count too (a few hundredths of a second).
The tool-reported time is kept as well: domino_run's cpu_s (the stepping loop), LIGGGHTS'
cpu_proc (the liggghts process alone, measured by domino_lg.py) and Bullet's cpu_s (the
stepping loop). Reported per engine: the median over the rounds, the real-time factor
1.5 s / CPU and the ratio to ours at the paper setting.

Speeds: v_inf (the mean over the runs; the peers are deterministic), its error against the
reference's seed mean (and, for our rows, the paired error against the reference runs of the
same seeds), the per-domino scatter sd and max |V_i / V_inf - 1| over i = 15..28 (mean of the
sd, largest max over the runs), and the rms over i = 15..28 of V_i / V_i(ref) - 1 per domino:
our rows against the reference run of the same seed, the peers (whose rows have no placement
noise) against the reference run without placement noise.
"""
import argparse
import datetime
import json
import math
import os
import platform
import shlex
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
T = 0.0077
FIRST = 15            # V_inf over dominoes FIRST .. n-2 (1-based)
TEND = 1.5


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------- speeds
def clean_times(ts):
    """touch times as floats, None where missing (LIGGGHTS marks a missing touch with -1)"""
    return [None if (t is None or t < 0) else float(t) for t in ts]


def wave_speeds(ts, pitch):
    """V_i for 1-based i = 1 .. n-1 at index i-1 (None where undefined), as domino_run's speeds[]"""
    v = [None] * len(ts)
    for k in range(1, len(ts) - 1):
        a, b = ts[k - 1], ts[k + 1]
        if a is not None and b is not None and b > a:
            v[k] = 2.0 * pitch / (b - a)
    return v


def v_inf(v):
    n = len(v) + 1
    sel = [v[i - 1] for i in range(FIRST, n - 1)]
    return None if not sel or any(x is None for x in sel) else statistics.mean(sel)


def scatter(v):
    """sd and max abs of V_i / V_inf - 1 over i = FIRST .. n-2"""
    vi = v_inf(v)
    if vi is None:
        return None, None
    r = [v[i - 1] / vi - 1.0 for i in range(FIRST, len(v))]
    return statistics.stdev(r), max(abs(x) for x in r)


def rms_vs(v, vref):
    if vref is None or v_inf(v) is None:
        return None
    r = [v[i - 1] / vref[i - 1] - 1.0 for i in range(FIRST, len(v))]
    return math.sqrt(sum(x * x for x in r) / len(r))


def analyse(times, pitch, own_vinf=None, what=""):
    ts = clean_times(times)
    v = wave_speeds(ts, pitch)
    vi = v_inf(v)
    if own_vinf is not None and vi is not None and abs(vi - own_vinf) > 1e-6 * abs(own_vinf):
        log("warning: %s: v_inf recomputed %.6f, the engine says %.6f" % (what, vi, own_vinf))
    sd, mx = scatter(v)
    return {"t_touch": ts, "speeds": v, "v_inf": vi, "sd": sd, "max": mx, "ntouch": sum(t is not None for t in ts)}


# ---------------------------------------------------------------------------- children
def run_child(cmd, cwd=None):
    """Run cmd; its stdout, exit code, CPU (user + system of it and its waited-for children,
    from os.wait4) and wall time."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        load0 = os.getloadavg()[0]
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=err, cwd=cwd)
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)  # already reaped
        out.seek(0)
        err.seek(0)
        return {"cmd": cmd, "rc": p.returncode, "stdout": out.read().decode(), "stderr": err.read().decode()[-3000:],
                "cpu": ru.ru_utime + ru.ru_stime, "wall": wall, "load1": load0}


def run_ours(a, sp, args):
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        r = run_child([a.exe, "--quiet", "--json", f.name, "spacing_ratio=%g" % sp] + args)
        if r["rc"] != 0:
            raise RuntimeError("domino_run %s failed (rc %d): %s" % (" ".join(args), r["rc"], r["stderr"]))
        j = json.load(open(f.name))
    if j["status"] != "ok":
        raise RuntimeError("domino_run %s: status %s" % (" ".join(args), j["status"]))
    res = analyse(j["contact_times"], j["pitch"], j["v_inf"], "domino_run " + " ".join(args))
    res.update(cpu=r["cpu"], wall=r["wall"], load1=r["load1"], tool_cpu=j["cpu_s"], steps=j["steps"],
               params={k: j["params"][k] for k in ("integrator", "dt", "seed", "position_noise", "mass_model")})
    return res


def run_liggghts(a, sp, keys):
    out = tempfile.mkdtemp(prefix="peers_lg_")
    cmd = ["/usr/bin/python3", a.domino_lg, "lmp=" + a.liggghts, "s=%g" % sp, "out=" + out] + keys
    r = run_child(cmd)
    if r["rc"] != 0:
        raise RuntimeError("domino_lg.py failed (rc %d): %s %s" % (r["rc"], r["stdout"][-2000:], r["stderr"]))
    j = json.loads(r["stdout"].strip().splitlines()[-1])
    pitch = (sp + 1.0) * T
    res = analyse(j["t_touch"], pitch, None)
    res.update(cpu=r["cpu"], wall=r["wall"], load1=r["load1"], tool_cpu=j["cpu_proc"], wall_loop=j["wall_loop"],
               steps=j["steps"], own_vinf=j["vinf"], mass=j["mass"], max_drift_y_mm=j.get("max_drift_y_mm"))
    subprocess.run(["rm", "-rf", out])
    return res


def run_bullet(a, sp, args):
    r = run_child([a.bullet, "s=%g" % sp] + args)
    if r["rc"] != 0:
        raise RuntimeError("bullet_dominoes failed (rc %d): %s" % (r["rc"], r["stderr"]))
    j = json.loads(r["stdout"].strip().splitlines()[-1])
    res = analyse(j["t_touch"], j["pitch"], j["v_inf"], "bullet")
    interp = analyse(j["t_touch_interp"], j["pitch"], j["v_inf_interp"], "bullet (interpolated onsets)")
    res.update(cpu=r["cpu"], wall=r["wall"], load1=r["load1"], tool_cpu=j["cpu_s"], steps=j["steps"],
               engine=j["engine"], precision=j["precision"], margin=j["margin"], max_abs_y_mm=j["max_abs_y_mm"],
               interp=interp)
    return res


# ---------------------------------------------------------------------------- reference
def reference(a, sp):
    if a.reference == "sweep":
        d = json.load(open(a.ref_json))
        key = "%g|ab3|%g" % (sp, d["ref_dt"])
        if key not in d["summary"]:
            raise RuntimeError("%s has no reference for s = %g" % (a.ref_json, sp))
        runs = d["runs"][key]
        vs = [x["v_inf"] for x in sorted(runs, key=lambda x: x["seed"])]
        return {"source": a.ref_json, "dt": d["ref_dt"], "seeds": len(vs), "v_seed": vs,
                "v_inf": statistics.mean(vs), "seed_sd": statistics.stdev(vs), "speeds": None, "runs": []}
    runs = []
    for seed in range(1, a.ref_seeds + 1):
        runs.append(run_ours(a, sp, ["integrator=ab3", "dt=%g" % a.ref_dt, "seed=%d" % seed]))
    n1 = len(runs[0]["speeds"])
    vref = [statistics.mean(r["speeds"][i] for r in runs) if all(r["speeds"][i] is not None for r in runs) else None
            for i in range(n1)]
    vs = [r["v_inf"] for r in runs]
    ref = {"source": "computed", "dt": a.ref_dt, "seeds": len(runs), "v_seed": vs, "v_inf": statistics.mean(vs),
           "seed_sd": statistics.stdev(vs) if len(vs) > 1 else 0.0, "speeds": vref, "runs": runs}
    ref["quiet"] = run_ours(a, sp, ["integrator=ab3", "dt=%g" % a.ref_dt, "position_noise=0"])
    # the stored sweep, when it has this spacing: same tool, same seeds, so it should agree
    try:
        d = json.load(open(a.ref_json))
        st = [x["v_inf"] for x in sorted(d["runs"]["%g|ab3|%g" % (sp, a.ref_dt)], key=lambda x: x["seed"])]
        if len(st) >= len(vs):
            ref["sweep_v_inf"] = statistics.mean(st[:len(vs)])
    except (OSError, KeyError, ValueError):
        pass
    return ref


# ---------------------------------------------------------------------------- summary
def summarize(name, runs, ref, ours_cpu=None, seeds=None):
    ok = [r for r in runs if r["v_inf"] is not None]
    s = {"name": name, "runs": len(runs), "cpu": statistics.median(r["cpu"] for r in runs),
         "cpu_all": [r["cpu"] for r in runs],
         "tool_cpu": statistics.median(r["tool_cpu"] for r in runs) if runs[0].get("tool_cpu") is not None else None,
         "v_inf": statistics.mean(r["v_inf"] for r in ok) if ok else None,
         "v_all": [r["v_inf"] for r in runs],
         "sd": statistics.mean(r["sd"] for r in ok) if ok else None,
         "max": max(r["max"] for r in ok) if ok else None,
         "ntouch": min(r["ntouch"] for r in runs)}
    s["rtf"] = TEND / s["cpu"]
    s["ratio"] = s["cpu"] / ours_cpu if ours_cpu else None
    if s["v_inf"] is not None:
        s["err"] = s["v_inf"] / ref["v_inf"] - 1.0
        # per domino: ours against the reference run of the same seed, the peers (no placement
        # noise) against the reference run without noise
        if seeds and ref.get("runs") and all(k <= len(ref["runs"]) for k in seeds):
            s["rms_ref"] = statistics.mean(rms_vs(r["speeds"], ref["runs"][r["params"]["seed"] - 1]["speeds"]) for r in ok)
        elif not seeds and ref.get("quiet"):
            s["rms_ref"] = statistics.mean(rms_vs(r["speeds"], ref["quiet"]["speeds"]) for r in ok)
        if seeds and ref.get("v_seed"):
            paired = statistics.mean(ref["v_seed"][k - 1] for k in seeds if k <= len(ref["v_seed"]))
            s["paired_err"] = s["v_inf"] / paired - 1.0
            s["seeds"] = seeds
    return s


def fmt(x, f, none="-"):
    return none if x is None else f % x


def pct(x, f="%+.2f%%"):
    return "-" if x is None else f % (100 * x)


def table(results):
    h = ("| s | engine (shape), setting | runs | CPU s, median (process) | CPU s, tool-reported | real-time factor (CPU) "
         "| CPU / ours (paper setting) | v_inf (m/s) | v_inf error vs ref | sd V_i/V_inf-1 (15..28) | max abs | rms V_i vs ref V_i |")
    lines = [h, "|" + "---|" * 12]
    for res in results:
        sp, ref = res["s"], res["ref"]
        src = "ours AB3 dt = %g s, %d seeds (ref)" % (ref["dt"], ref["seeds"]) if ref["source"] == "computed" else \
              "ref: AB3 dt = %g s, %d seeds, from %s" % (ref["dt"], ref["seeds"], os.path.basename(ref["source"]))
        rs = ref.get("summary")
        lines.append("| %g | %s | %s | %s | %s | %s | | %.4f (seed sd %.4f) | 0 | %s | %s | |" % (
            sp, src, fmt(rs and rs["runs"], "%d"), fmt(rs and rs["cpu"], "%.3f"), fmt(rs and rs["tool_cpu"], "%.3f"),
            fmt(rs and rs["rtf"], "%.2f"), ref["v_inf"], ref["seed_sd"], pct(rs and rs["sd"], "%.2f%%"),
            pct(rs and rs["max"], "%.2f%%")))
        if ref.get("quiet"):
            q = ref["quiet"]
            lines.append("| %g | ours AB3 dt = %g s, no placement noise (ref of the peers' per-domino speeds) | 1 | %.3f | %.3f | %.2f | | %.4f | %s | %s | %s | |" % (
                sp, ref["dt"], q["cpu"], q["tool_cpu"], TEND / q["cpu"], q["v_inf"], pct(q["v_inf"] / ref["v_inf"] - 1),
                pct(q["sd"], "%.2f%%"), pct(q["max"], "%.2f%%")))
        for s in res["rows"]:
            err = pct(s.get("err"))
            if s.get("paired_err") is not None:
                err += " (paired %s, seeds %s)" % (pct(s["paired_err"]), ",".join(map(str, s["seeds"])))
            if s["ntouch"] < 29:
                err += " (%d touches)" % s["ntouch"]
            lines.append("| %g | %s | %d | %.3f | %s | %.1f | %s | %s | %s | %s | %s | %s |" % (
                sp, s["name"], s["runs"], s["cpu"], fmt(s["tool_cpu"], "%.3f"), s["rtf"], fmt(s["ratio"], "%.2f"),
                fmt(s["v_inf"], "%.4f"), err, pct(s["sd"], "%.2f%%"), pct(s["max"], "%.2f%%"),
                pct(s.get("rms_ref"), "%.2f%%")))
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    dev = os.path.join(ROOT, "build", "devel", "lib", "domino_sim")
    p.add_argument("--rounds", type=int, default=3, help="A B A B rounds (default 3)")
    p.add_argument("--spacings", default="1.8", help="comma-separated s = gap / T (e.g. 1.0,1.8,2.6)")
    p.add_argument("--exe", default=os.path.join(dev, "domino_run"))
    p.add_argument("--bullet", default=os.path.join(dev, "bullet_dominoes"))
    p.add_argument("--bullet-iters", type=int, default=10)
    p.add_argument("--bullet-args", action="append", default=None,
                   help="key=value words for bullet_dominoes, one Bullet row each (repeatable; default one row "
                        "with Bullet's defaults, ''; e.g. --bullet-args '' --bullet-args restitution=0.54)")
    p.add_argument("--liggghts", default="/tmp/lgbuild/liggghts", help="the LIGGGHTS binary (build.sh writes it here)")
    p.add_argument("--domino-lg", default=os.path.join(ROOT, "..", "shared", "peers", "liggghts", "domino_lg.py"))
    p.add_argument("--lg-args", default="blk=7 dt=5e-5 stiff=paper mass=sq",
                   help="key=value for domino_lg.py (default: [7 7 7], the paper's step and pair stiffness, "
                        "superquadric mass as domino_run's default mass_model)")
    p.add_argument("--ours-extra", action="append", default=None,
                   help="an extra setting of ours as key=value words (repeatable; default: the recommended "
                        "'integrator=verlet dt=2e-4'; pass '' for none)")
    p.add_argument("--reference", choices=["compute", "sweep"], default="compute")
    p.add_argument("--ref-seeds", type=int, default=8)
    p.add_argument("--ref-dt", type=float, default=1e-5)
    p.add_argument("--ref-json", default=os.path.join(ROOT, "bench", "runtime_vs_error.json"))
    p.add_argument("--no-liggghts", action="store_true")
    p.add_argument("--no-bullet", action="store_true")
    p.add_argument("--out", help="write all runs and summaries as JSON")
    p.add_argument("--markdown", action="store_true", help="print a Markdown section for BENCHMARKS.md")
    a = p.parse_args()
    extras = [x for x in (a.ours_extra if a.ours_extra is not None else ["integrator=verlet dt=2e-4"]) if x.strip()]
    spacings = [float(x) for x in a.spacings.split(",")]

    if not os.access(a.exe, os.X_OK):
        sys.exit("run_peers: no batch tool at %s (build_pkg --target bench_peers)" % a.exe)
    notes = []
    use_lg = not a.no_liggghts
    if use_lg and not os.access(a.liggghts, os.X_OK):
        notes.append("LIGGGHTS skipped: no executable at %s (bash ../shared/peers/liggghts/build.sh builds it, "
                     "or pass --liggghts PATH)" % a.liggghts)
        use_lg = False
    if use_lg and not os.path.isfile(a.domino_lg):
        notes.append("LIGGGHTS skipped: no domino_lg.py at %s (pass --domino-lg PATH)" % a.domino_lg)
        use_lg = False
    use_bt = not a.no_bullet
    if use_bt and not os.access(a.bullet, os.X_OK):
        notes.append("Bullet skipped: no executable at %s (apt-get install libbullet-dev, then "
                     "build_pkg --target bench_peers)" % a.bullet)
        use_bt = False
    for n_ in notes:
        log(n_)
    lg_keys = a.lg_args.split()
    bt_variants = a.bullet_args if a.bullet_args is not None else [""]

    uptime0 = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    started = datetime.datetime.now().strftime("%Y-%m-%d %H:%M")
    results = []
    for sp in spacings:
        log("s = %g: reference (%s)" % (sp, a.reference))
        ref = reference(a, sp)
        if ref["runs"]:
            ref["summary"] = summarize("ref", ref["runs"], ref)
        if "sweep_v_inf" in ref:
            log("  reference v_inf %.6f; bench/runtime_vs_error.json, same seeds: %.6f" % (ref["v_inf"], ref["sweep_v_inf"]))
        lg_acc = None
        if use_lg:
            log("s = %g: LIGGGHTS with contact dumps (touch times)" % sp)
            lg_acc = run_liggghts(a, sp, lg_keys + ["every=30000", "cevery=1"])
        engines = [("ours", "ours, paper setting (AB3, dt = 5e-5 s)", [])]
        engines += [("ours", "ours, " + x, x.split()) for x in extras]
        if use_lg:
            engines.append(("lg", "LIGGGHTS 3.8 superquadric [7 7 7], Verlet, dt = 5e-5 s (%s)" % a.lg_args,
                            lg_keys + ["every=30000"]))
        if use_bt:
            for v in bt_variants:
                kv = dict([("iters", str(a.bullet_iters)), ("restitution", "0")] + [tuple(w.split("=", 1)) for w in v.split()])
                label = "Bullet boxes, 1/240 s, %s iterations, restitution %s%s" % (
                    kv.pop("iters"), kv["restitution"], " (Bullet's default)" if kv.pop("restitution") == "0" else "")
                label += "".join(", %s=%s" % x for x in kv.items())
                engines.append(("bt", label, ["iters=%d" % a.bullet_iters] + v.split()))
        runs = {name: [] for _, name, _ in engines}
        for rnd in range(1, a.rounds + 1):
            for kind, name, args in engines:
                if kind == "ours":
                    r = run_ours(a, sp, args + ["seed=%d" % rnd])
                elif kind == "lg":
                    r = run_liggghts(a, sp, args)
                    r.update({k: lg_acc[k] for k in ("t_touch", "speeds", "v_inf", "sd", "max", "ntouch")})
                else:
                    r = run_bullet(a, sp, args)
                runs[name].append(r)
                log("s = %g round %d: %-60s CPU %.3f s  v_inf %s" % (sp, rnd, name[:60], r["cpu"], fmt(r["v_inf"], "%.4f")))
        paper = engines[0][1]
        ours_cpu = statistics.median(r["cpu"] for r in runs[paper])
        rows = []
        for kind, name, _ in engines:
            # our rows sample the placement noise by seed (paired with the reference's seeds),
            # unless the setting turns it off (then they are compared as the peers are)
            noisy = kind == "ours" and all(r["params"]["position_noise"] > 0 for r in runs[name])
            seeds = list(range(1, a.rounds + 1)) if noisy else None
            rows.append(summarize(name, runs[name], ref, ours_cpu, seeds))
            if kind == "bt":
                ir = [dict(r["interp"], cpu=r["cpu"], tool_cpu=r["tool_cpu"]) for r in runs[name]]
                rows.append(summarize(name + ", touch times interpolated between steps (same runs)", ir, ref, ours_cpu))
        for s in rows:
            if len(set(round(v, 9) for v in s["v_all"] if v is not None)) > 1 and not s["name"].startswith("ours"):
                notes.append("%s at s = %g: v_inf differed between rounds: %s" % (s["name"], sp, s["v_all"]))
        if use_lg:
            notes.append("LIGGGHTS at s = %g: touch times from one run with a contact dump every step (untimed, CPU %.2f s); "
                         "the timed runs dump nothing" % (sp, lg_acc["cpu"]))
        if "sweep_v_inf" in ref:
            notes.append("reference at s = %g: v_inf %.6f; bench/runtime_vs_error.json has %.6f for the same seeds (%+.3f%%)"
                         % (sp, ref["v_inf"], ref["sweep_v_inf"], 100 * (ref["v_inf"] / ref["sweep_v_inf"] - 1)))
        results.append({"s": sp, "ref": ref, "rows": rows, "runs": runs, "lg_accuracy": lg_acc})
    uptime1 = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()

    cmd = "/usr/bin/python3 bench/peers/run_peers.py " + " ".join(shlex.quote(x) for x in sys.argv[1:])
    tab = table(results)
    if a.markdown:
        print("Command: `%s`  " % cmd)
        print("Run %s on %s (%s, %d cores); load before: `%s`; after: `%s`.\n" % (
            started, platform.node(), platform.processor() or platform.machine(), os.cpu_count(), uptime0, uptime1))
    print(tab)
    if notes:
        print()
        for n_ in notes:
            print("- " + n_)
    if a.out:
        def strip(o):
            if isinstance(o, dict):
                return {k: strip(v) for k, v in o.items() if k not in ("stdout",)}
            if isinstance(o, list):
                return [strip(v) for v in o]
            return o
        json.dump(strip({"command": cmd, "date": started, "uptime_before": uptime0, "uptime_after": uptime1,
                         "results": results, "notes": notes}), open(a.out, "w"), indent=1)
        log("wrote %s" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
