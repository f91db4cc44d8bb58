#!/usr/bin/env bash
# Deployment flows, each in a clean environment (nothing of the in-repo build visible):
#  1. the standard workspace: ws/src/domino_sim (a copy of this checkout, as a clone would be),
#     `catkin_make`, `source devel/setup.bash`, `rosrun domino_sim domino_run ...` and
#     `rosrun domino_sim domino_sim_node`;
#  2. its install space (`catkin_make install`, prefix given at configure time as catkin
#     needs: `cmake --install --prefix` does not move catkin's setup.bash): `source
#     install/setup.bash`, `roslaunch domino_sim wave.launch` headless, and the installed
#     domino_run, which reads the installed config/paper.yaml.
# One build of the package (~3 min on 2 busy cores), so ctest runs it alone (RUN_SERIAL).
# Usage: test_deploy.sh [--check-install PREFIX]
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/domino_sim_deploy.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$tmp"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -25 "$f"; }; done; exit 1; }
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

# a command in a clean environment with a private master: SETUP is sourced first
clean() {
  local setup=$1; shift
  env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 ROS_HOME="$tmp/ros_home" \
    ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 ROS_MASTER_URI="${MASTER:-http://127.0.0.1:1}" \
    bash -c 'set -eo pipefail; source "$0"; '"$*" "$setup"
}
# the same in the background, LOG for its output; the pid is the command's own (exec all the
# way down), kept in pids for the cleanup
background() {
  local log=$1 setup=$2; shift 2
  ( exec env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 ROS_HOME="$tmp/ros_home" \
      ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1 ROS_MASTER_URI="$MASTER" \
      bash -c 'set -eo pipefail; source "$0"; exec '"$*" "$setup" ) >"$log" 2>&1 &
  pids+=("$!")
}

# check_running SETUP WHAT: the node publishes its wave state and TF on $MASTER
check_running() {
  local setup=$1 what=$2
  # roslaunch starts the master first: wait for it (rostopic gives up at once without one)
  clean "$setup" 'for i in $(seq 1 150); do rosnode list >/dev/null 2>&1 && exit 0; sleep 0.2; done; exit 1' \
    || fail "$what: no master at $MASTER"
  clean "$setup" 'timeout 40 rostopic echo -n 1 /domino_sim/wave_state/status' >"$tmp/state.txt" 2>&1 \
    || fail "$what: no /domino_sim/wave_state"
  grep -Eq "running|finished" "$tmp/state.txt" || fail "$what: wave_state: $(cat "$tmp/state.txt")"
  clean "$setup" 'timeout 20 rostopic echo -n 1 /tf/transforms[0]/child_frame_id' >"$tmp/tf.txt" 2>&1 \
    || fail "$what: no /tf"
  grep -q "domino_" "$tmp/tf.txt" || fail "$what: /tf: $(cat "$tmp/tf.txt")"
  echo "ok: $what publishes wave_state ($(grep -Eo "running|finished" "$tmp/state.txt" | head -1)) and /tf ($(grep -o "domino_[0-9]*" "$tmp/tf.txt" | head -1))"
}

# check_install PREFIX: the install space holds what the launch file needs, and runs
check_install() {
  local prefix=$1 share=$1/share/domino_sim
  for f in package.xml launch/wave.launch config/paper.yaml config/node.yaml config/wave.rviz \
           cfg/Wave.cfg msg/WaveState.msg msg/ContactEvent.msg srv/Restart.srv srv/Step.srv; do
    [ -f "$share/$f" ] || fail "install space lacks share/domino_sim/$f"
  done
  for f in domino_sim_node domino_run restart_and_wait.py live_wave_speed.py wave_speed_from_bag.py; do
    [ -x "$prefix/lib/domino_sim/$f" ] || fail "install space lacks lib/domino_sim/$f"
  done
  for f in include/domino_sim/core/world.h include/domino_sim/ros_bridge/sim_node.h \
           include/domino_sim/WaveState.h include/domino_sim/WaveConfig.h; do
    [ -f "$prefix/$f" ] || fail "install space lacks $f"
  done
  ls "$prefix"/lib/libdomino_sim_core.* "$prefix"/lib/libdomino_sim_ros.* >/dev/null 2>&1 \
    || fail "install space lacks the libraries"
  # the package resolves to the install space only
  local found
  found=$(clean "$prefix/setup.bash" 'rospack find domino_sim') || fail "rospack find in $prefix"
  [ "$found" = "$share" ] || fail "rospack find domino_sim: $found, expected $share"
  # domino_run reads the installed paper.yaml (changed here: count 7), not the source tree's
  sed -i 's/^count: 30 /count: 7 /' "$share/config/paper.yaml"
  grep -q "^count: 7 " "$share/config/paper.yaml" || fail "could not edit the installed paper.yaml"
  clean "$prefix/setup.bash" "rosrun domino_sim domino_run t_end=0.05 --quiet --json $tmp/run.json" \
    >"$tmp/run.log" 2>&1 || fail "installed domino_run"
  /usr/bin/python3 -c 'import json,sys; c=json.load(open(sys.argv[1]))["params"]["count"]; sys.exit(c != 7)' "$tmp/run.json" \
    || fail "installed domino_run did not read the installed config/paper.yaml"
  "$prefix/lib/domino_sim/domino_run" --help | grep -q "$share/config/paper.yaml" \
    || fail "domino_run --help does not name the installed paper.yaml"
  sed -i 's/^count: 7 /count: 30 /' "$share/config/paper.yaml"
  echo "ok: $prefix: files in place, domino_run reads $share/config/paper.yaml"
  # roslaunch from the install space, headless, a short wave; the launch starts the master
  MASTER=http://127.0.0.1:$(free_port)
  background "$tmp/launch.log" "$prefix/setup.bash" "roslaunch domino_sim wave.launch count:=6 real_time_factor:=0.5 record:=true bag:=$tmp/install.bag"
  local pid=${pids[-1]}
  check_running "$prefix/setup.bash" "roslaunch from $prefix"
  kill -INT "$pid"; wait "$pid" || true
  clean "$prefix/setup.bash" "rosbag info $tmp/install.bag" >"$tmp/info.log" 2>&1 || fail "no readable bag from the installed node"
  grep -q "/domino_sim/wave_state" "$tmp/info.log" || fail "bag lacks wave_state"
  rm -f "$tmp/install.bag"
}

