#include "domino_sim/ros_bridge/params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <set>

#include "domino_sim/core/params.h"

namespace domino_sim {
namespace ros_bridge {

namespace {

using B = core::ParamBounds;

core::ParamTable<NodeOptions> buildTable() {
  core::ParamTable<NodeOptions> t;
  t.group("publishing");
  t.real("real_time_factor", "-", B::closed(0.0, 1000.0), 1.0,
         "simulated seconds per wall second; 0 = as fast as possible",
         [](auto& o) -> auto& { return o.real_time_factor; });
  t.real("tf_rate", "Hz", B::closed(1.0, 1000.0), 60.0, "TF, markers and /clock rate in simulated time",
         [](auto& o) -> auto& { return o.tf_rate; });
  t.real("state_rate", "Hz", B::closed(0.1, 100.0), 10.0, "wave_state rate in simulated time",
         [](auto& o) -> auto& { return o.state_rate; });
  t.real("tf_refresh_period", "s", B::closed(0.01, 100.0), 1.0,
         "every frame and every marker (floor, dominoes) is republished this often (in simulated and in wall time)",
         [](auto& o) -> auto& { return o.tf_refresh_period; });
  t.boolean("auto_push", true, "start the scene with domino 1 pushed (else call ~push)",
            [](auto& o) -> auto& { return o.auto_push; });
  t.boolean("floor_events", true, "publish domino-floor contact events",
            [](auto& o) -> auto& { return o.floor_events; });
  t.boolean("contact_markers", false, "draw the current contact points",
            [](auto& o) -> auto& { return o.contact_markers; });
  t.text("frame_prefix", "empty, or letters, digits, _ and / (e.g. left/)", "",
         "prefix of every TF frame and marker frame_id (left/: left/world, left/domino_3, left/floor); empty: the plain names",
         [](auto& o) -> auto& { return o.frame_prefix; });
  t.boolean("publish_clock", true, "publish /clock (false: another node's clock drives this one's viewers)",
            [](auto& o) -> auto& { return o.publish_clock; });
  t.group("markers");
  t.choice("marker_mode", {"auto", "mesh", "shared", "box"}, "auto",
           "domino drawing: own mesh, one shared local mesh file (bags get the mesh inline), or boxes (auto: mesh up to mesh_max_count, then boxes)",
           [](auto& o) -> auto& { return o.marker_mode; });
  t.integer("mesh_resolution", "-", 1, 32, 8, "cells per box-face edge of a domino mesh (12 n^2 triangles)",
            [](auto& o) -> auto& { return o.mesh_resolution; });
  t.integer("mesh_max_count", "-", 0, 100000, 200, "auto mode draws per-domino meshes up to this many dominoes",
            [](auto& o) -> auto& { return o.mesh_max_count; });
  t.real("marker_moving_speed", "m/s", B::openLo(0.0, 10.0), 5e-3,
         "a domino is drawn as toppling when its speed or spin times radius exceeds this",
         [](auto& o) -> auto& { return o.marker_moving_speed; });
  t.real("marker_standing_tilt", "rad", B::openLo(0.0, 1.5708), 0.03490658503988659,
         "a domino tilted less than this (2 degrees) is drawn as standing",
         [](auto& o) -> auto& { return o.marker_standing_tilt; });
  t.group("episodes");
  t.boolean("record", false, "record a bag from the start", [](auto& o) -> auto& { return o.record; });
  t.text("bag", "a writable file path", "domino_sim.bag", "bag path (relative: to the node's working directory)",
         [](auto& o) -> auto& { return o.bag; });
  t.boolean("record_overwrite", false, "recording may replace an existing file at bag (else it is refused)",
            [](auto& o) -> auto& { return o.record_overwrite; });
  t.boolean("shutdown_on_finish", false, "exit once the wave has finished",
            [](auto& o) -> auto& { return o.shutdown_on_finish; });
  t.real("clock_start", "s", B::openLo(0.0, 1e9), 1.0, "ROS time at the start of the first episode",
         [](auto& o) -> auto& { return o.clock_start; });
  t.retire("finish_energy",
           "finish_energy is no longer used and is ignored: the wave has finished when the last "
           "domino has been hit, or none for end_quiet_time, and no body moves faster than "
           "end_speed (config/paper.yaml)");
  return t;
}

// The ROS edge: an XmlRpc value as a typed value for key p. Numbers, bools and arrays go
// as they are; a string is text only for text keys and is parsed for the others (the ROS
// string of squareness, "7,7,4", or a number given as a string).
std::string fromXmlRpc(const core::ParamInfo& p, XmlRpc::XmlRpcValue& v, core::ParamValue* out) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeInt: *out = static_cast<std::int64_t>(static_cast<int>(v)); return "";
    case XmlRpc::XmlRpcValue::TypeDouble: *out = static_cast<double>(v); return "";
    case XmlRpc::XmlRpcValue::TypeBoolean: *out = static_cast<bool>(v); return "";
    case XmlRpc::XmlRpcValue::TypeString: {
      const std::string s = static_cast<std::string>(v);
      if (p.type == core::ParamType::kEnum || p.type == core::ParamType::kString) {
        *out = s;
        return "";
      }
      return core::parseParam(p, s, out);
    }
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::vector<double> l;
      for (int i = 0; i < v.size(); ++i) {
        if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt) l.push_back(static_cast<int>(v[i]));
        else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble) l.push_back(static_cast<double>(v[i]));
        else return p.key + ": list items must be numbers; allowed " + p.range;
      }
      *out = std::move(l);
      return "";
    }
    default: return p.key + ": unsupported value type; allowed " + p.range;
  }
}

