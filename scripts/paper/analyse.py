#!/usr/bin/python3
"""Figures, numbers and REPRODUCTION.md from the runs of scripts/reproduce_paper.sh.

Usage: analyse.py OUT [--runs-wall SECONDS] [--report REPRODUCTION.md] [--figures-copy DIR]
Reads OUT/manifest.json and the per-run JSON under OUT/runs, writes OUT/figures/*.png and
OUT/summary.json; with --report also the Markdown report (and the figures copied to DIR).

Definitions (per run; domino numbers i are 1-based, N = 30):
- V_i: the batch tool's speeds[] (propagation speed of the front, 2 pitches over t_(i+1) - t_(i-1)),
  V_i(2 lambda): speeds_2lambda[] = V_i s / (s + 1), the paper's literal "distance of 2 lambda".
- steady speed: the batch tool's v_inf, the mean of V_i over i = 15..N-2; mean and sd over runs.
- dominoes until steady: on the mean curve over runs, the first domino i from which every later
  mean V_j (j <= N-2) stays within TOL of the steady speed.
- inclined angle: 90 deg minus the tilt, against the time since the domino was first struck,
  dominoes 11..20 of every run (100 dominoes for 10 runs, as the paper).
- transverse slip: |y_end - y_start| of each domino's centre (the run ends when nothing moves, or
  after t_end_max).
"""
import json
import math
import os
import shutil
import statistics as st
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import theory  # noqa: E402

T, W, H = 0.0077, 0.0219, 0.0432
SPACINGS = [1.0, 1.8, 2.6]
BLOCKS = [2, 3, 4, 7, 10]
TOLS = (0.01, 0.02)
DPI = 80
# LIGGGHTS 3.8 superquadric peer, same scene, measured side by side (BENCHMARKS.md, 2026-12-15)
LIGGGHTS = {1.0: 1.039, 1.8: 0.977, 2.6: 0.929}
LIGGGHTS_CUBOID = {1.0: 1.029, 2.6: 0.917}


def mean_sd(xs):
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    if not xs:
        return (math.nan, math.nan, 0)
    return (st.mean(xs), st.stdev(xs) if len(xs) > 1 else 0.0, len(xs))


def f3(m, sd=None, n=None):
    if not math.isfinite(m):
        return "—"
    return "%.3f ± %.3f" % (m, sd) if sd is not None else "%.3f" % m


class Runs:
    def __init__(self, out):
        self.out = out
        self.man = json.load(open(os.path.join(out, "manifest.json")))
        self.runs, self.failed = [], []
        for r in self.man["runs"]:
            p = os.path.join(out, r["json"])
            try:
                j = json.load(open(p))
            except (OSError, ValueError):
                self.failed.append((r, "no JSON"))
                continue
            if j.get("status") != "ok":
                self.failed.append((r, j.get("error", "error")))
            r = dict(r)
            r["j"] = j
            self.runs.append(r)

    def group(self, case, label):
        return [r for r in self.runs if r["case"] == case and r["label"] == label and r["j"]["status"] == "ok"]

    def labels(self, case):
        out = []
        for r in self.runs:
            if r["case"] == case and r["label"] not in out:
                out.append(r["label"])
        return out


def vinf(g, key="v_inf"):
    return mean_sd([r["j"][key] for r in g])


def curve(g, key="speeds"):
    """mean and sd over runs of a per-domino array; x = domino number of each entry"""
    a = np.array([[np.nan if v is None else v for v in r["j"][key]] for r in g], dtype=float)
    with np.errstate(all="ignore"):
        return np.nanmean(a, axis=0), np.nanstd(a, axis=0, ddof=1) if len(a) > 1 else 0 * a[0]


def steady_after(g, tol):
    m, _ = curve(g)
    v = vinf(g)[0]
    n = len(m) + 1  # N
    last = n - 2
    i0 = last
    for i in range(last, 1, -1):  # domino i has V at index i-1
        if abs(m[i - 1] - v) <= tol * v:
            i0 = i
        else:
            break
    return i0


