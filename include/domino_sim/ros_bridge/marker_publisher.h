// /domino_sim/markers (visualization_msgs/MarkerArray): each domino drawn as its
// superquadric surface (a triangle mesh, frame-locked to its TF frame, so that it needs no
// update when it moves), coloured by state (standing, toppling, resting); the floor; and,
// optionally, the current contact points. A new scene starts with DELETEALL. Nothing is
// built without a subscriber (or a bag being recorded), and per tick only the dominoes whose
// colour changed are sent, with a full refresh (floor and every domino) on the node's
// refresh ticks; a new subscriber gets the whole array. Markers are self-contained (the
// triangles inline); only an explicit marker_mode shared names a local mesh file, and even
// then the bag gets the triangles.
#pragma once

#include <ros/node_handle.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "domino_sim/core/world.h"
#include "domino_sim/ros_bridge/bag_recorder.h"
#include "domino_sim/ros_bridge/params.h"

namespace domino_sim {
namespace ros_bridge {

enum class DominoLook : std::uint8_t { kStanding = 0, kToppling = 1, kResting = 2 };

/// Classify a domino: toppling while it moves (awake, and its speed or spin times radius above
/// moving_speed, m/s), else standing (tilt below standing_tilt, rad) or resting. The node
/// passes its options marker_moving_speed and marker_standing_tilt.
DominoLook classify(const core::World& w, std::size_t i, double moving_speed, double standing_tilt);

class MarkerPublisher {
 public:
  MarkerPublisher(ros::NodeHandle& pnh, BagRecorder* bag);
  /// A new scene: build the domino drawing, send DELETEALL and everything.
  void setScene(const core::World& w, const NodeOptions& opt, const ros::Time& stamp);
  /// Per TF tick: colours that changed, contact points when enabled; with refresh_all the
  /// floor and every domino as well. Returns markers sent.
  std::size_t update(const core::World& w, const ros::Time& stamp, bool contact_markers,
                     bool refresh_all = false);
  /// Send the whole array now (e.g. when recording starts).
  void publishAll(const core::World& w, const ros::Time& stamp);
  /// Frame prefix (frame_prefix option): markers in <prefix>world and <prefix>domino_<i>.
  void setFramePrefix(const std::string& prefix) { prefix_ = prefix; }
  /// "mesh", "shared" or "box": how dominoes are drawn in this scene.
  const std::string& mode() const { return mode_; }

 private:
  bool wanted() const { return pub_.getNumSubscribers() > 0 || (bag_ && bag_->isOpen()); }
  visualization_msgs::Marker dominoMarker(std::size_t i) const;
  visualization_msgs::Marker floorMarker(const ros::Time& stamp) const;
  visualization_msgs::MarkerArray fullArray(const core::World& w, const ros::Time& stamp, bool delete_all);
  void send(const visualization_msgs::MarkerArray& a, const ros::Time& stamp);

  ros::Publisher pub_;
  BagRecorder* bag_;
  std::string bag_topic_;
  std::string prefix_;  // frame prefix  // the resolved topic name, as a bag of a subscriber would have it
  std::string mode_ = "mesh";
  // per shape of the scene (a layout may have several sizes and squarenesses)
  std::vector<std::vector<geometry_msgs::Point>> meshes_;  // triangle list, body frame
  std::vector<std::string> mesh_files_;                    // shared mode: file:// URI of the STL
  std::vector<core::Vec3> sizes_;                          // full box size (m)
  const std::vector<geometry_msgs::Point>& meshOf(std::size_t body) const;
  int shapeOf(std::size_t body) const;
  double row_start_ = 0.0, row_end_ = 0.0;  // x extent of the dominoes (m)
  double y_min_ = 0.0, y_max_ = 0.0;        // y extent
  std::vector<DominoLook> look_;
  double moving_speed_ = 0.0, standing_tilt_ = 0.0;  // from NodeOptions, set by setScene
  bool had_contacts_ = false;
  const core::World* world_ = nullptr;  // the scene, for new subscribers
  ros::Time stamp_;
  std::vector<core::ContactInfo> contacts_;
};

}  // namespace ros_bridge
}  // namespace domino_sim
