# Sourced by the scripts (and by users' shells): environment for building and running
# domino_sim from the repo root. It respects the user's ROS settings: ROS_MASTER_URI, ROS_IP,
# ROS_HOSTNAME and ROS_HOME are never changed when set. Defaults only when unset:
#   ROS_HOSTNAME=127.0.0.1  when neither ROS_IP nor ROS_HOSTNAME is set and the master is
#                           unset or on this machine (a hostname that does not resolve would
#                           otherwise break every connection); a remote master is left alone
#   ROS_HOME                unset: ROS's own default, ~/.ros
# The tests use private settings of their own (scripts/test.sh, test/ros/*.sh).
# Debian's ROS tools need /usr/bin/python3 (a pyenv python3 lacks catkin_pkg and rospy).
export PATH=/usr/bin:$PATH
export ROS_LANG_DISABLE=${ROS_LANG_DISABLE:-genlisp:geneus:gennodejs}

if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ]; then
  case "${ROS_MASTER_URI:-}" in
    "" | http://localhost:* | http://localhost | http://127.*) export ROS_HOSTNAME=127.0.0.1 ;;
  esac
fi

# A free TCP port on loopback, for a private ROS master.
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

# The master a user-facing script talks to: the user's ROS_MASTER_URI when set, else a
# private master on a free loopback port (roslaunch starts it). Sets ROS_MASTER_URI and
# DOMINO_SIM_MASTER_KIND ("your" or "private").
# Call it before sourcing a setup.bash, whose ros hook sets ROS_MASTER_URI to localhost:11311.
use_master() {
  if [ -n "${ROS_MASTER_URI:-}" ]; then
    DOMINO_SIM_MASTER_KIND=your
  else
    ROS_MASTER_URI=http://127.0.0.1:$(free_port)
    DOMINO_SIM_MASTER_KIND=private
  fi
  export ROS_MASTER_URI DOMINO_SIM_MASTER_KIND
}

# ROS_HOME as ROS resolves it (for log files of the scripts).
ros_home() { echo "${ROS_HOME:-$HOME/.ros}"; }

# Configure and build the single catkin package into build/ (devel space build/devel).
build_pkg() {
  mkdir -p build
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 >build/cmake.log 2>&1 \
    || { cat build/cmake.log; return 1; }
  cmake --build build -j"$(nproc)" "$@"
}