// Every key of a table that is set on the server: typed, checked, applied one by one (a bad
// value keeps what cfg had). Retired keys give their warning.
template <typename Config>
void loadTable(const ros::NodeHandle& pnh, const core::ParamTable<Config>& table, Config* cfg,
               std::set<std::string>* known, std::vector<std::string>* errors,
               std::vector<std::string>* warnings) {
  for (const auto& e : table.entries()) {
    known->insert(e.info.key);
    if (!pnh.hasParam(e.info.key)) continue;
    XmlRpc::XmlRpcValue x;
    pnh.getParam(e.info.key, x);
    core::ParamValue v;
    std::string err = fromXmlRpc(e.info, x, &v);
    if (err.empty()) err = table.set(*cfg, e.info.key, v);
    if (!err.empty()) errors->push_back(err + "; keeping " + core::formatValue(e.get(*cfg)));
  }
  for (const core::RetiredParam& r : table.retired()) {
    known->insert(r.key);
    if (pnh.hasParam(r.key) && warnings) warnings->push_back(r.message);
  }
}

}  // namespace

NodeOptions::NodeOptions() { nodeParamTable().applyDefaults(*this); }

const core::ParamTable<NodeOptions>& nodeParamTable() {
  static const core::ParamTable<NodeOptions> t = buildTable();
  return t;
}

const std::vector<core::ParamInfo>& nodeOptionTable() { return nodeParamTable().infos(); }

std::string validateOptions(const NodeOptions& o) { return nodeParamTable().validate(o); }

std::string normalizeFramePrefix(std::string* prefix) {
  std::string p = *prefix;
  while (!p.empty() && p.front() == '/') p.erase(0, 1);
  if (!p.empty() && p.back() != '/') p += '/';
  const bool bad = p.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_/") !=
                       std::string::npos ||
                   p.find("//") != std::string::npos;
  if (bad) {
    const std::string err = "frame_prefix: '" + *prefix +
                            "' is not allowed; allowed empty, or letters, digits, _ and / (e.g. left/)";
    prefix->clear();
    return err;
  }
  *prefix = p;
  return "";
}

void loadParams(const ros::NodeHandle& pnh, core::SimConfig* cfg, NodeOptions* opt,
                std::vector<std::string>* errors, std::vector<std::string>* warnings) {
  std::set<std::string> known;
  // scene and physics: the core's table, one key at a time (a bad key keeps its default)
  loadTable(pnh, core::simParamTable(), cfg, &known, errors, warnings);
  const std::string cross = core::validateConfig(*cfg);
  if (!cross.empty()) {
    errors->push_back(cross + "; using the paper's defaults for the scene");
    *cfg = core::SimConfig();
  }
  // the node's own options
  loadTable(pnh, nodeParamTable(), opt, &known, errors, warnings);

  const std::string fp_err = normalizeFramePrefix(&opt->frame_prefix);
  if (!fp_err.empty()) errors->push_back(fp_err + "; keeping ''");

  // unknown private keys (dynamic_reconfigure's own entries are expected)
  std::vector<std::string> names;
  pnh.getParamNames(names);
  const std::string ns = pnh.getNamespace() + "/";
  for (const std::string& full : names) {
    if (full.compare(0, ns.size(), ns) != 0) continue;
    const std::string key = full.substr(ns.size());
    if (key.find('/') != std::string::npos) continue;  // nested: not ours to judge
    if (!known.count(key))
      errors->push_back("unknown parameter '" + full + "' (ignored); see config/paper.yaml and config/node.yaml for the keys");
  }
}

}  // namespace ros_bridge
}  // namespace domino_sim
