#!/usr/bin/env bash
# Set up a Debian 12 machine for domino_sim and build it: installs every Debian package the
# project needs (only those missing), then builds into build/. Idempotent. Run as root, or as
# a user with sudo. Usage: ./scripts/setup.sh [extra cmake --build args, e.g. --target all tests]
set -euo pipefail
cd "$(dirname "$0")/.."

PKGS=(
  # toolchain and the DEM core's libraries
  build-essential cmake libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev robin-map-dev
  libgtest-dev libbenchmark-dev
  # the side-by-side benchmark's Bullet peer (bench/peers, target bench_peers only)
  libbullet-dev
  # ROS 1 from Debian (ros-core-dev alone lacks rostest, rosbash, tf2 and dynamic_reconfigure)
  ros-core-dev python3-rostest rosbash
  libtf2-ros-dev python3-tf2-ros libtf2-eigen-dev
  python3-geometry-msgs python3-visualization-msgs python3-std-srvs
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libdiagnostic-updater-dev python3-diagnostic-updater
  # rviz off-screen, plots
  rviz xvfb xauth libgl1-mesa-dri fonts-dejavu-core imagemagick x11-apps
  python3-matplotlib python3-yaml
  # the paper reproduction (scripts/reproduce_paper.sh): runs spread over cores and machines
  parallel
)

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: run as root (packages missing: ${missing[*]})" >&2; exit 1; }
    SUDO=sudo
  fi
  echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

mkdir -p build
source scripts/ros_env.sh
build_pkg "$@"
