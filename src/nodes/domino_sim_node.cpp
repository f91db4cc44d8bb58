// domino_sim node: roslaunch domino_sim wave.launch (see README.md).
#include <ros/ros.h>

#include <csignal>
#include <cstdio>

#include "domino_sim/ros_bridge/sim_node.h"

namespace {
void onSignal(int) { domino_sim::ros_bridge::SimNode::requestStopFromSignal(); }
}  // namespace

int main(int argc, char** argv) {
  // rosconsole prints INFO to stdout: line-buffered, so that a log file or a pipe (roslaunch
  // output, `... | tee`) gets each line when it is written, not when the node exits
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // SIGINT (Ctrl-C, roslaunch) and SIGTERM (roslaunch's escalation, kill): the node's next
  // tick closes the bag and puts the parameter server back as it found it, then shuts down
  ros::init(argc, argv, "domino_sim", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  domino_sim::ros_bridge::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
