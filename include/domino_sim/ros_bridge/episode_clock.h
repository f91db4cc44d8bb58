// ROS time of the simulation: ros_time = base + sim_time, where each restart (a new episode)
// moves base past everything published so far, so ROS time never runs backwards. /clock is
// published strictly increasing and never zero.
#pragma once

#include <ros/publisher.h>
#include <ros/time.h>

#include "domino_sim/ros_bridge/bag_recorder.h"

namespace domino_sim {
namespace ros_bridge {

class EpisodeClock {
 public:
  explicit EpisodeClock(double start) : base_(start), last_(0.0) {}
  ros::Time stamp(double sim_time) const { return ros::Time(base_ + sim_time); }
  /// The next episode starts gap seconds after the latest time published.
  void newEpisode(double gap) { base_ = std::max(base_, last_) + gap; }
  /// Publish /clock for sim_time if it is later than the last one (to the bag only when pub
  /// is empty).
  void publish(ros::Publisher& pub, double sim_time, BagRecorder* bag);
  double last() const { return last_; }

 private:
  double base_;
  double last_;
};

}  // namespace ros_bridge
}  // namespace domino_sim
