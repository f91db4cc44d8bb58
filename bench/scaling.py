#!/usr/bin/python3
"""How the cost of a run scales with the number of dominoes N.

    /usr/bin/python3 bench/scaling.py --bin [LABEL=]PATH [--bin ...] [--counts 30,300,3000,30000,100000]
        [--repeat 3] [--repeat-large 1] [--skip-off] [--t-end 1.0] [--timeout 900] [--markdown]

For every N it runs domino_run (the batch tool, no ROS) on the default scene (spacing_ratio 1.8,
squareness 7) for t_end simulated seconds with --json to a temp file, as in real use (the JSON
holds a tilt series of N values per sample, so its size counts). Runs are sequential, never
parallel; with several --bin they are interleaved (for each N and repetition every binary in
turn), so before/after ratios come from the same machine state. Per (binary, N) it quotes the
median over the repetitions (--repeat, or --repeat-large for N >= 30000) of:
  CPU s per simulated s   cpu_s / sim_time from the JSON (process CPU of the stepping loop)
  ratio                   that, over the same binary's value at the smallest N
  real-time factor        sim_time / wall_s from the JSON
  front                   highest domino the wave reached
  peak RSS                ru_maxrss of that child from os.wait4 (KiB on Linux), also per domino;
                          "<=" marks a value not above this script's own peak (~14 MB), which a
                          child's ru_maxrss cannot go below: then it is only an upper bound
The plain table also shows the child's whole CPU time (rusage, includes setup and JSON writing)
and the JSON size. --skip-off runs sleep=false instead (every body every step, cost ~ N), with
t_end = max(0.01, min(t_end, 600/N)) s so a run stays under ~1 min; still quoted per simulated s.
A child that fails or times out is reported in its row, not raised.
"""
import argparse
import datetime
import json
import os
import platform
import re
import shlex
import statistics
import subprocess
import sys
import tempfile
import threading
import time


SCALAR = re.compile(rb'"(cpu_s|front|sim_time|wall_s|status)":\s*("[^"]*"|[-+0-9.eE]+)')


def scalars(path):
    """Top-level scalars of the result JSON, scanned in 1 MB chunks. Not json.load: at 100,000
    dominoes the tilt series alone is ~10^8 numbers (GBs as Python objects), and a child's
    ru_maxrss starts at its parent's peak RSS (fork copies the high-water mark), so this
    process must stay small or it would inflate every later measurement."""
    found, tail = {}, b""
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            buf = tail + chunk
            for m in SCALAR.finditer(buf):
                if m.end() < len(buf):  # a match touching the end may be cut; it comes again
                    found[m[1].decode()] = json.loads(m[2])
            tail = buf[-64:]
    return found


def own_hwm():
    """This process's peak RSS in bytes: the floor of any child's ru_maxrss."""
    with open("/proc/self/status") as f:
        return next(int(l.split()[1]) * 1024 for l in f if l.startswith("VmHWM"))


