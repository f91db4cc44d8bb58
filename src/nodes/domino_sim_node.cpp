// domino_sim node: roslaunch domino_sim wave.launch (see README.md).
#include <ros/ros.h>

#include <csignal>
#include <cstdio>

#include "domino_sim/ros_bridge/sim_node.h"

int main(int argc, char** argv) {
  // rosconsole prints INFO to stdout: line-buffered, so that a log file or a pipe (roslaunch
  // output, `... | tee`) gets each line when it is written, not when the node exits
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "domino_sim");
  // roslaunch escalates to SIGTERM: shut down cleanly then too, so a bag is closed
  std::signal(SIGTERM, [](int) { ros::requestShutdown(); });
  domino_sim::ros_bridge::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
