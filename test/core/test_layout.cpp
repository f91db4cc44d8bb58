// Layouts: placement along paths, forks, growth, pose lists, and the checks that refuse a
// layout naming the element.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "domino_sim/core/layout.h"
#include "domino_sim/core/world.h"

using namespace domino_sim::core;

namespace {
Layout load(const std::string& yaml, const SimConfig& cfg = SimConfig()) {
  Layout l;
  const std::string err = loadLayoutText(yaml, cfg, &l);
  EXPECT_EQ(err, "") << yaml;
  return l;
}
std::string refuse(const std::string& yaml, const SimConfig& cfg = SimConfig()) {
  Layout l;
  const std::string err = loadLayoutText(yaml, cfg, &l);
  EXPECT_NE(err, "") << yaml;
  return err;
}
}  // namespace

TEST(Layout, AStraightSegmentIsThePapersRow) {
  const SimConfig cfg;
  const Layout l = load("path: [{straight: {count: 30}}]");
  ASSERT_EQ(l.dominoes.size(), 30u);
  const double pitch = (1.0 + cfg.scene.spacing_ratio) * cfg.domino.thickness;
  for (int i = 0; i < 30; ++i) {
    EXPECT_NEAR(l.dominoes[i].x, i * pitch, 1e-12);
    EXPECT_EQ(l.dominoes[i].y, 0.0);
    EXPECT_NEAR(l.dominoes[i].s, i * pitch, 1e-12);
  }
  // the same scene as dominoRow (same seed, same noise, same push)
  SimConfig c = cfg;
  const Scene a = dominoRow(c), b = layoutScene(c, l);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_NEAR((a.bodies[i].x - b.bodies[i].x).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR((a.bodies[i].v - b.bodies[i].v).norm(), 0.0, 1e-12) << i;
  }
  ASSERT_EQ(l.branches.size(), 1u);
  EXPECT_EQ(l.branches[0].name, "main");
  EXPECT_EQ(l.branches[0].dominoes.size(), 30u);
}

TEST(Layout, ArcsKeepTheirRadiusAndFaceAlongThePath) {
  const Layout l = load("path: [{arc: {radius: 0.2, angle: 90, count: 10}}]");
  ASSERT_EQ(l.dominoes.size(), 10u);
  // the centre of the circle is 0.2 m to the left of the start
  for (const LayoutDomino& d : l.dominoes) {
    EXPECT_NEAR(std::hypot(d.x, d.y - 0.2), 0.2, 1e-9);
    // heading = tangent: perpendicular to the radius
    EXPECT_NEAR(std::cos(d.yaw) * d.x + std::sin(d.yaw) * (d.y - 0.2), 0.0, 1e-9);
  }
  // ten dominoes spread over 90 degrees: the last at 9/10 of it (the first stands at the start)
  EXPECT_NEAR(l.dominoes.back().yaw, 0.9 * M_PI / 2, 1e-9);
  EXPECT_NEAR(l.dominoes.back().s, 0.2 * 0.9 * M_PI / 2, 1e-9);
  // right turns go the other way
  const Layout r = load("path: [{arc: {radius: 0.2, angle: -90, count: 10}}]");
  EXPECT_NEAR(r.dominoes.back().yaw, -0.9 * M_PI / 2, 1e-9);
  EXPECT_LT(r.dominoes.back().y, 0.0);
}

TEST(Layout, ArcsWithoutCountFillTheAngleAtTheSpacing) {
  const SimConfig cfg;
  const Layout l = load("path: [{straight: {count: 2}}, {arc: {radius: 0.3, angle: 180}}]");
  const double pitch = (1.0 + cfg.scene.spacing_ratio) * cfg.domino.thickness;
  const int arc = static_cast<int>(l.dominoes.size()) - 2;
  EXPECT_EQ(arc, static_cast<int>(std::floor(0.3 * M_PI / pitch)));
  for (std::size_t i = 1; i < l.dominoes.size(); ++i)
    EXPECT_NEAR(l.dominoes[i].s - l.dominoes[i - 1].s, pitch, 1e-12);
}

