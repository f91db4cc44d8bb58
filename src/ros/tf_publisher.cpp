#include "domino_sim/ros_bridge/tf_publisher.h"

#include <tf2_msgs/TFMessage.h>

namespace domino_sim {
namespace ros_bridge {

std::string dominoFrame(std::size_t i) { return "domino_" + std::to_string(i + 1); }

TfPublisher::TfPublisher(BagRecorder* bag) : bag_(bag) {
  ros::NodeHandle nh;
  pub_ = nh.advertise<tf2_msgs::TFMessage>(
      "/tf", 100, [this](const ros::SingleSubscriberPublisher& one) {
        if (latest_.empty()) return;
        tf2_msgs::TFMessage msg;
        for (const auto& t : latest_)
          if (!t.child_frame_id.empty()) msg.transforms.push_back(t);
        one.publish(msg);
      });
}

void TfPublisher::reset(std::size_t count) {
  last_x_.assign(count, core::Vec3::Zero());
  last_q_.assign(count, core::Quat::Identity());
  sent_.assign(count, 0);
  buf_.clear();
  latest_.assign(count, geometry_msgs::TransformStamped());
}

std::size_t TfPublisher::publish(const core::World& w, const ros::Time& stamp, bool refresh_all) {
  if (!(stamp > last_stamp_)) return 0;
  const auto& st = w.state();
  buf_.clear();
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    // moved: more than 0.1 um or 1 urad since the last sent pose
    const bool moved = !sent_[i] || (st.x[i] - last_x_[i]).norm() > 1e-7 ||
                       st.q[i].angularDistance(last_q_[i]) > 1e-6;
    if (!moved && !refresh_all) continue;
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = prefix_ + "world";
    t.child_frame_id = dominoFrame(prefix_, i);
    t.transform.translation.x = st.x[i].x();
    t.transform.translation.y = st.x[i].y();
    t.transform.translation.z = st.x[i].z();
    t.transform.rotation.w = st.q[i].w();
    t.transform.rotation.x = st.q[i].x();
    t.transform.rotation.y = st.q[i].y();
    t.transform.rotation.z = st.q[i].z();
    buf_.push_back(t);
    if (i < latest_.size()) latest_[i] = t;
    last_x_[i] = st.x[i];
    last_q_[i] = st.q[i];
    sent_[i] = 1;
  }
  if (buf_.empty()) return 0;
  last_stamp_ = stamp;
  tf2_msgs::TFMessage out;
  out.transforms = buf_;
  pub_.publish(out);
  if (bag_ && bag_->isOpen()) {
    tf2_msgs::TFMessage msg;
    msg.transforms = buf_;
    bag_->write("/tf", stamp, msg);
  }
  return buf_.size();
}

void TfPublisher::publishStatic(const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = prefix_ + "world";
  t.child_frame_id = prefix_ + "floor";
  t.transform.rotation.w = 1.0;
  static_br_.sendTransform(t);
  if (bag_ && bag_->isOpen()) {
    tf2_msgs::TFMessage msg;
    msg.transforms.push_back(t);
    bag_->write("/tf_static", stamp, msg, true);
  }
}

}  // namespace ros_bridge
}  // namespace domino_sim
