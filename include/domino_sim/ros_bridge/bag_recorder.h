// Records what the node publishes into a bag, from inside the node: every contact event
// that is published is in the bag (no subscriber queue in between), and the bag is closed
// (indexed, readable) when recording stops or the node shuts down.
#pragma once

#include <ros/message_traits.h>
#include <ros/this_node.h>
#include <ros/time.h>
#include <rosbag/bag.h>

#include <boost/make_shared.hpp>
#include <map>
#include <memory>
#include <string>

namespace domino_sim {
namespace ros_bridge {

class BagRecorder {
 public:
  ~BagRecorder() { close(); }
  /// Start writing path. An existing file is refused (left as it is) unless overwrite.
  /// "" on success, else a message naming the path (and ~record_overwrite when it exists).
  std::string open(const std::string& path, bool overwrite);
  void close();
  bool isOpen() const { return bag_ != nullptr; }
  const std::string& path() const { return path_; }
  /// Messages written since open().
  std::uint64_t messages() const { return messages_; }
  /// Last write error ("" if none); a failed write closes the bag.
  const std::string& error() const { return error_; }

  template <class M>
  void write(const std::string& topic, const ros::Time& stamp, const M& msg, bool latched = false) {
    if (!bag_) return;
    try {
      if (latched) {
        // a connection header given to rosbag must be complete
        auto header = boost::make_shared<ros::M_string>();
        (*header)["type"] = ros::message_traits::datatype<M>();
        (*header)["md5sum"] = ros::message_traits::md5sum<M>();
        (*header)["message_definition"] = ros::message_traits::definition<M>();
        (*header)["latching"] = "1";
        (*header)["callerid"] = ros::this_node::getName();
        bag_->write(topic, stamp, msg, header);
      } else {
        bag_->write(topic, stamp, msg);
      }
      ++messages_;
    } catch (const rosbag::BagException& ex) {
      error_ = "bag: writing '" + path_ + "' failed: " + ex.what();
      close();
    }
  }

 private:
  std::unique_ptr<rosbag::Bag> bag_;
  std::string path_;
  std::string error_;
  std::uint64_t messages_ = 0;
};

}  // namespace ros_bridge
}  // namespace domino_sim