TEST(Layout, GrowthScalesEachDominoAndTheGap) {
  const SimConfig cfg;
  const Layout l = load("path: [{straight: {count: 5, growth: 1.5, spacing_ratio: 1.0}}]");
  const double T = cfg.domino.thickness;
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(l.dominoes[i].scale, std::pow(1.5, i), 1e-12);
  // centre distance: half of each thickness plus the gap of the domino that falls (s T_prev)
  for (int i = 1; i < 5; ++i) {
    const double Tp = T * l.dominoes[i - 1].scale, Tn = T * l.dominoes[i].scale;
    EXPECT_NEAR(l.dominoes[i].x - l.dominoes[i - 1].x, 0.5 * (Tp + Tn) + Tp, 1e-12);
  }
  const Scene sc = layoutScene(cfg, l);
  EXPECT_EQ(sc.shapes.size(), 5u);
  EXPECT_NEAR(sc.shapes[4].shape.half().z(), 0.5 * cfg.domino.height * std::pow(1.5, 4), 1e-12);
  EXPECT_GT(sc.bodies[4].x.z(), sc.bodies[0].x.z());
}

TEST(Layout, ForksStartTheirBranchesAfterTheForkDomino) {
  const Layout l = load(R"(
path:
  - straight: {count: 4}
  - fork:
      - {offset: 0.012, path: [{straight: {count: 3}}]}
      - {offset: -0.012, path: [{straight: {count: 5}}]}
)");
  ASSERT_EQ(l.dominoes.size(), 12u);
  ASSERT_EQ(l.branches.size(), 3u);
  EXPECT_EQ(l.branches[1].name, "main.1");
  EXPECT_EQ(l.branches[2].name, "main.2");
  EXPECT_EQ(l.branches[1].fork_domino, 3);
  EXPECT_EQ(l.branches[2].fork_domino, 3);
  EXPECT_EQ(l.branches[1].dominoes, (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(l.branches[2].dominoes.front(), 7);
  EXPECT_NEAR(l.dominoes[4].y, 0.012, 1e-12);
  EXPECT_NEAR(l.dominoes[7].y, -0.012, 1e-12);
  EXPECT_NEAR(l.dominoes[4].x, l.dominoes[8].x - (l.dominoes[8].x - l.dominoes[7].x), 1e-12);
  EXPECT_NEAR(l.dominoes[4].s, l.dominoes[7].s, 1e-12);
}

TEST(Layout, RepeatsAndSpiralsAndPoses) {
  // a serpentine: rows joined by half turns left and right
  const Layout r = load(
      "path: [{repeat: {times: 3, path: [{straight: {count: 2}}, {arc: {radius: 0.05, angle: 180, count: 4}},"
      " {straight: {count: 2}}, {arc: {radius: 0.05, angle: -180, count: 4}}]}}]");
  EXPECT_EQ(r.dominoes.size(), 36u);
  EXPECT_NEAR(r.dominoes.back().yaw, 0.0, 1e-9);
  // an inward spiral: its radius of curvature shrinks from 0.3 m to 0.1 m
  const Layout sp = load("path: [{spiral: {radius: 0.3, radius_end: 0.1, angle: 540}}]");
  ASSERT_GT(sp.dominoes.size(), 50u);
  EXPECT_NEAR(std::fmod(sp.dominoes.back().yaw, 2 * M_PI), M_PI, 0.2);
  const Layout p = load("dominoes: [{x: 0, y: 0, yaw: 0}, {x: 0.03, y: 0.01, yaw: 30, size: 1.2}]");
  ASSERT_EQ(p.dominoes.size(), 2u);
  EXPECT_NEAR(p.dominoes[1].yaw, M_PI / 6, 1e-12);
  EXPECT_EQ(p.dominoes[1].scale, 1.2);
  EXPECT_FALSE(p.is_path);
}

TEST(Layout, CsvPoseFiles) {
  const std::string path = testing::TempDir() + "/poses.csv";
  {
    std::ofstream f(path);
    f << "x,y,yaw_deg,size\n0,0,0,1\n0.03,0,0,1\n0.06,0.005,10,1.1\n";
  }
  Layout l;
  ASSERT_EQ(loadLayoutFile(path, SimConfig(), &l), "");
  ASSERT_EQ(l.dominoes.size(), 3u);
  EXPECT_NEAR(l.dominoes[2].yaw, 10 * M_PI / 180, 1e-12);
  {
    std::ofstream f(path);
    f << "0,0,0\n0.03,zero,0\n";
  }
  const std::string err = loadLayoutFile(path, SimConfig(), &l);
  EXPECT_NE(err.find("csv line 2"), std::string::npos) << err;
  std::remove(path.c_str());
}

TEST(Layout, BadLayoutsAreRefusedNamingTheElement) {
  struct Case {
    const char* yaml;
    std::vector<const char*> parts;
  };
  const std::vector<Case> cases = {
      {"path: [{straight: {count: 3, colour: red}}]", {"path[0].straight", "unknown key 'colour'"}},
      {"path: [{zigzag: {count: 3}}]", {"path[0]", "unknown segment 'zigzag'"}},
      {"path: [{arc: {radius: -1, angle: 90}}]", {"path[0].arc.radius", "-1 is out of range"}},
      {"path: [{straight: {count: 0}}]", {"path[0].straight.count", "0 is out of range"}},
      {"path: [{straight: {count: 3, spacing_ratio: 0.05}}]", {"overlap at the start", "domino 1", "domino 2"}},
      {"path: [{straight: {count: 3}}, {arc: {radius: 0.01, angle: 180}}]", {"path[1].arc", "overlap"}},
      {"path: [{straight: {count: 3}}, {arc: {radius: 0.5, angle: 1}}]", {"path[1].arc", "no domino fits"}},
      {"path: [{straight: {count: 3}}, {fork: [{path: [{straight: {count: 2}}]}]}]", {"path[1].fork", "at least two"}},
      {"path: [{straight: {count: 3}}, {fork: [{offset: 0.012, path: [{straight: {count: 2}}]}, {offset: 0.012, path: [{straight: {count: 2}}]}]}]",
       {"overlap", "path[1].fork[0].path[0].straight", "path[1].fork[1].path[0].straight"}},
      {"path: [{fork: [{path: [{straight: {count: 2}}]}, {path: [{straight: {count: 2}}]}]}]", {"fork", "needs a domino before it"}},
      {"path: [{straight: {count: 3}}, {fork: [{offset: 0.02, path: [{straight: {count: 1}}]}, {offset: -0.02, path: []}]}, ]",
       {"path[1].fork[1].path", "list of segments"}},
      {"path: [{straight: {count: 2}}, {fork: [{offset: 0.02, path: [{straight: {count: 1}}]}, {offset: -0.02, path: [{straight: {count: 1}}]}]}, {straight: {count: 1}}]",
       {"path[1]", "a fork ends its path"}},
      {"dominoes: [{x: 0, y: 0}, {x: 0.1, y: 0, z: 0.2}]", {"dominoes[1]", "does not stand on the floor"}},
      {"dominoes: [{x: 0, y: 0}, {x: 0.002, y: 0}]", {"domino 1 (dominoes[0]) and domino 2 (dominoes[1]) overlap"}},
      {"path: [{straight: {count: 2}}]\ndominoes: [{x: 0, y: 0}]", {"exactly one of path"}},
      {"pathh: []", {"unknown key 'pathh'"}},
      {"path: [{straight: {count: 2, squareness: 1}}]", {"path[0].straight.squareness", "[2, 40]"}},
      {"path: [{straight: {count: 2}}", {"not valid YAML"}},
  };
  for (const Case& c : cases) {
    const std::string err = refuse(c.yaml);
    for (const char* p : c.parts) EXPECT_NE(err.find(p), std::string::npos) << c.yaml << "\n -> " << err;
  }
}

TEST(Layout, ConfigKeyBuildsTheWorldAndRefusesBadFiles) {
  SimConfig cfg;
  cfg.scene.layout = testing::TempDir() + "/row.yaml";
  {
    std::ofstream f(cfg.scene.layout);
    f << "path: [{straight: {count: 6}}, {arc: {radius: 0.2, angle: 60}}]\n";
  }
  World w(cfg);
  EXPECT_GT(w.bodyCount(), 6u);
  EXPECT_EQ(sceneOf(cfg).bodies.size(), w.bodyCount());
  cfg.scene.layout = testing::TempDir() + "/missing.yaml";
  try {
    World bad(cfg);
    FAIL() << "a missing layout built a world";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
}
