#!/usr/bin/env bash
# Set up, build everything with the tests, and run every test; exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --target all tests
rm -rf build/test_results
source scripts/ros_env.sh
# private settings for the tests only: ROS logs of this run in a temp dir, loopback only, no
# master of the user's (rostest picks its own free master port per test; the shell tests
# start their own on a free port)
ROS_HOME=$(mktemp -d /tmp/domino_sim_test.XXXXXX)
export ROS_HOME ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
unset ROS_MASTER_URI
if ctest --test-dir build -j"$(nproc)" --output-on-failure; then
  rm -rf "$ROS_HOME"
else
  echo "test.sh: some tests failed; ROS logs are in $ROS_HOME" >&2
  exit 1
fi