def heights(g):
    """mean first-contact height / H over runs and contacts 2..N-2"""
    per = []
    for r in g:
        h = [x for x in r["j"]["contact_heights"][1:-1] if x is not None]
        per.append(st.mean(h) / H)
    return mean_sd(per)


def slip(g):
    """mean and max over runs and dominoes 2..N of |y_end - y_start| (mm), mean over dominoes per run"""
    per, mx = [], 0.0
    for r in g:
        b = r["j"]["bodies"]
        d = [abs(e[1] - s[1]) * 1e3 for s, e in zip(b["x_start"][1:], b["x_end"][1:])]
        per.append(st.mean(d))
        mx = max(mx, max(d))
    m, sd, n = mean_sd(per)
    return m, sd, mx


# ------------------------------------------------------------------------------ figures
def panel_speeds(ax, groups, title, lit=False):
    for lab, g in groups:
        if not g:
            continue
        m, sd = curve(g)
        x = np.arange(1, len(m) + 1)
        line, = ax.plot(x, m, "o-", ms=3, label=lab)
        ax.fill_between(x, m - sd, m + sd, color=line.get_color(), alpha=0.2, lw=0)
        if lit:
            ml, _ = curve(g, "speeds_2lambda")
            ax.plot(x, ml, "s--", ms=2, color=line.get_color(), alpha=0.7, label=lab + " (2λ figure)")
    ax.set_title(title)
    ax.set_xlabel("domino number S")
    ax.set_ylabel("V (m/s)")
    ax.grid(alpha=0.3)


def fig_fig2(R, fd):
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.8), sharey=True)
    for ax, s, p in zip(axs, SPACINGS, "abc"):
        g = R.group("spacing", "s=%g" % s)
        panel_speeds(ax, [("propagation speed", g)], "(%s) λ/T = %g" % (p, s), lit=True)
        if g:
            n1 = steady_after(g, 0.02)
            ax.axvline(n1, color="k", ls=":", lw=1)
            ax.text(n1 + 0.3, 0.25, "steady (±2%%)\nfrom %d" % n1, fontsize=8)
    axs[0].legend(fontsize=7, loc="lower right")
    fig.suptitle("Fig. 2: speed per domino, [7 7 7], mean ± sd over %d runs (dashed: V·s/(s+1))" %
                 len(R.group("spacing", "s=1.8")))
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig2_speed_per_domino.png"), dpi=DPI)
    plt.close(fig)


def tilt_curves(g, first=11, last=20, horizon=0.3):
    """inclined angle (90 - tilt) against time since domino i was struck, i = first..last"""
    grid = np.arange(0.0, horizon + 1e-9, 0.002)
    rows = []
    for r in g:
        tl = r["j"]["tilt"]
        if not tl.get("dense"):
            continue
        t = np.array(tl["t"])
        deg = np.array(tl["deg"], dtype=float)
        ct = r["j"]["contact_times"]
        for i in range(first, last + 1):
            t0 = ct[i - 2]  # domino i-1 meets domino i
            if t0 is None:
                continue
            rows.append(90.0 - np.interp(t0 + grid, t, deg[:, i - 1], right=np.nan))
    a = np.array(rows)
    with np.errstate(all="ignore"):
        return grid, np.nanmean(a, axis=0), np.nanstd(a, axis=0), len(rows)


def fig_fig4(R, fd):
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
    out = {}
    for ax, s, p in zip(axs, SPACINGS, "abc"):
        g = R.group("spacing", "s=%g" % s)
        t, m, sd, n = tilt_curves(g)
        ax.plot(t * 1e3, m, "b-")
        ax.fill_between(t * 1e3, m - sd, m + sd, color="b", alpha=0.2, lw=0)
        ax.set_title("(%s) λ/T = %g (%d dominoes)" % (p, s, n))
        ax.set_xlabel("time since first contact (ms)")
        ax.grid(alpha=0.3)
        out[s] = dict(t=t, m=m, n=n)
    axs[0].set_ylabel("inclined angle φ = 90° − tilt (deg)")
    fig.suptitle("Fig. 4: inclined angle of a domino after it is first struck, dominoes 11-20 of every run")
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig4_inclined_angle.png"), dpi=DPI)
    plt.close(fig)
    return out