# test_deploy.sh --check-install PREFIX: only the install-space checks, on an existing prefix
if [ "${1:-}" = "--check-install" ]; then
  check_install "$(cd "${2:?--check-install PREFIX}" && pwd)"
  echo PASS
  exit 0
fi

# 1. the standard workspace flow
ws=$tmp/ws
mkdir -p "$ws/src/domino_sim"
# a copy of the checkout's files (as a clone would have them; no build/), so that edits in the
# checkout while this runs do not reach the build
if git -C "$repo" rev-parse --git-dir >/dev/null 2>&1; then
  (cd "$repo" && git ls-files -z --cached --others --exclude-standard | xargs -0 tar -cf - 2>/dev/null) \
    | tar -xf - -C "$ws/src/domino_sim" || fail "copying the checkout"
else  # not a git checkout (an unpacked tarball): everything but build/
  tar -C "$repo" --exclude=./build -cf - . | tar -xf - -C "$ws/src/domino_sim" || fail "copying the tree"
fi
[ -f "$ws/src/domino_sim/package.xml" ] || fail "copying the checkout: no package.xml"
t0=$(date +%s)
clean /dev/null "cd $ws && catkin_make -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=TRUE -DPYTHON_EXECUTABLE=/usr/bin/python3 -j2" \
  >"$tmp/catkin_make.log" 2>&1 || fail "catkin_make"
echo "ok: catkin_make in $(( $(date +%s) - t0 )) s"
clean "$ws/devel/setup.bash" "rosrun domino_sim domino_run count=6 t_end=0.05 --quiet --json $tmp/ws_run.json" \
  >"$tmp/rosrun.log" 2>&1 || fail "rosrun domino_sim domino_run"
/usr/bin/python3 -c 'import json,sys; c=json.load(open(sys.argv[1]))["params"]["count"]; sys.exit(c != 6)' "$tmp/ws_run.json" \
  || fail "rosrun domino_run: wrong JSON"
echo "ok: rosrun domino_sim domino_run"
clean "$ws/devel/setup.bash" "rosrun domino_sim live_wave_speed.py --help" >"$tmp/rosrun_py.log" 2>&1 \
  || fail "rosrun domino_sim live_wave_speed.py"
MASTER=http://127.0.0.1:$(free_port)
background "$tmp/roscore.log" "$ws/devel/setup.bash" 'roscore -p ${ROS_MASTER_URI##*:}'
clean "$ws/devel/setup.bash" 'for i in $(seq 1 100); do rosnode list >/dev/null 2>&1 && exit 0; sleep 0.2; done; exit 1' \
  || fail "roscore did not start"
background "$tmp/rosrun_node.log" "$ws/devel/setup.bash" "rosrun domino_sim domino_sim_node _count:=6 _real_time_factor:=0.5"
check_running "$ws/devel/setup.bash" "rosrun domino_sim domino_sim_node"
# the node's INFO lines reach a log file while it runs (stdout line-buffered)
grep -q "domino_sim: 6 dominoes" "$tmp/rosrun_node.log" || fail "no INFO line in the node's log while it runs"
for p in "${pids[@]}"; do kill -INT "$p"; done
for p in "${pids[@]}"; do wait "$p" || true; done
pids=()

# 2. the workspace's install space
clean /dev/null "cd $ws && catkin_make install -DCMAKE_INSTALL_PREFIX=$ws/install -j2" >"$tmp/catkin_install.log" 2>&1 \
  || fail "catkin_make install"
check_install "$ws/install"
echo PASS
