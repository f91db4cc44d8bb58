// ROS parameters <-> SimConfig and NodeOptions: the only place that reads the parameter
// server. Scene and physics keys are the core's table (config/paper.yaml); the node's own
// options have a table of the same kind (core/param_table.h, src/ros/params.cpp), with unit,
// range, default and doc written once; config/node.yaml documents them.
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "domino_sim/core/config.h"
#include "domino_sim/core/param_table.h"

namespace domino_sim {
namespace ros_bridge {

/// The node's own options. NodeOptions() gives every field the table's default
/// (nodeParamTable()); ranges are there too.
struct NodeOptions {
  NodeOptions();
  double real_time_factor{};   ///< simulated s per wall s (-); 0 = as fast as possible
  double tf_rate{};            ///< TF, markers and /clock, in simulated time (Hz)
  double state_rate{};         ///< wave_state, in simulated time (Hz)
  double tf_refresh_period{};  ///< every frame is republished this often, sim and wall (s)
  bool auto_push{};            ///< start the scene with domino 1 pushed (else: push service)
  bool floor_events{};         ///< publish domino-floor contact events
  bool contact_markers{};      ///< draw the current contact points
  std::string marker_mode;     ///< auto|mesh|shared|box (auto: mesh up to mesh_max_count)
  int mesh_resolution{};       ///< cells per box face edge of a domino mesh (-)
  int mesh_max_count{};        ///< auto mode draws per-domino meshes up to this count (-)
  bool record{};               ///< record a bag from the start
  std::string bag;             ///< bag path (relative: to the node's working directory)
  bool record_overwrite{};     ///< recording may replace an existing file at bag (else refused)
  std::string frame_prefix;    ///< prefix of every TF frame and marker frame_id ("" or "left/")
  bool publish_clock{};        ///< publish /clock (false: another node's clock is used)
  bool shutdown_on_finish{};   ///< exit once the wave has finished (for batch runs)
  double clock_start{};        ///< ROS time of the first episode's start (s)
  /// a domino is drawn as toppling when its speed or its spin times radius exceeds this (m/s)
  double marker_moving_speed{};
  double marker_standing_tilt{};  ///< a domino tilted less than this is drawn as standing (rad)
};

/// The node's options: key, unit, range, default, doc and field of each.
const core::ParamTable<NodeOptions>& nodeParamTable();
/// Every option, in documentation order (nodeParamTable().infos()).
const std::vector<core::ParamInfo>& nodeOptionTable();
using OptionInfo = core::ParamInfo;

/// Read the private parameters, typed (XmlRpc int, double, bool, string, array; a string is
/// parsed only for a key that is not text, e.g. squareness "7,7,4"). Bad values are reported
/// in *errors (each naming the key, the value and its allowed range) and the default is kept;
/// unknown private keys are errors too. Retired keys (pair_window) add a warning to *warnings.
void loadParams(const ros::NodeHandle& pnh, core::SimConfig* cfg, NodeOptions* opt,
                std::vector<std::string>* errors, std::vector<std::string>* warnings = nullptr);

/// frame_prefix as used: leading '/' dropped, a trailing '/' added ("left" -> "left/"). A
/// prefix with other characters than letters, digits, _ and / (or "//") is cleared and the
/// message names the key, the value and what is allowed; else "".
std::string normalizeFramePrefix(std::string* prefix);

/// Check node options against the table; "" when usable, else a message naming the key and range.
std::string validateOptions(const NodeOptions& opt);

}  // namespace ros_bridge
}  // namespace domino_sim
