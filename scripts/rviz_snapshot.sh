#!/usr/bin/env bash
# Render the running wave in rviz off-screen (Xvfb, Mesa) and save a PNG.
#   ./scripts/rviz_snapshot.sh OUT.png [wait_seconds] [wave.launch args ...]
# Uses your ROS_MASTER_URI (ROS_IP, ROS_HOSTNAME, ROS_HOME) when set, else starts a private
# master on a free loopback port; launches wave.launch with rviz:=true
# (and the given args), waits wait_seconds (default 12), then grabs the screen; if rviz has
# not drawn its 3D view yet (a first start on a fresh machine builds font and shader caches),
# it keeps grabbing every 2 s for up to 60 s more. Needs a build (./scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: rviz_snapshot.sh OUT.png [wait_seconds] [launch args...]}
wait_s=${2:-12}
shift $(( $# >= 2 ? 2 : 1 ))
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac
source scripts/ros_env.sh
use_master   # before setup.bash (its hook sets a default): your ROS_MASTER_URI if set, else a private master on a free loopback port
set +u; source build/devel/setup.bash; set -u
log_dir=$(ros_home)
mkdir -p "$log_dir"
export LAUNCH_ARGS="$*" OUT="$out" WAIT_S="$wait_s" LOG="$log_dir/rviz_snapshot.log"
xvfb-run -a -s "-screen 0 1280x800x24" bash -c '
  roslaunch domino_sim wave.launch rviz:=true $LAUNCH_ARGS >"$LOG" 2>&1 &
  L=$!
  sleep "$WAIT_S"
  for i in $(seq 0 30); do
    import -window root -define png:color-type=2 "$OUT"
    # drawn: the 3D view (right of the side panel) is not one flat colour
    sd=$(convert "$OUT" -crop 800x600+420+100 +repage -colorspace Gray -format "%[fx:standard_deviation]" info: 2>/dev/null || echo 0)
    awk -v s="$sd" "BEGIN { exit !(s > 0.02) }" && break
    sleep 2
  done
  kill -INT $L
  wait $L || true'
test -s "$out" && echo "snapshot: $out"
