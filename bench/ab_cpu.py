#!/usr/bin/python3
"""CPU time of whole commands, interleaved: A B C A B C ... for N rounds; prints each command's
median child CPU (user + system, from getrusage) and its ratio to the first command's median.
For comparisons on a shared, noisy machine: the ratio within one run is what to read.

    /usr/bin/python3 bench/ab_cpu.py 7 "build/devel/lib/domino_sim/domino_run --quiet pair_batch=0 sample_dt=0" \\
        "build/devel/lib/domino_sim/domino_run --quiet pair_batch=1 sample_dt=0"
"""
import resource
import statistics
import subprocess
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rounds, cmds = int(sys.argv[1]), sys.argv[2:]
    t = [[] for _ in cmds]
    for _ in range(rounds):
        for i, c in enumerate(cmds):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run(c, shell=True, check=True, stdout=subprocess.DEVNULL)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            t[i].append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    m = [statistics.median(x) for x in t]
    for i, c in enumerate(cmds):
        print("%.3f s median  ratio %.3f  runs %s  | %s" %
              (m[i], m[i] / m[0], " ".join("%.2f" % v for v in t[i]), c))


if __name__ == "__main__":
    main()
