#include "domino_sim/ros_bridge/contact_publisher.h"

namespace domino_sim {
namespace ros_bridge {

domino_sim::ContactEvent toMsg(const core::ContactEvent& e, std::uint32_t episode, const ros::Time& stamp) {
  domino_sim::ContactEvent m;
  m.header.stamp = stamp;
  m.header.frame_id = "world";
  m.episode = episode;
  m.sim_time = e.time;
  m.body_a = e.body_a;
  m.body_b = e.body_b;
  m.kind = e.kind == core::ContactEventKind::kBegin ? domino_sim::ContactEvent::BEGIN
                                                    : domino_sim::ContactEvent::END;
  m.point.x = e.point.x();
  m.point.y = e.point.y();
  m.point.z = e.point.z();
  m.normal.x = e.normal.x();
  m.normal.y = e.normal.y();
  m.normal.z = e.normal.z();
  m.overlap = e.overlap;
  m.normal_force = e.normal_force;
  m.tangential_force = e.tangential_force;
  m.normal_speed = e.normal_speed;
  m.height = e.height;
  m.duration = e.duration;
  return m;
}

ContactPublisher::ContactPublisher(ros::NodeHandle& pnh, BagRecorder* bag) : bag_(bag) {
  pub_ = pnh.advertise<domino_sim::ContactEvent>("contact_events", 10000);
}

std::size_t ContactPublisher::publish(const std::vector<core::ContactEvent>& events,
                                      std::uint32_t episode, const EpisodeClock& clock) {
  std::size_t n = 0;
  for (const core::ContactEvent& e : events) {
    const ros::Time stamp = clock.stamp(e.time);
    domino_sim::ContactEvent m = toMsg(e, episode, stamp);
    m.header.frame_id = world_frame_;
    pub_.publish(m);
    if (bag_) bag_->write(pub_.getTopic(), stamp, m);
    ++n;
  }
  sent_ += n;
  return n;
}

}  // namespace ros_bridge
}  // namespace domino_sim
