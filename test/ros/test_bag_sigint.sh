#!/usr/bin/env bash
# A recording launch stopped by a signal leaves a complete, indexed, readable bag with the
# contact events: Ctrl-C (SIGINT) and SIGTERM to roslaunch, and SIGTERM and SIGINT straight to
# the node (as a process manager sends them). While it runs, the node's INFO lines reach the
# log file (stdout line-buffered), and a bag path that exists is refused, the file kept.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
launch_pid=
trap '[ -n "$launch_pid" ] && kill -INT $launch_pid 2>/dev/null; rm -rf "$tmp"' EXIT
export PATH=/usr/bin:$PATH ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 ROS_HOME=$tmp
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
fail() { echo "FAIL: $*"; tail -30 "$log"; exit 1; }

# start LOG BAG [args]: a recording launch on its own master, stdout to a file; waits for the
# node's INFO start-up line while it runs (it used to appear only at exit)
start() {
  log=$1 bag=$2; shift 2
  export ROS_MASTER_URI=http://127.0.0.1:$(free_port)
  roslaunch domino_sim wave.launch record:=true bag:="$bag" count:=12 real_time_factor:=0.5 "$@" >"$log" 2>&1 &
  launch_pid=$!
  for i in $(seq 1 300); do
    grep -q "domino_sim: 12 dominoes" "$log" 2>/dev/null && return 0
    kill -0 $launch_pid 2>/dev/null || fail "roslaunch exited"
    sleep 0.1
  done
  fail "no INFO line 'domino_sim: 12 dominoes' in the log after 30 s while the node runs"
}

# complete BAG: indexed (rosbag info, and the Python reader, which refuses an unindexed bag),
# with contact events, /tf and the wave state
complete() {
  rosbag info "$1" >"$tmp/info.txt" 2>&1 || fail "bag not readable: $(cat "$tmp/info.txt")"
  grep -qi "unindexed\|reindex" "$tmp/info.txt" && fail "bag not indexed: $(cat "$tmp/info.txt")"
  grep -q "/domino_sim/contact_events" "$tmp/info.txt" || fail "no contact events in the bag"
  grep -q "/tf " "$tmp/info.txt" || fail "no /tf in the bag"
  /usr/bin/python3 - "$1" <<'PY' || fail "the bag does not read back"
import sys, rosbag
with rosbag.Bag(sys.argv[1]) as b:   # raises ROSBagUnindexedException on an unclosed bag
    n = b.get_message_count(topic_filters=["/domino_sim/contact_events"])
    s = b.get_message_count(topic_filters=["/domino_sim/wave_state"])
    assert n > 0 and s > 0, "contact events %d, wave states %d" % (n, s)
    print("  contact events in the bag: %d, wave states: %d, duration %.2f s"
          % (n, s, b.get_end_time() - b.get_start_time()))
PY
}

for how in "INT launch" "TERM launch" "TERM node" "INT node"; do
  set -- $how
  sig=$1 target=$2
  bag="$tmp/$sig-$target.bag"
  start "$tmp/$sig-$target.log" "$bag"
  sleep 2   # the wave is under way
  if [ "$target" = launch ]; then
    kill -"$sig" $launch_pid
  else
    node_pid=$(rosnode info /domino_sim 2>/dev/null | awk '/^Pid:/ {print $2}')
    [ -n "$node_pid" ] || fail "no pid of /domino_sim"
    kill -"$sig" "$node_pid"
  fi
  code=0
  timeout 60 tail --pid=$launch_pid -f /dev/null || code=$?
  [ "$code" -eq 0 ] || fail "roslaunch did not end within 60 s of SIG$sig to the $target"
  wait $launch_pid || true
  launch_pid=
  echo "SIG$sig to the $target:"
  complete "$bag"
done

# record onto an existing file: refused with the parameter and the path, the node runs on,
# the file is untouched
bag="$tmp/precious.bag"
cp "$tmp/INT-launch.bag" "$bag"
sum=$(sha256sum "$bag")
start "$tmp/exists.log" "$bag"
sleep 1
grep -q "record_overwrite" "$log" || fail "no error naming record_overwrite"
grep -q "$bag" "$log" || fail "the error does not name the path"
timeout 10 rostopic echo -n 1 /domino_sim/wave_state/status >"$tmp/status.txt" 2>&1 || fail "the node does not run on"
kill -INT $launch_pid; wait $launch_pid || true; launch_pid=
[ "$(sha256sum "$bag")" = "$sum" ] || fail "the existing bag was changed"
complete "$bag"
echo "existing bag kept: $(grep -o "bag: '[^']*' exists[^;]*" "$log" | head -1)"
echo PASS
