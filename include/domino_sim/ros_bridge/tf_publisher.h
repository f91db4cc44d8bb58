// TF of the dominoes: frame domino_<i> (1-based) per domino, parent world. Each call sends
// one batched message with the dominoes that moved since the last one (all of them on a
// refresh), never twice with the same stamp. world -> floor goes to /tf_static.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <ros/node_handle.h>
#include <tf2_msgs/TFMessage.h>

#include <string>
#include <vector>

#include "domino_sim/core/world.h"
#include "domino_sim/ros_bridge/bag_recorder.h"

namespace domino_sim {
namespace ros_bridge {

std::string dominoFrame(std::size_t i);  ///< "domino_<i+1>"
/// With the frame_prefix option: prefix + "domino_<i+1>" (prefix "" or ending in '/').
inline std::string dominoFrame(const std::string& prefix, std::size_t i) { return prefix + dominoFrame(i); }

class TfPublisher {
 public:
  /// Publishes /tf itself (not through tf2_ros::TransformBroadcaster), so that a subscriber
  /// that connects later gets every frame at once, from the connect callback, even while the
  /// node idles and sends nothing else (only to that subscriber: the others see no repeat).
  explicit TfPublisher(BagRecorder* bag);
  /// A new scene: the next publish sends every frame.
  void reset(std::size_t count);
  /// Returns the number of transforms sent (0: nothing moved, or the stamp did not advance).
  std::size_t publish(const core::World& w, const ros::Time& stamp, bool refresh_all);
  void publishStatic(const ros::Time& stamp);
  /// Frame prefix (frame_prefix option): <prefix>world, <prefix>domino_<i>, <prefix>floor.
  void setFramePrefix(const std::string& prefix) { prefix_ = prefix; }

 private:
  ros::Publisher pub_;
  tf2_ros::StaticTransformBroadcaster static_br_;
  BagRecorder* bag_;
  std::string prefix_;
  std::vector<core::Vec3> last_x_;
  std::vector<core::Quat> last_q_;
  std::vector<std::uint8_t> sent_;
  std::vector<geometry_msgs::TransformStamped> buf_;
  std::vector<geometry_msgs::TransformStamped> latest_;  ///< the last sent frame of each body
  ros::Time last_stamp_;
};

}  // namespace ros_bridge
}  // namespace domino_sim
