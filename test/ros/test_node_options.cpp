// The node's option table: config/node.yaml documents every option at its default with its
// unit and range, and validateOptions checks the table's ranges (no ROS master needed).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>

#include "domino_sim/ros_bridge/params.h"

using namespace domino_sim;
using namespace domino_sim::ros_bridge;

namespace {
std::string nodeYaml() { return std::string(DOMINO_SIM_SOURCE_DIR) + "/config/node.yaml"; }
}  // namespace

TEST(NodeOptions, NodeYamlMatchesTheTable) {
  const YAML::Node y = YAML::LoadFile(nodeYaml());
  std::set<std::string> in_yaml;
  for (const auto& kv : y) in_yaml.insert(kv.first.as<std::string>());
  std::set<std::string> in_table;
  for (const OptionInfo& o : nodeOptionTable()) in_table.insert(o.key);
  EXPECT_EQ(in_yaml, in_table);

  // every value, read through the table, is the table's default
  NodeOptions loaded;
  loaded.tf_rate = 5.0;  // must be overwritten by the file
  std::vector<std::string> warnings;
  ASSERT_EQ(nodeParamTable().loadYaml(nodeYaml(), true, loaded, &warnings), "");
  EXPECT_TRUE(warnings.empty());
  const NodeOptions d;
  for (const OptionInfo& o : nodeOptionTable()) {
    EXPECT_EQ(*nodeParamTable().get(loaded, o.key), o.def) << o.key;
    EXPECT_EQ(*nodeParamTable().get(d, o.key), o.def) << o.key;
  }
  EXPECT_EQ(validateOptions(d), "");

  // each line's comment says "(unit); range"
  std::ifstream in(nodeYaml());
  std::string line;
  std::set<std::string> documented;
  while (std::getline(in, line)) {
    const auto colon = line.find(':'), hash = line.find('#');
    if (line.empty() || line[0] == '#' || colon == std::string::npos || hash == std::string::npos) continue;
    const std::string key = line.substr(0, colon);
    const core::ParamTable<NodeOptions>::Entry* e = nodeParamTable().find(key);
    ASSERT_NE(e, nullptr) << key;
    EXPECT_NE(line.find("(" + e->info.unit + "); " + e->info.range, hash), std::string::npos)
        << key << ": the comment should say (" << e->info.unit << "); " << e->info.range;
    documented.insert(key);
  }
  EXPECT_EQ(documented, in_table);
}

TEST(NodeOptions, Defaults) {
  const NodeOptions d;
  EXPECT_EQ(d.real_time_factor, 1.0);
  EXPECT_EQ(d.tf_rate, 60.0);
  EXPECT_EQ(d.marker_mode, "auto");
  EXPECT_EQ(d.bag, "domino_sim.bag");
  EXPECT_EQ(d.mesh_resolution, 8);
  EXPECT_TRUE(d.auto_push);
  EXPECT_EQ(d.marker_moving_speed, 5e-3);
  EXPECT_EQ(d.marker_standing_tilt, 2.0 * M_PI / 180.0);
}

TEST(NodeOptions, ValidationNamesTheKeyAndTheRange) {
  NodeOptions o;
  o.tf_rate = 0.0;
  EXPECT_EQ(validateOptions(o), "tf_rate: 0 is out of range; allowed [1, 1000] Hz");
  o = NodeOptions();
  o.marker_mode = "sprites";
  EXPECT_EQ(validateOptions(o), "marker_mode: 'sprites' is not allowed; allowed auto|mesh|shared|box");
  o = NodeOptions();
  o.clock_start = 0.0;
  EXPECT_EQ(validateOptions(o), "clock_start: 0 is out of range; allowed (0, 1e9] s");
  o = NodeOptions();
  o.marker_standing_tilt = 2.0;
  EXPECT_EQ(validateOptions(o), "marker_standing_tilt: 2 is out of range; allowed (0, 1.5708] rad");
  o = NodeOptions();
  o.mesh_resolution = 33;
  EXPECT_EQ(validateOptions(o), "mesh_resolution: 33 is out of range; allowed [1, 32]");
}

TEST(NodeOptions, FinishEnergyIsRetiredWithAWarning) {
  NodeOptions o;
  std::vector<std::string> warnings;
  EXPECT_EQ(nodeParamTable().set(o, "finish_energy", 1e-8, &warnings), "");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("end_quiet_time"), std::string::npos);
}

TEST(NodeOptions, TypedSetKeepsTheOptionsOnFailure) {
  NodeOptions o;
  const core::ParamTable<NodeOptions>& t = nodeParamTable();
  EXPECT_EQ(t.set(o, "mesh_resolution", 4.0), "");  // an integral double for an int key
  EXPECT_EQ(o.mesh_resolution, 4);
  EXPECT_EQ(t.set(o, "tf_rate", std::int64_t{30}), "");  // an int for a double key
  EXPECT_EQ(o.tf_rate, 30.0);
  EXPECT_NE(t.set(o, "mesh_resolution", 4.5).find("not an integer"), std::string::npos);
  EXPECT_NE(t.set(o, "bag", 3.0).find("bag"), std::string::npos);
  EXPECT_NE(t.set(o, "colour", 3.0).find("unknown key 'colour'"), std::string::npos);
  EXPECT_EQ(o.mesh_resolution, 4);
  EXPECT_EQ(o.bag, "domino_sim.bag");
}

TEST(NodeOptions, FramePrefixIsNormalisedOrRefusedByName) {
  std::string p = "left";
  EXPECT_EQ(normalizeFramePrefix(&p), "");
  EXPECT_EQ(p, "left/");
  p = "/scenes/left/";
  EXPECT_EQ(normalizeFramePrefix(&p), "");
  EXPECT_EQ(p, "scenes/left/");
  p = "";
  EXPECT_EQ(normalizeFramePrefix(&p), "");
  EXPECT_EQ(p, "");
  p = "left side";
  EXPECT_EQ(normalizeFramePrefix(&p),
            "frame_prefix: 'left side' is not allowed; allowed empty, or letters, digits, _ and / (e.g. left/)");
  EXPECT_EQ(p, "");
  p = "a//b";
  EXPECT_NE(normalizeFramePrefix(&p), "");
  EXPECT_EQ(p, "");
  EXPECT_EQ(NodeOptions().frame_prefix, "");
  EXPECT_TRUE(NodeOptions().publish_clock);
}
