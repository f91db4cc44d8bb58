// /domino_sim/contact_events (domino_sim/ContactEvent): one message per core event, in
// step order; a deep queue, and a copy into the bag, so that none is lost on our side.
#pragma once

#include <ros/node_handle.h>

#include <vector>

#include "domino_sim/ContactEvent.h"
#include "domino_sim/core/events.h"
#include "domino_sim/ros_bridge/bag_recorder.h"
#include "domino_sim/ros_bridge/episode_clock.h"

namespace domino_sim {
namespace ros_bridge {

/// The message of one core event (time: ROS stamp from the episode clock).
domino_sim::ContactEvent toMsg(const core::ContactEvent& e, std::uint32_t episode, const ros::Time& stamp);

class ContactPublisher {
 public:
  ContactPublisher(ros::NodeHandle& pnh, BagRecorder* bag);
  /// Publish the events; returns how many were sent. (Whether the World reports
  /// domino-floor events at all is World::setFloorEvents.)
  std::size_t publish(const std::vector<core::ContactEvent>& events, std::uint32_t episode,
                      const EpisodeClock& clock);
  std::uint64_t sent() const { return sent_; }
  /// TF frame prefix (frame_prefix option): events are in <prefix>world.
  void setFramePrefix(const std::string& prefix) { world_frame_ = prefix + "world"; }
  void resetCount() { sent_ = 0; }

 private:
  ros::Publisher pub_;
  BagRecorder* bag_;
  std::uint64_t sent_ = 0;
  std::string world_frame_ = "world";
};

}  // namespace ros_bridge
}  // namespace domino_sim