def run_one(path, args, timeout):
    """One child run; returns a dict of measurements or {'error': ...}."""
    fd, out = tempfile.mkstemp(prefix="scaling_", suffix=".json")
    os.close(fd)
    err = tempfile.TemporaryFile()
    try:
        floor = own_hwm()
        try:
            p = subprocess.Popen([path, "--quiet", "--json", out] + args,
                                 stdout=subprocess.DEVNULL, stderr=err)
        except OSError as e:
            return {"error": "cannot start: %s" % e.strerror}
        timer = threading.Timer(timeout, p.kill)
        timer.start()
        t0 = time.monotonic()
        _, status, ru = os.wait4(p.pid, 0)   # rusage of this child only
        wall = time.monotonic() - t0
        timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
        if wall >= timeout and p.returncode < 0:
            return {"error": "timeout after %g s" % timeout}
        if p.returncode != 0:
            err.seek(0)
            tail = err.read().decode(errors="replace").strip().splitlines()[-1:] or [""]
            return {"error": ("exit %d %s" % (p.returncode, tail[0][:60])).strip()}
        d = scalars(out)
        if len(d) < 5 or not d["sim_time"]:
            return {"error": "JSON lacks %s" % sorted({"cpu_s", "front", "sim_time", "wall_s", "status"} - set(d))}
        sim, rss = d["sim_time"], ru.ru_maxrss * 1024.0
        return {"cpu": d["cpu_s"] / sim, "rtf": sim / d["wall_s"], "front": d["front"], "rss": rss,
                "floor": rss <= floor + 65536, "proc_cpu": ru.ru_utime + ru.ru_stime,
                "json": os.path.getsize(out), "status": d["status"]}
    finally:
        err.close()
        os.unlink(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", action="append", required=True, metavar="[LABEL=]PATH")
    ap.add_argument("--counts", default="30,300,3000,30000,100000")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--repeat-large", type=int, default=1, help="repetitions for N >= 30000")
    ap.add_argument("--skip-off", action="store_true", help="sleep=false (every body every step)")
    ap.add_argument("--t-end", type=float, default=1.0)
    ap.add_argument("--timeout", type=float, default=900.0)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    bins = [(b.split("=", 1) if "=" in b else (os.path.basename(b), b)) for b in a.bin]
    counts = sorted(int(c) for c in a.counts.split(","))
    cmd = " ".join(shlex.quote(x) for x in ["/usr/bin/python3"] + sys.argv)
    load0 = os.getloadavg()

    def t_end(n):
        return max(0.01, min(a.t_end, 600.0 / n)) if a.skip_off else a.t_end

    runs = {(lab, n): [] for lab, _ in bins for n in counts}
    for n in counts:
        args = ["count=%d" % n, "spacing_ratio=1.8", "squareness=7", "t_end=%g" % t_end(n)]
        args += ["sleep=false"] if a.skip_off else []
        for _ in range(a.repeat_large if n >= 30000 else a.repeat):
            for lab, path in bins:
                r = run_one(path, args, a.timeout)
                runs[(lab, n)].append(r)
                print("# %s N=%d: %s" % (lab, n, r.get("error") or "%.3f CPU s/sim s, %.0f MB"
                                         % (r["cpu"], r["rss"] / 1e6)), file=sys.stderr, flush=True)
    load1 = os.getloadavg()

    mode = "sleep=false (skipping of resting bodies off)" if a.skip_off else "sleep=true (default)"
    head = "%s, t_end per count: %s" % (mode, ", ".join("N=%d: %g s" % (n, t_end(n)) for n in counts))
    cols = ["count", "binary", "CPU s per simulated s", "ratio to smallest count", "real-time factor",
            "front", "peak RSS (MB)", "bytes per domino"]
    rows, base = [], {}
    for n in counts:
        for lab, _ in bins:
            rs = runs[(lab, n)]
            ok = [r for r in rs if "error" not in r]
            if not ok:
                rows.append([str(n), lab, "FAILED: " + rs[0]["error"]] + [""] * 8)
                continue
            med = lambda k: statistics.median(r[k] for r in ok)
            base.setdefault(lab, med("cpu") if n == counts[0] else None)
            le = "<=" if any(r["floor"] for r in ok) else ""  # RSS not above this process's own peak
            bad = sorted({r["status"] for r in ok} - {"ok"})
            rows.append([str(n), lab, "%.4f" % med("cpu"),
                         "%.2f" % (med("cpu") / base[lab]) if base[lab] else "-", "%.3f" % med("rtf"),
                         "%d" % med("front") + (" (%s)" % ",".join(bad) if bad else ""),
                         le + "%.1f" % (med("rss") / 1e6), le + "%.0f" % (med("rss") / n),
                         "%.2f" % med("proc_cpu"), "%.1f" % (med("json") / 1e6), "%d/%d" % (len(ok), len(rs))])
    print(head)
    short = ["count", "binary", "CPU/sim s", "ratio", "RTF", "front", "RSS MB", "B/domino",
             "process CPU s", "JSON MB", "runs"]  # the last three: plain table only
    w = [max(map(len, col)) for col in zip(short, *[r if r[3] else r[:2] + short[2:] for r in rows])]
    for r in [short] + rows:
        print("  ".join(x.rjust(k) for x, k in zip(r, w)) if r[3] else "  ".join(r[:3]))
    if a.markdown:
        print("\n| " + " | ".join(cols) + " |\n" + "|---" * len(cols) + "|")
        for r in rows:
            print("| " + " | ".join(r[:len(cols)]) + " |")
        print()
    ld = lambda l: "%.2f %.2f %.2f" % l
    print("`%s` — %s, %s, %d cores; %s; load average (1/5/15 min) before %s, after %s" % (
        cmd, datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), platform.node(), os.cpu_count(),
        head, ld(load0), ld(load1)))
    return 0 if all(r[2][:6] != "FAILED" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
