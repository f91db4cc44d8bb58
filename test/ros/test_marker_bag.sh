#!/usr/bin/env bash
# Bags that replay anywhere and from anywhere: the node's bag has self-contained markers
# (no file:// mesh) and a full marker refresh, so that every 1 s window holds every domino
# and the floor; for per-domino meshes, for auto above mesh_max_count, and for shared mode.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill -INT $pid 2>/dev/null; rm -rf "$tmp"' EXIT
export PATH=/usr/bin:$PATH ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 ROS_HOME=$tmp
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

for mode in "mesh 200" "auto 5" "shared 200"; do
  set -- $mode
  sed -e "s/^marker_mode: auto /marker_mode: $1 /" -e "s/^mesh_max_count: 200 /mesh_max_count: $2 /" \
    "$repo/config/node.yaml" >"$tmp/node.yaml"
  export ROS_MASTER_URI=http://127.0.0.1:$(free_port)
  bag="$tmp/$1-$2.bag"
  # the wave is over in under a second; the rest of the bag is a scene at rest
  roslaunch domino_sim wave.launch count:=12 real_time_factor:=2 record:=true bag:="$bag" \
    node_config:="$tmp/node.yaml" >"$tmp/launch.log" 2>&1 &
  pid=$!
  for i in $(seq 1 300); do
    grep -q "domino_sim: 12 dominoes" "$tmp/launch.log" 2>/dev/null && break
    sleep 0.1
  done
  sleep 3.5   # about 7 s of simulated time
  kill -INT $pid; wait $pid || true; pid=
  echo "marker_mode $1, mesh_max_count $2:"
  /usr/bin/python3 "$here/check_marker_bag.py" "$bag" --count 12 || { tail -20 "$tmp/launch.log"; exit 1; }
done
echo PASS
