#!/usr/bin/python3
"""domino_run's own CPU time (cpu_s) over many seeds, interleaved: for seed 1..N, every
configuration once, in order; prints each one's median cpu_s, its real-time factor, the median
CPU per body step and the median number of body steps, and the ratios to the first one.

The work of a wave varies by +-30% from seed to seed (when the fallen dominoes fall asleep is
chaotic), so one seed's time says little: compare medians over many seeds, or per body step.

    /usr/bin/python3 bench/cpu_seeds.py 32 \\
        "old=/work/base/build/devel/lib/domino_sim/domino_run" \\
        "new=build/devel/lib/domino_sim/domino_run" \\
        "new verlet=build/devel/lib/domino_sim/domino_run integrator=verlet dt=2e-4"

Each configuration is NAME=BINARY [KEY=VALUE ...]; sample_dt=0 and --quiet are added.
"""
import json
import os
import shlex
import statistics
import subprocess
import sys
import tempfile


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    seeds = int(sys.argv[1])
    cfgs = []
    for spec in sys.argv[2:]:
        name, _, cmd = spec.partition("=")
        if not cmd:
            sys.exit("cpu_seeds: %r is not NAME=BINARY [KEY=VALUE ...]" % spec)
        cfgs.append((name, shlex.split(cmd)))
    res = {name: {"cpu": [], "per": [], "steps": [], "sim": []} for name, _ in cfgs}
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "run.json")
        for seed in range(1, seeds + 1):
            for name, cmd in cfgs:
                subprocess.run(cmd + ["sample_dt=0", "seed=%d" % seed, "--quiet", "--json", out],
                               check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                j = json.load(open(out))
                steps = j["solver"]["body_steps"]
                res[name]["cpu"].append(j["cpu_s"])
                res[name]["per"].append(j["cpu_s"] / steps * 1e6)
                res[name]["steps"].append(steps)
                res[name]["sim"].append(j["sim_time"])
    med = {name: {k: statistics.median(v) for k, v in r.items()} for name, r in res.items()}
    first = med[cfgs[0][0]]
    for name, _ in cfgs:
        m = med[name]
        print("%-24s cpu_s %.4f s (%.1fx real time, ratio %.3f)  per body step %.3f us (ratio %.3f)"
              "  body steps %d" % (name, m["cpu"], m["sim"] / m["cpu"], m["cpu"] / first["cpu"], m["per"],
                                  m["per"] / first["per"], m["steps"]))
    print("(medians over seeds 1..%d; real time: the median simulated time over cpu_s)" % seeds)


if __name__ == "__main__":
    main()
