#!/usr/bin/env bash
# Reproduce every result of Lu, Third & Mueller (Granular Matter 2014), Section 3, with the batch
# tool: builds (scripts/setup.sh), runs every case as independent domino_run processes with GNU
# parallel, keeps each run's JSON, draws the figures (matplotlib) and writes REPRODUCTION.md.
#
# Usage: ./scripts/reproduce_paper.sh [--quick] [--out DIR] [--jobs N] [--sshloginfile FILE]
#                                     [--no-build] [--no-report] [--only CASE,CASE]
#   --quick        3 seeds instead of 10 and a coarser heat map
#   --out DIR      output folder (default build/paper, or build/paper-quick with --quick):
#                  DIR/runs/<case>/*.json (raw per-run JSON), DIR/figures/*.png, DIR/summary.json,
#                  DIR/joblog (GNU parallel's per-run log with times and exit codes)
#   --jobs N       parallel jobs per machine (default: every core, parallel's -j100%)
#   --sshloginfile FILE  also run on the machines listed (GNU parallel's format, e.g.
#                  "4/user@host"); each must have this checkout built at the same path and see
#                  the output folder at the same path (a shared file system), see REPRODUCTION.md
#   --no-build     skip scripts/setup.sh (use the binary already in build/)
#   --no-report    do not rewrite REPRODUCTION.md and doc/paper/ (figures stay in DIR)
#   --only CASES   only these cases (spacing, friction, restitution, dynamic, blockiness, liggghts,
#                  heatmap)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
QUICK=""; OUT=""; JOBS="100%"; SSHLOGIN=""; BUILD=1; REPORT=1; ONLY=""
while (($#)); do
  case "$1" in
    --quick) QUICK=--quick ;;
    --out) OUT=$2; shift ;;
    --jobs) JOBS=$2; shift ;;
    --sshloginfile) SSHLOGIN=$2; shift ;;
    --no-build) BUILD=0 ;;
    --no-report) REPORT=0 ;;
    --only) ONLY=$2; shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "reproduce_paper.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$OUT" ] || OUT=build/paper${QUICK:+-quick}
mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
T0=$(date +%s.%N)
if ((BUILD)); then ./scripts/setup.sh --target domino_run; fi
BIN=$ROOT/build/devel/lib/domino_sim/domino_run
[ -x "$BIN" ] || { echo "reproduce_paper.sh: $BIN missing (run without --no-build)" >&2; exit 1; }
command -v parallel >/dev/null || { echo "reproduce_paper.sh: GNU parallel missing (scripts/setup.sh installs it)" >&2; exit 1; }
PY=/usr/bin/python3
sub() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a - b }'; }

rm -rf "$OUT/runs"
$PY scripts/paper/cases.py "$OUT" $QUICK ${ONLY:+--only "$ONLY"} --bin "$BIN" > "$OUT/jobs.txt"
N=$(wc -l < "$OUT/jobs.txt")
echo "reproduce_paper.sh: $N runs of $BIN into $OUT/runs (jobs: $JOBS per machine)"
# jobs.txt has one domino_run command per line; a failed run (exit 3: blow-up) is kept as a result
PAR=(parallel --will-cite --bar --halt never -j "$JOBS" --joblog "$OUT/joblog")
if [ -n "$SSHLOGIN" ]; then PAR+=(--sshloginfile "$SSHLOGIN" --sshlogin :); fi
T1=$(date +%s.%N)
"${PAR[@]}" < "$OUT/jobs.txt" \
  || echo "reproduce_paper.sh: some runs failed (see $OUT/joblog); the report says which" >&2
T2=$(date +%s.%N)

ARGS=("$OUT" --runs-wall "$(sub "$T2" "$T1")")
if ((REPORT)) && [ -z "$ONLY" ]; then ARGS+=(--report "$ROOT/REPRODUCTION.md" --figures-copy "$ROOT/doc/paper"); fi
$PY scripts/paper/analyse.py "${ARGS[@]}"
T3=$(date +%s.%N)
printf 'reproduce_paper.sh: %d runs in %.0f s, analysis and figures %.0f s, total wall time %.0f s\n' \
  "$N" "$(sub "$T2" "$T1")" "$(sub "$T3" "$T2")" "$(sub "$T3" "$T0")"