def fig_three(R, fd, name, title, variants):
    """variants: list of (legend, case, label format with {s})"""
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.8), sharey=True)
    for ax, s, p in zip(axs, SPACINGS, "abc"):
        groups = [(leg, R.group(case, lab.format(s="%g" % s))) for leg, case, lab in variants]
        panel_speeds(ax, groups, "(%s) λ/T = %g" % (p, s))
    axs[0].legend(fontsize=8, loc="lower right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(fd, name), dpi=DPI)
    plt.close(fig)


def fig_fig6a(R, fd):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    groups = [("[%d %d %d]" % (b, b, b), R.group("blockiness", "[%d %d %d]" % (b, b, b))) for b in BLOCKS]
    panel_speeds(ax, groups, "Fig. 6a: speed per domino against blockiness, λ/T = 1.8, cuboid mass and inertia")
    ax.legend(fontsize=8, loc="lower center", ncol=5)
    ax.set_ylim(0, None)
    ins = ax.inset_axes([0.55, 0.3, 0.4, 0.33])
    v = [vinf(g) for _, g in groups]
    ins.errorbar(BLOCKS, [x[0] for x in v], yerr=[x[1] for x in v], fmt="ko-", ms=3, capsize=2)
    ins.set_xlabel("squareness m = n = p", fontsize=7)
    ins.set_ylabel("steady V (m/s)", fontsize=7)
    ins.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig6a_blockiness.png"), dpi=DPI)
    plt.close(fig)


def outline(e, a, b, R, centre, axes, n=40):
    """silhouette of the superquadric |x/a|^e+|y/b|^e+|z/c|^e <= 1 (half axes a=(a,b,c)),
    rotated by R and moved to centre, projected on the world axes `axes` (convex: hull)"""
    u = np.linspace(-math.pi / 2, math.pi / 2, n)
    v = np.linspace(-math.pi, math.pi, 2 * n)
    U, V = np.meshgrid(u, v)
    sp = lambda w, p: np.sign(np.sin(w)) * np.abs(np.sin(w)) ** p
    cp = lambda w, p: np.sign(np.cos(w)) * np.abs(np.cos(w)) ** p
    q = 2.0 / e
    P = np.stack([a[0] * cp(U, q) * cp(V, q), a[1] * cp(U, q) * sp(V, q), a[2] * sp(U, q)], -1).reshape(-1, 3)
    P = P @ R.T + centre
    pts = P[:, axes]
    return hull(pts)


def hull(pts):
    pts = sorted(set(map(tuple, np.round(pts, 7))))
    if len(pts) < 3:
        return np.array(pts)
    cross = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lo, up = [], []
    for p in pts:
        while len(lo) >= 2 and cross(lo[-2], lo[-1], p) <= 0:
            lo.pop()
        lo.append(p)
    for p in reversed(pts):
        while len(up) >= 2 and cross(up[-2], up[-1], p) <= 0:
            up.pop()
        up.append(p)
    h = lo[:-1] + up[:-1]
    return np.array(h + [h[0]])


def quat_R(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def fig_fig6b(R, fd, slips):
    fig, axs = plt.subplots(len(BLOCKS), 2, figsize=(12, 1.7 * len(BLOCKS) + 0.6))
    shown = 12  # the first dominoes, large enough to see the shapes
    half = (T / 2, W / 2, H / 2)
    for row, b in enumerate(BLOCKS):
        g = R.group("blockiness", "[%d %d %d]" % (b, b, b))
        if not g:
            continue
        r = g[0]
        bd = r["j"]["bodies"]
        for col, (axes, ylab) in enumerate((((0, 2), "z (mm)"), ((0, 1), "y (mm)"))):
            ax = axs[row, col]
            for i, (x, q) in enumerate(zip(bd["x_end"][:shown], bd["q_end"][:shown])):
                o = outline(b, half, None, quat_R(q), np.array(x), list(axes)) * 1e3
                ax.fill(o[:, 0], o[:, 1], color="tab:orange" if i else "tab:red", alpha=0.55, lw=0.6, ec="k")
            ax.set_aspect("equal")
            ax.set_xlim(-15, (shown - 0.5) * r["j"]["pitch"] * 1e3 + 15)
            ax.set_ylabel(ylab, fontsize=7)
            ax.tick_params(labelsize=6)
            if col == 1:
                ax.axhline(0, color="k", lw=0.4, ls=":")
                ax.set_ylim(-30, 30)
            else:
                ax.set_ylim(-2, 40)
            m, sd, mx = slips[b]
            ax.set_title("[%d %d %d], seed %d, %s view%s" % (
                b, b, b, r["seed"], "side" if col == 0 else "top",
                "" if col == 0 else ": transverse slip |Δy| %.2f mm mean, %.1f mm max over %d runs" % (m, mx, len(g))),
                fontsize=8)
    axs[-1, 0].set_xlabel("x (mm)", fontsize=7)
    axs[-1, 1].set_xlabel("x (mm)", fontsize=7)
    fig.suptitle("Fig. 6b: the toppled row at rest, side (x-z) and top (x-y) views of dominoes 1-%d, λ/T = 1.8 (domino 1 red); slip over all 30" % shown, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig6b_rest_views.png"), dpi=DPI)
    plt.close(fig)


def fig_fig7a(R, fd):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    hv = []
    for b in BLOCKS:
        g = R.group("blockiness", "[%d %d %d]" % (b, b, b))
        m, sd = curve(g, "contact_heights")
        x = np.arange(1, len(m) + 1)
        line, = ax.plot(x, m / H, "o-", ms=3, label="[%d %d %d]" % (b, b, b))
        ax.fill_between(x, (m - sd) / H, (m + sd) / H, color=line.get_color(), alpha=0.2, lw=0)
        hv.append((heights(g), vinf(g)))
    ax.set_xlabel("contact between dominoes S and S+1")
    ax.set_ylabel("height of first contact h/H")
    ax.set_title("Fig. 7a: first-contact height, λ/T = 1.8, cuboid mass and inertia")
    ax.legend(fontsize=8, loc="lower left", ncol=5)
    ax.grid(alpha=0.3)
    ax.set_ylim(0.6, 1.0)
    ins = ax.inset_axes([0.6, 0.12, 0.36, 0.3])
    ins.errorbar([h[0] for h, _ in hv], [v[0] for _, v in hv], xerr=[h[1] for h, _ in hv],
                 yerr=[v[1] for _, v in hv], fmt="ko-", ms=3, capsize=2)
    ins.set_xlabel("h/H", fontsize=7)
    ins.set_ylabel("steady V (m/s)", fontsize=7)
    ins.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig7a_contact_height.png"), dpi=DPI)
    plt.close(fig)


def heat(R):
    ss, bs = set(), set()
    cell = {}
    for r in R.runs:
        if r["case"] != "heatmap":
            continue
        s, b = r["args"]["spacing_ratio"], r["args"]["squareness"]
        ss.add(s); bs.add(b)
        v = r["j"]["v_inf"] if r["j"]["status"] == "ok" else None
        cell.setdefault((s, b), []).append(v)
    ss, bs = sorted(ss), sorted(bs)
    M = np.full((len(bs), len(ss)), np.nan)
    for (s, b), vs in cell.items():
        vs = [v for v in vs if v is not None]
        if vs:
            M[bs.index(b), ss.index(s)] = st.mean(vs)
    return ss, bs, M, cell


def fig_heat(R, fd, hm):
    ss, bs, M, _ = hm
    if not ss:
        return
    fig, ax = plt.subplots(figsize=(8, 5))
    xe = np.r_[ss[0] - 0.125, [(a + b) / 2 for a, b in zip(ss, ss[1:])], ss[-1] + 0.125]
    ye = np.r_[bs[0] - 0.25, [(a + b) / 2 for a, b in zip(bs, bs[1:])], bs[-1] + 2]
    pc = ax.pcolormesh(xe, ye, M, cmap="viridis", shading="flat")
    for i, b in enumerate(bs):
        for k, s in enumerate(ss):
            if math.isfinite(M[i, k]):
                ax.text(s, b, "%.2f" % M[i, k], ha="center", va="center", fontsize=5.5, color="w")
            else:
                ax.text(s, b, "×", ha="center", va="center", fontsize=7, color="r")
    ax.set_yscale("log")
    ax.set_yticks(bs)
    ax.set_yticklabels(["%g" % b for b in bs], fontsize=7)
    ax.set_xlabel("spacing λ/T")
    ax.set_ylabel("squareness m = n = p")
    fig.colorbar(pc, label="steady propagation speed V (m/s)")
    ax.set_title("Beyond the paper: steady speed over spacing and blockiness (cuboid mass; × = no steady wave)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig8_heatmap.png"), dpi=DPI)
    plt.close(fig)


def theories(grid):
    out = {}
    for m in theory.MODELS:
        out[m] = [theory.steady_speed(m, s) for s in grid]
    return out


def fig_spacing(R, fd, hm, th_grid, th):
    ss, bs, M, _ = hm
    fig, ax = plt.subplots(figsize=(8, 5))
    for b, mk in ((20, "s"), (7, "^"), (2, "v")):
        if b in bs:
            ax.plot(ss, M[bs.index(b)], mk + "-", ms=4, label="DEM [%g %g %g], cuboid mass (heat-map row)" % (b, b, b))
    v = [vinf(R.group("spacing", "s=%g" % s)) for s in SPACINGS]
    ax.errorbar(SPACINGS, [x[0] for x in v], yerr=[x[1] for x in v], fmt="ko", ms=6, capsize=3,
                label="DEM [7 7 7] paper runs (mean ± sd)")
    vl = [vinf(R.group("spacing", "s=%g" % s), "v_inf_2lambda") for s in SPACINGS]
    ax.errorbar(SPACINGS, [x[0] for x in vl], yerr=[x[1] for x in vl], fmt="ko", mfc="w", ms=6, capsize=3,
                label="same, the paper's literal 2λ figure V·s/(s+1)")
    ax.plot(list(LIGGGHTS), list(LIGGGHTS.values()), "x", color="tab:red", ms=8, label="LIGGGHTS [7 7 7] (BENCHMARKS.md)")
    style = {"rigid_train": "-", "cooperative": "--", "single_collision": ":"}
    for m, lab in theory.MODELS.items():
        ax.plot(th_grid, th[m], "k" + style[m], lw=1.2, label="theory: " + lab + ", rigid cuboids")
    ax.set_xlabel("spacing λ/T")
    ax.set_ylabel("steady speed (m/s)")
    ax.set_ylim(0, 1.35)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, loc="lower right")
    ax.set_title("Steady speed against spacing: DEM and the rigid-block theories (μ = 0.11, e = 0.54)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(fd, "fig8_spacing_theories.png"), dpi=DPI)
    plt.close(fig)


# ------------------------------------------------------------------------------ report
def main(argv):
    out = argv[1]
    opt = lambda k, d=None: argv[argv.index(k) + 1] if k in argv else d
    runs_wall = float(opt("--runs-wall", "nan"))
    report, copy = opt("--report"), opt("--figures-copy")
    t0 = time.time()
    R = Runs(out)
    fd = os.path.join(out, "figures")
    os.makedirs(fd, exist_ok=True)
    S = dict(quick=R.man["quick"], runs=len(R.man["runs"]), failed=[(r["json"], e) for r, e in R.failed])
    S["cpu_s"] = sum(r["j"].get("cpu_s", 0.0) for r in R.runs)

    # numbers
    spacing = {}
    for s in SPACINGS:
        g = R.group("spacing", "s=%g" % s)
        spacing[s] = dict(v=vinf(g), v2l=vinf(g, "v_inf_2lambda"), steady={t: steady_after(g, t) for t in TOLS},
                          h=heights(g))
    variants = {}
    for case, labs in (("friction", ["mu_dd=%g" % m for m in (0.2, 0.5)]),
                       ("restitution", ["e=%g" % e for e in (0.34, 0.74)]),
                       ("dynamic", ["dynamic"])):
        for lab in labs:
            for s in SPACINGS:
                variants[(lab, s)] = vinf(R.group(case, "%s s=%g" % (lab, s)))
    for s in SPACINGS:
        variants[("mu_dd=0.11", s)] = variants[("e=0.54", s)] = variants[("spring", s)] = spacing[s]["v"]
    block = {}
    slips = {}
    for b in BLOCKS:
        g = R.group("blockiness", "[%d %d %d]" % (b, b, b))
        block[b] = dict(v=vinf(g), steady={t: steady_after(g, t) for t in TOLS} if g else {}, h=heights(g))
        slips[b] = slip(g) if g else (math.nan, math.nan, math.nan)
    hm = heat(R)
    th_grid = [0.5 + 0.1 * i for i in range(31)]
    th = theories(th_grid)
    th_at = {m: {s: theory.steady_speed(m, s) for s in SPACINGS} for m in theory.MODELS}

    # figures
    fig_fig2(R, fd)
    f4 = fig_fig4(R, fd)
    fig_three(R, fd, "fig5_friction.png", "Fig. 5: domino-domino friction (floor 0.90), [7 7 7]",
              [("μ_dd = 0.11", "spacing", "s={s}"), ("μ_dd = 0.2", "friction", "mu_dd=0.2 s={s}"),
               ("μ_dd = 0.5", "friction", "mu_dd=0.5 s={s}")])
    fig_three(R, fd, "fig_restitution.png", "Restitution of domino-domino and domino-floor contacts, [7 7 7]",
              [("e_n = 0.34", "restitution", "e=0.34 s={s}"), ("e_n = 0.54", "spacing", "s={s}"),
               ("e_n = 0.74", "restitution", "e=0.74 s={s}")])
    fig_three(R, fd, "fig_friction_model.png", "Tangential spring (Eq. 2) against the simple dynamic friction model, [7 7 7]",
              [("spring (Eq. 2)", "spacing", "s={s}"), ("dynamic (no k_t δ_t)", "dynamic", "dynamic s={s}")])
    fig_fig6a(R, fd)
    fig_fig6b(R, fd, slips)
    fig_fig7a(R, fd)
    fig_heat(R, fd, hm)
    fig_spacing(R, fd, hm, th_grid, th)

    def js(x):
        return {str(k): js(v) for k, v in x.items()} if isinstance(x, dict) else x
    S.update(spacing=js(spacing), variants={"%s s=%g" % k: v for k, v in variants.items()}, blockiness=js(block),
             slip_mm=js(slips), theory=js(th_at),
             heatmap=dict(s=hm[0], b=hm[1], v=[[None if not math.isfinite(x) else x for x in row] for row in hm[2]]),
             inclined_angle={str(s): dict(n=f4[s]["n"], deg_at_ms={str(ms): float(f4[s]["m"][int(ms / 2)]) for ms in (0, 20, 50, 100, 200)})
                             for s in SPACINGS},
             runs_wall_s=runs_wall, analysis_s=time.time() - t0)
    json.dump(S, open(os.path.join(out, "summary.json"), "w"), indent=1, default=float)
    if report:
        import report as rep
        if copy:
            os.makedirs(copy, exist_ok=True)
            for f in sorted(os.listdir(fd)):
                shutil.copy(os.path.join(fd, f), os.path.join(copy, f))
        rep.write(report, S, spacing, variants, block, slips, hm, th_at, f4, R, copy and os.path.relpath(copy, os.path.dirname(os.path.abspath(report))))
    print("analyse.py: %d runs (%d failed), figures in %s%s" % (len(R.man["runs"]), len(R.failed), fd,
                                                                "; report " + report if report else ""))


if __name__ == "__main__":
    main(sys.argv)
