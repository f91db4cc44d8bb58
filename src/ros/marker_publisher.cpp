#include "domino_sim/ros_bridge/marker_publisher.h"

#include <ros/console.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>

#include "domino_sim/core/mesh.h"
#include "domino_sim/ros_bridge/tf_publisher.h"

namespace domino_sim {
namespace ros_bridge {

namespace {

std_msgs::ColorRGBA rgba(double r, double g, double b, double a = 1.0) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

std_msgs::ColorRGBA lookColor(DominoLook l) {
  switch (l) {
    case DominoLook::kStanding: return rgba(0.15, 0.35, 0.85);
    case DominoLook::kToppling: return rgba(1.0, 0.55, 0.1);
    case DominoLook::kResting: return rgba(0.45, 0.62, 0.45);
  }
  return rgba(1, 1, 1);
}

geometry_msgs::Point toPoint(const core::Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

// a marker in the (prefixed) world frame
visualization_msgs::Marker worldMarker(const std::string& prefix, const std::string& ns, int type,
                                       const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = prefix + "world";
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

}  // namespace

DominoLook classify(const core::World& w, std::size_t i, double moving_speed, double standing_tilt) {
  const auto& st = w.state();
  const double r = w.shape(i).boundingRadius();
  const bool moving = st.awake[i] && (st.v[i].norm() > moving_speed || st.w[i].norm() * r > moving_speed);
  if (moving) return DominoLook::kToppling;
  return w.tilt(i) < standing_tilt ? DominoLook::kStanding : DominoLook::kResting;
}

MarkerPublisher::MarkerPublisher(ros::NodeHandle& pnh, BagRecorder* bag)
    : bag_(bag), bag_topic_(pnh.resolveName("markers")) {
  // a new subscriber gets the whole array from this callback
  auto connect = [this](const ros::SingleSubscriberPublisher& ssp) {
    if (!world_) return;
    ssp.publish(fullArray(*world_, stamp_, true));
  };
  pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 10, connect);
}

int MarkerPublisher::shapeOf(std::size_t body) const {
  return world_ ? world_->model().shape[body] : 0;
}

const std::vector<geometry_msgs::Point>& MarkerPublisher::meshOf(std::size_t body) const {
  return meshes_[shapeOf(body)];
}

visualization_msgs::Marker MarkerPublisher::dominoMarker(std::size_t i) const {
  visualization_msgs::Marker m;
  m.header.frame_id = dominoFrame(prefix_, i);
  // stamp 0: "the latest transform", so that a viewer draws a domino as soon as it knows its
  // frame (a sleeping domino's frame is only refreshed once a second); it is frame-locked
  m.header.stamp = ros::Time(0);
  m.ns = "dominoes";
  m.id = static_cast<int>(i + 1);
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.frame_locked = true;
  m.color = lookColor(look_[i]);
  const int k = shapeOf(i);
  if (mode_ == "mesh") {
    m.type = visualization_msgs::Marker::TRIANGLE_LIST;
    m.scale.x = m.scale.y = m.scale.z = 1.0;
    m.points = meshes_[k];
  } else if (mode_ == "shared") {
    m.type = visualization_msgs::Marker::MESH_RESOURCE;
    m.mesh_resource = mesh_files_[k];
    m.scale.x = m.scale.y = m.scale.z = 1.0;
  } else {
    m.type = visualization_msgs::Marker::CUBE;
    m.scale.x = sizes_[k].x();
    m.scale.y = sizes_[k].y();
    m.scale.z = sizes_[k].z();
  }
  return m;
}

visualization_msgs::Marker MarkerPublisher::floorMarker(const ros::Time& stamp) const {
  visualization_msgs::Marker m = worldMarker(prefix_, "floor", visualization_msgs::Marker::CUBE, stamp);
  const double margin = 0.1;
  m.pose.position.x = 0.5 * (row_start_ + row_end_);
  m.pose.position.y = 0.5 * (y_min_ + y_max_);
  m.pose.position.z = -0.0005;
  m.scale.x = row_end_ - row_start_ + 2 * margin;
  m.scale.y = y_max_ - y_min_ + 2 * margin;
  m.scale.z = 0.001;
  m.color = rgba(0.8, 0.8, 0.78);
  return m;
}

void MarkerPublisher::setScene(const core::World& w, const NodeOptions& opt, const ros::Time& stamp) {
  world_ = &w;
  stamp_ = stamp;
  const std::size_t n = w.bodyCount();
  moving_speed_ = opt.marker_moving_speed;
  standing_tilt_ = opt.marker_standing_tilt;
  mode_ = opt.marker_mode;
  // auto: self-contained markers only (a bag or a remote viewer cannot read a local file)
  if (mode_ == "auto") mode_ = static_cast<int>(n) <= opt.mesh_max_count ? "mesh" : "box";
  const std::vector<core::ShapeDef>& shapes = w.model().shapes;
  meshes_.assign(shapes.size(), {});
  mesh_files_.assign(shapes.size(), "");
  sizes_.clear();
  for (const core::ShapeDef& d : shapes) sizes_.push_back(2.0 * d.shape.half());
  if (mode_ == "mesh" || mode_ == "shared") {
    for (std::size_t k = 0; k < shapes.size() && mode_ != "box"; ++k) {
      const core::Superquadric& s = shapes[k].shape;
      const core::TriangleMesh tm = core::superquadricMesh(s, opt.mesh_resolution);
      // the triangle list: drawn per domino in mesh mode, and what a bag holds in shared mode
      for (int idx : tm.triangles) meshes_[k].push_back(toPoint(tm.vertices[idx]));
      if (mode_ != "shared") continue;
      // one mesh file shared by every domino of this shape
      const char* home = std::getenv("ROS_HOME");
      std::string dir = std::string(home ? home : "/tmp") + "/domino_sim_meshes";
      mkdir(dir.c_str(), 0755);
      char name[160];
      const core::Vec3 e = s.exponents(), h = s.half();
      std::snprintf(name, sizeof(name), "/sq_%g_%g_%g_%g_%g_%g_n%d.stl", e[0], e[1], e[2], h[0], h[1],
                    h[2], opt.mesh_resolution);
      const std::string path = dir + name;
      const std::string err = core::writeStl(tm, path);
      if (err.empty()) {
        mesh_files_[k] = "file://" + path;
      } else {
        ROS_ERROR_STREAM("markers: " << err << "; drawing boxes instead");
        mode_ = "box";
      }
    }
  }
  row_start_ = row_end_ = y_min_ = y_max_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3& x = w.state().x[i];
    if (i == 0 || x.x() < row_start_) row_start_ = x.x();
    if (i == 0 || x.x() > row_end_) row_end_ = x.x();
    if (i == 0 || x.y() < y_min_) y_min_ = x.y();
    if (i == 0 || x.y() > y_max_) y_max_ = x.y();
  }
  look_.assign(n, DominoLook::kStanding);
  had_contacts_ = false;
  // without subscribers nothing is sent: a subscriber that connects later gets the whole
  // array from the connect callback, and a bag that starts later from publishAll()
  if (wanted()) send(fullArray(w, stamp, true), stamp);
}

visualization_msgs::MarkerArray MarkerPublisher::fullArray(const core::World& w, const ros::Time& stamp,
                                                           bool delete_all) {
  visualization_msgs::MarkerArray a;
  if (delete_all) {
    visualization_msgs::Marker d;
    d.header.frame_id = prefix_ + "world";
    d.header.stamp = stamp;
    d.action = visualization_msgs::Marker::DELETEALL;
    a.markers.push_back(d);
  }
  a.markers.push_back(floorMarker(stamp));
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    look_[i] = classify(w, i, moving_speed_, standing_tilt_);
    a.markers.push_back(dominoMarker(i));
  }
  return a;
}

void MarkerPublisher::publishAll(const core::World& w, const ros::Time& stamp) {
  send(fullArray(w, stamp, true), stamp);
}

void MarkerPublisher::send(const visualization_msgs::MarkerArray& a, const ros::Time& stamp) {
  pub_.publish(a);
  if (!bag_ || !bag_->isOpen()) return;
  if (mode_ != "shared") {
    bag_->write(bag_topic_, stamp, a);
    return;
  }
  // a bag replays on other machines: the shared mesh file goes in as its triangles
  visualization_msgs::MarkerArray inline_copy = a;
  for (visualization_msgs::Marker& m : inline_copy.markers) {
    if (m.type != visualization_msgs::Marker::MESH_RESOURCE) continue;
    m.type = visualization_msgs::Marker::TRIANGLE_LIST;
    m.mesh_resource.clear();
    m.points = meshOf(static_cast<std::size_t>(m.id - 1));
  }
  bag_->write(bag_topic_, stamp, inline_copy);
}

std::size_t MarkerPublisher::update(const core::World& w, const ros::Time& stamp, bool contact_markers,
                                    bool refresh_all) {
  stamp_ = stamp;
  // nobody looks: no work at all (a new subscriber gets the whole array, coloured then)
  if (!wanted()) return 0;
  visualization_msgs::MarkerArray a;
  // a refresh: the floor and every domino (no DELETEALL), so that a bag played from the
  // middle or a viewer that joins late draws the whole scene within one refresh period
  if (refresh_all) a.markers.push_back(floorMarker(stamp));
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    const DominoLook l = classify(w, i, moving_speed_, standing_tilt_);
    if (l == look_[i] && !refresh_all) continue;
    look_[i] = l;
    a.markers.push_back(dominoMarker(i));
  }
  if (contact_markers || had_contacts_) {
    visualization_msgs::Marker m = worldMarker(prefix_, "contacts", visualization_msgs::Marker::SPHERE_LIST, stamp);
    if (!contact_markers) m.action = visualization_msgs::Marker::DELETE;
    m.scale.x = m.scale.y = m.scale.z = 0.003;
    m.color = rgba(0.9, 0.1, 0.1);
    if (contact_markers) {
      w.currentContacts(contacts_);
      for (const core::ContactInfo& c : contacts_) m.points.push_back(toPoint(c.geom.point));
    }
    had_contacts_ = contact_markers;
    a.markers.push_back(m);
  }
  if (a.markers.empty()) return 0;
  send(a, stamp);
  return a.markers.size();
}

}  // namespace ros_bridge
}  // namespace domino_sim
