#!/usr/bin/python3
"""The physics held to the paper reproduction (REPRODUCTION.md): a reduced set of its runs, and the
steady speeds and trends that the full runs established, with margins from their seed spread.

Runs k = 1..4 (fewer per case below) use the reproduction's own seed and first-domino spin
(scripts/paper/cases.py), so they are the first runs of the full set. Every reference below is the
mean and sd over the 10 runs of `./scripts/reproduce_paper.sh` (2026-12-15, build/paper/summary.json);
a steady speed must lie within K sd sqrt(1/n + 1/10) of it (K = 4: the difference of an n-run mean
and a 10-run mean, four standard errors), and each trend must hold with the margin stated.
Usage: test_paper_trends.py DOMINO_RUN SOURCE_DIR
"""
import json
import math
import os
import statistics as st
import subprocess
import sys
import tempfile
import unittest
from concurrent.futures import ThreadPoolExecutor

EXE = sys.argv[1] if len(sys.argv) > 1 else "domino_run"
SRC = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
sys.path.insert(0, os.path.join(SRC, "scripts", "paper"))
from cases import OMEGA0  # noqa: E402

K = 4.0
N_REF = 10
# mean, sd over the 10 runs of the full reproduction (m/s)
REF = {
    "s1.0": (1.0585, 0.0057), "s1.8": (0.9974, 0.0039), "s2.6": (0.9525, 0.0047),
    "mu0.5": (0.6768, 0.0028), "e0.34": (0.9912, 0.0013), "e0.74": (1.0031, 0.0039),
    "dynamic": (0.9884, 0.0043),
    "b2": (0.8985, 0.0018), "b4": (0.9671, 0.0029), "b7": (0.9847, 0.0034),
}
CASES = {
    "s1.0": (["spacing_ratio=1.0"], 3), "s1.8": ([], 4), "s2.6": (["spacing_ratio=2.6"], 3),
    "mu0.5": (["mu_dd=0.5"], 3), "e0.34": (["restitution=0.34"], 3), "e0.74": (["restitution=0.74"], 3),
    "dynamic": (["friction_model=dynamic"], 3),
    "b2": (["squareness=2", "mass_model=cuboid"], 3), "b4": (["squareness=4", "mass_model=cuboid"], 3),
    "b7": (["squareness=7", "mass_model=cuboid"], 3),
}
RES = {}


def run_all():
    jobs = [(name, k) for name, (_, n) in CASES.items() for k in range(1, n + 1)]
    with tempfile.TemporaryDirectory() as d:
        def one(job):
            name, k = job
            out = os.path.join(d, "%s_%d.json" % (name, k))
            args = CASES[name][0] + ["seed=%d" % k, "omega0=%g" % OMEGA0[k], "t_end=1.5", "sample_dt=0"]
            p = subprocess.run([EXE, "--quiet", "--json", out, *args], capture_output=True, text=True,
                               timeout=300)
            if p.returncode != 0:
                raise RuntimeError("%s %s: exit %d: %s" % (name, args, p.returncode, p.stderr))
            return name, json.load(open(out))
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as ex:
            for name, j in ex.map(one, jobs):
                RES.setdefault(name, []).append(j)


def v(name, key="v_inf"):
    xs = [j[key] for j in RES[name]]
    assert all(x is not None for x in xs), (name, xs)
    return st.mean(xs)


def tol(name):
    return K * REF[name][1] * math.sqrt(1.0 / CASES[name][1] + 1.0 / N_REF)


class PaperTrends(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        run_all()

    def test_every_wave_reaches_the_last_domino(self):
        for name, js in RES.items():
            for j in js:
                self.assertEqual(j["front"], 30, name)
                self.assertEqual(j["status"], "ok", name)

    def test_steady_speeds_match_the_full_runs(self):
        for name in CASES:
            m, t = v(name), tol(name)
            self.assertLess(abs(m - REF[name][0]), t,
                            "%s: %.4f m/s, full runs %.4f +- %.4f (sd), allowed +-%.4f" % (
                                name, m, REF[name][0], REF[name][1], t))

    def test_propagation_speed_falls_with_spacing_and_the_2lambda_figure_rises(self):
        a, b, c = v("s1.0"), v("s1.8"), v("s2.6")
        # measured: 1.0585 > 0.9974 > 0.9525 (gaps 6.1 and 4.5 sd)
        self.assertGreater(a - b, 0.03)
        self.assertGreater(b - c, 0.02)
        a, b, c = v("s1.0", "v_inf_2lambda"), v("s1.8", "v_inf_2lambda"), v("s2.6", "v_inf_2lambda")
        # measured: 0.529 < 0.641 < 0.688
        self.assertGreater(b - a, 0.08)
        self.assertGreater(c - b, 0.03)

    def test_friction_lowers_the_speed_by_the_measured_factor(self):
        ratio = v("mu0.5") / v("s1.8")
        # measured 0.6786; the ratio's spread from the two sd, 4 standard errors
        r0 = REF["mu0.5"][0] / REF["s1.8"][0]
        rel = math.hypot(tol("mu0.5") / REF["mu0.5"][0], tol("s1.8") / REF["s1.8"][0])
        self.assertLess(abs(ratio - r0), r0 * rel, "friction 0.5 / 0.11: %.4f, full runs %.4f" % (ratio, r0))
        self.assertLess(ratio, 0.75)

    def test_restitution_matters_little(self):
        base = v("s1.8")
        for name in ("e0.34", "e0.74"):
            # measured: -0.6% and +0.6% of e = 0.54
            self.assertLess(abs(v(name) / base - 1.0), 0.02, name)
        self.assertGreater(v("e0.74"), v("e0.34"))  # measured +1.2%, 8 sd of the difference

    def test_dynamic_friction_model_within_the_measured_spread(self):
        # measured: -0.9% of the spring model at s = 1.8 (10 runs each: resolved, 5 standard errors)
        d = v("dynamic") / v("s1.8") - 1.0
        self.assertLess(abs(d), 0.02, "dynamic - spring: %+.2f%%" % (100 * d))

    def test_blockiness_raises_the_speed_most_between_2_and_4(self):
        b2, b4, b7 = v("b2"), v("b4"), v("b7")
        # measured 0.8985 < 0.9671 < 0.9847: +0.069 then +0.018 m/s
        self.assertGreater(b4 - b2, 0.04)
        self.assertGreater(b7 - b4, 0.005)
        self.assertGreater(b4 - b2, 2.0 * (b7 - b4))

    def test_contact_height_rises_with_blockiness(self):
        def h(name):
            return st.mean(st.mean(x for x in j["contact_heights"][1:-1]) for j in RES[name]) / 0.0432
        # measured 0.822 < 0.861 < 0.899 (sd < 0.0003)
        self.assertGreater(h("b4") - h("b2"), 0.02)
        self.assertGreater(h("b7") - h("b4"), 0.02)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
