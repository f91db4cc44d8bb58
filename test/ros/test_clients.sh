#!/usr/bin/env bash
# The rospy clients in scripts/ against a running node: restart_and_wait.py, live_wave_speed.py
# and wave_speed_from_bag.py (on a bag the node recorded).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
export PATH=/usr/bin:$PATH ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 ROS_HOME=$tmp
export ROS_MASTER_URI=http://127.0.0.1:$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
roslaunch domino_sim wave.launch count:=17 real_time_factor:=2 record:=true bag:="$tmp/clients.bag" >"$tmp/launch.log" 2>&1 &
pid=$!
trap 'kill -INT $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; tail -30 "$tmp/launch.log"; exit 1; }

# live speeds while a restart runs a new wave; restart_and_wait returns when it finished
timeout 60 python3 "$repo/scripts/live_wave_speed.py" --once >"$tmp/live.txt" 2>&1 &
live=$!
sleep 2
timeout 60 python3 "$repo/scripts/restart_and_wait.py" --spacing 2.6 --squareness 4 >"$tmp/restart.txt" 2>&1 \
  || { cat "$tmp/restart.txt"; fail "restart_and_wait.py"; }
cat "$tmp/restart.txt"
grep -q "finished" "$tmp/restart.txt" || fail "no finished line"
grep -q "v_inf = " "$tmp/restart.txt" || fail "no v_inf"
# finished means the wave has ended (here at ~5 s of simulated time, when the leaning dominoes
# have slid down), not that every body sleeps (a flat domino creeps for ~30 s)
/usr/bin/python3 - "$tmp/restart.txt" <<'PY' || fail "finished too late or without its reason"
import re, sys
m = re.search(r"finished at sim_time ([0-9.]+) s \((last_domino|stopped)\)", open(sys.argv[1]).read())
assert m, "no 'finished at sim_time T s (reason)' line"
assert float(m.group(1)) < 10.0, "finished at %s s" % m.group(1)
PY
# any core key through --param (the service's params field), 0 included
timeout 60 python3 "$repo/scripts/restart_and_wait.py" --spacing 1.8 --squareness 7 --param mu_dd=0 \
  --param kn=2e4 >"$tmp/param.txt" 2>&1 || { cat "$tmp/param.txt"; fail "restart_and_wait.py --param"; }
grep -q "mu_dd=0, kn=20000" "$tmp/param.txt" || { cat "$tmp/param.txt"; fail "--param not applied"; }
code=0; timeout 30 python3 "$repo/scripts/restart_and_wait.py" --param kn=-1 >"$tmp/bad.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] || { cat "$tmp/bad.txt"; fail "--param kn=-1: exit $code, documented 2"; }
grep -q "kn: -1 is out of range" "$tmp/bad.txt" || { cat "$tmp/bad.txt"; fail "no kn range message"; }
wait $live || { cat "$tmp/live.txt"; fail "live_wave_speed.py"; }
grep -q "V_15 = " "$tmp/live.txt" || { cat "$tmp/live.txt"; fail "no live speeds"; }
tail -3 "$tmp/live.txt"

# a refused restart: exit status 2 and the field in the message
if timeout 30 python3 "$repo/scripts/restart_and_wait.py" --spacing -1 >"$tmp/bad.txt" 2>&1; then fail "bad restart accepted"; fi
grep -q "spacing_ratio" "$tmp/bad.txt" || { cat "$tmp/bad.txt"; fail "message does not name the field"; }

# documented exit codes and one-line messages, no traceback:
# --once on a scene whose wave has finished: exit 4 at once, saying so
code=0; timeout 30 python3 "$repo/scripts/live_wave_speed.py" --once >"$tmp/fin.txt" 2>&1 || code=$?
cat "$tmp/fin.txt"
[ "$code" -eq 4 ] || fail "live_wave_speed.py --once on a finished scene: exit $code, documented 4"
grep -q "finished already" "$tmp/fin.txt" || fail "no 'finished already' message"
# a master but no such node: exit 3 within --connect-timeout
for c in restart_and_wait live_wave_speed; do
  extra=(); [ "$c" = live_wave_speed ] && extra=(--once)
  code=0; t0=$(date +%s)
  timeout 30 python3 "$repo/scripts/$c.py" --node /no_such_node --connect-timeout 2 "${extra[@]}" >"$tmp/nonode.txt" 2>&1 || code=$?
  cat "$tmp/nonode.txt"
  [ "$code" -eq 3 ] || fail "$c.py without a node: exit $code, documented 3"
  grep -q "Traceback" "$tmp/nonode.txt" && fail "$c.py without a node printed a traceback"
  grep -q "no_such_node" "$tmp/nonode.txt" || fail "$c.py: message does not name the node"
  [ $(( $(date +%s) - t0 )) -le 15 ] || fail "$c.py took longer than its --connect-timeout"
done
# no master at all: exit 3, naming the master URI
dead=http://127.0.0.1:$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
for c in restart_and_wait live_wave_speed; do
  code=0
  ROS_MASTER_URI=$dead timeout 30 python3 "$repo/scripts/$c.py" --connect-timeout 2 >"$tmp/nomaster.txt" 2>&1 || code=$?
  cat "$tmp/nomaster.txt"
  [ "$code" -eq 3 ] || fail "$c.py without a master: exit $code, documented 3"
  grep -q "Traceback" "$tmp/nomaster.txt" && fail "$c.py without a master printed a traceback"
  grep -q "no ROS master at $dead" "$tmp/nomaster.txt" || fail "$c.py: message does not name the master"
done

# stop recording, then the bag reader: CSV rows and a plot
rosservice call /domino_sim/record "data: false" >/dev/null
python3 "$repo/scripts/wave_speed_from_bag.py" "$tmp/clients.bag" --csv "$tmp/s.csv" --png "$tmp/s.png" \
  || fail "wave_speed_from_bag.py"
[ "$(wc -l < "$tmp/s.csv")" -eq 17 ] || fail "CSV should have a header and 16 rows"
[ -s "$tmp/s.png" ] || fail "no plot"
echo PASS
