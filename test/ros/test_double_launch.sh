#!/usr/bin/env bash
# Launches on one master are reproducible from their inputs alone: a former run's leftovers on
# the parameter server (the reconfigure server writes every field, restitution among them)
# neither override the next launch's YAML nor survive the node's exit.
#   A: the paper's scene; B and C: the same scene with eta_n = eta_t = 0.3 from config:=.
#   B and C give the same contact times; B is not A; B's v_inf is domino_run's with that YAML.
set -euo pipefail
domino_run=${1:?usage: test_double_launch.sh PATH_TO_DOMINO_RUN}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
export PATH=/usr/bin:$PATH ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 ROS_HOME=$tmp
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
roscore -p "$port" >"$tmp/roscore.log" 2>&1 &
core=$!
trap 'kill -INT $core 2>/dev/null; wait $core 2>/dev/null; rm -rf "$tmp"' EXIT
for i in $(seq 1 100); do rosparam list >/dev/null 2>&1 && break; sleep 0.1; done

sed -e 's/^eta_n:.*/eta_n: 0.3/' -e 's/^eta_t:.*/eta_t: 0.3/' "$src/config/paper.yaml" >"$tmp/damped.yaml"
grep -q '^eta_n: 0.3' "$tmp/damped.yaml" || { echo "FAIL: could not write eta_n into the test YAML"; exit 1; }

run() {  # name, extra launch args...
  local name=$1; shift
  timeout 120 roslaunch domino_sim wave.launch real_time_factor:=0 shutdown_on_finish:=true \
    record:=true bag:="$tmp/$name.bag" "$@" >"$tmp/$name.log" 2>&1 \
    || { cat "$tmp/$name.log"; echo "FAIL: launch $name"; exit 1; }
}
run A
# the reconfigure server wrote its fields while A ran; A put the server back as it found it
if rosparam get /domino_sim/restitution >/dev/null 2>&1; then
  echo "FAIL: /domino_sim/restitution outlived the node that wrote it"; exit 1
fi
# a former run's leftover, as an older node (or a crash) leaves it: the launch clears it
rosparam set /domino_sim/restitution 0.9
rosparam set /domino_sim/seed 7
run B config:="$tmp/damped.yaml"
rosparam set /domino_sim/restitution 0.9
run C config:="$tmp/damped.yaml"

"$domino_run" --config "$tmp/damped.yaml" --quiet --json "$tmp/batch.json"
/usr/bin/python3 - "$tmp" <<'PY'
import json, os, sys, rosbag
tmp = sys.argv[1]
def read(name):
    hits, vinf = [], None
    with rosbag.Bag(os.path.join(tmp, name + ".bag")) as b:
        for _, m, _ in b.read_messages(topics=["/domino_sim/contact_events"]):
            if m.kind == m.BEGIN and m.body_a > 0:
                hits.append((m.body_a, m.body_b, m.header.stamp.to_nsec()))
        for _, m, _ in b.read_messages(topics=["/domino_sim/wave_state"]):
            vinf = m.v_inf
    return hits, vinf
A, B, C = read("A"), read("B"), read("C")
assert B[0], "no domino-domino contacts in B"
assert B[0] == C[0], "B and C differ: the second launch is not reproducible"
assert A[0] != B[0], "A and B agree: eta_n from config:= was ignored"
batch = json.load(open(os.path.join(tmp, "batch.json")))
print("v_inf A %.6f, B %.6f, C %.6f, domino_run with the same YAML %.6f" % (A[1], B[1], C[1], batch["v_inf"]))
assert abs(B[1] - batch["v_inf"]) < 1e-9 * batch["v_inf"], "the launch does not run its YAML"
assert abs(A[1] - B[1]) > 1e-3, "A and B have the same v_inf"
PY
echo PASS
