#!/usr/bin/env bash
# The main job: set up, then run the domino_sim node headless for one wave of the paper's
# default scene (30 dominoes, s = 1.8, [7 7 7], dt = 5e-5 s) in real time, recording a bag,
# and print a summary of the speeds. Extra arguments go to wave.launch (e.g. spacing_ratio:=2.6
# squareness:=4 real_time_factor:=0). Output in build/demo/: wave.bag, speeds.csv, speeds.png.
# Your ROS_MASTER_URI, ROS_IP, ROS_HOSTNAME and ROS_HOME are used when set (scripts/ros_env.sh);
# without ROS_MASTER_URI the demo starts a private master on a free loopback port.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
source scripts/ros_env.sh
use_master   # before setup.bash (its hook sets a default): your ROS_MASTER_URI if set, else a private master on a free loopback port
set +u; source build/devel/setup.bash; set -u
out=$PWD/build/demo
mkdir -p "$out"
rm -f "$out/wave.bag"
echo "domino_sim demo: roslaunch domino_sim wave.launch record:=true $* ($DOMINO_SIM_MASTER_KIND master $ROS_MASTER_URI)"
start=$(date +%s.%N)
if ! timeout 300 roslaunch domino_sim wave.launch record:=true bag:="$out/wave.bag" \
     shutdown_on_finish:=true "$@" >"$out/launch.log" 2>&1; then
  tail -40 "$out/launch.log"; echo "demo: roslaunch failed" >&2; exit 1
fi
end=$(date +%s.%N)
grep -E "domino_sim: (episode|[0-9]+ dominoes)" "$out/launch.log" | sed -e "s/\x1b\[[0-9;]*m//g" -e "s/^.*\]: //" || true
# roslaunch exits 0 even when the node crashed: check the bag itself
rosbag info "$out/wave.bag" >/dev/null || { tail -40 "$out/launch.log"; echo "demo: no readable bag" >&2; exit 1; }
python3 scripts/wave_speed_from_bag.py "$out/wave.bag" --csv "$out/speeds.csv" --png "$out/speeds.png"
python3 -c "print(\"wall time of the launch (start-up, wave, shut-down): %.1f s\" % ($end - $start))"
