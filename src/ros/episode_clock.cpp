#include "domino_sim/ros_bridge/episode_clock.h"

#include <rosgraph_msgs/Clock.h>

namespace domino_sim {
namespace ros_bridge {

void EpisodeClock::publish(ros::Publisher& pub, double sim_time, BagRecorder* bag) {
  const double t = base_ + sim_time;
  if (!(t > last_)) return;
  last_ = t;
  rosgraph_msgs::Clock msg;
  msg.clock = ros::Time(t);
  if (pub) pub.publish(msg);  // no publisher: publish_clock false (the bag still gets it)
  if (bag) bag->write("/clock", msg.clock, msg);
}

}  // namespace ros_bridge
}  // namespace domino_sim
