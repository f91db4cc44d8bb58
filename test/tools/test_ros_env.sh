#!/usr/bin/env bash
# scripts/ros_env.sh (sourced by the user-facing scripts and by users' shells) keeps the
# user's ROS_MASTER_URI, ROS_IP, ROS_HOSTNAME and ROS_HOME, and sets defaults only when unset.
set -uo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
fails=0
# run: env assignments..., then print the four variables after sourcing ros_env.sh (and use_master)
probe() {
  env -i HOME="$HOME" PATH=/usr/bin:/bin "$@" bash -c '
    cd "$0" && source scripts/ros_env.sh && use_master &&
    echo "ROS_MASTER_URI=${ROS_MASTER_URI-<unset>} ROS_IP=${ROS_IP-<unset>} ROS_HOSTNAME=${ROS_HOSTNAME-<unset>} ROS_HOME=${ROS_HOME-<unset>} kind=$DOMINO_SIM_MASTER_KIND home=$(ros_home)"' "$repo"
}
expect() {  # expect "description" "output" "substring"...
  local what=$1 out=$2; shift 2
  for s in "$@"; do
    case "$out" in *"$s"*) ;; *) echo "FAIL: $what: '$s' not in: $out"; fails=$((fails + 1)) ;; esac
  done
  echo "ok: $what: $out"
}

# a user on a remote master: nothing of theirs is changed
out=$(probe ROS_MASTER_URI=http://10.20.30.40:11311 ROS_IP=10.20.30.41 ROS_HOME=/tmp/user_ros_home)
expect "remote master" "$out" "ROS_MASTER_URI=http://10.20.30.40:11311 " "ROS_IP=10.20.30.41 " \
  "ROS_HOSTNAME=<unset>" "ROS_HOME=/tmp/user_ros_home " "kind=your" "home=/tmp/user_ros_home"
out=$(probe ROS_MASTER_URI=http://robot:11311 ROS_HOSTNAME=laptop.local)
expect "remote master, ROS_HOSTNAME" "$out" "ROS_MASTER_URI=http://robot:11311 " "ROS_IP=<unset>" \
  "ROS_HOSTNAME=laptop.local " "ROS_HOME=<unset>" "home=$HOME/.ros"
# a remote master and neither ROS_IP nor ROS_HOSTNAME: no loopback default (it would cut the shell off)
out=$(probe ROS_MASTER_URI=http://robot:11311)
expect "remote master, no ROS_IP" "$out" "ROS_IP=<unset>" "ROS_HOSTNAME=<unset>"
# nothing set: a private loopback master, ROS_HOSTNAME defaults to loopback, ROS_HOME stays ROS's default
out=$(probe)
expect "nothing set" "$out" "ROS_MASTER_URI=http://127.0.0.1:" "ROS_IP=<unset>" "ROS_HOSTNAME=127.0.0.1 " \
  "ROS_HOME=<unset>" "kind=private" "home=$HOME/.ros"
# a local master of the user's is used as it is
out=$(probe ROS_MASTER_URI=http://localhost:11311)
expect "local master" "$out" "ROS_MASTER_URI=http://localhost:11311 " "ROS_HOSTNAME=127.0.0.1 " "kind=your"

if [ "$fails" -ne 0 ]; then echo "FAIL: $fails checks"; exit 1; fi
echo PASS
