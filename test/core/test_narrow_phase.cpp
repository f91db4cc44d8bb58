// Narrow phase: the oriented-box test gates the midway solve; a miss forgets the warm start,
// a near pair gets its geometry and the counters say what was done.
#include <gtest/gtest.h>

#include "domino_sim/core/narrow_phase.h"
#include "sim_test_context.h"

using namespace domino_sim::core;

TEST(NarrowPhase, BoxTestGatesTheSolveAndAMissForgetsTheWarmStart) {
  SimConfig cfg;
  cfg.scene.count = 2;
  cfg.scene.position_noise = 0.0;
  const Model m = buildModel(cfg, dominoRow(cfg));
  SimState st;
  const double c = 0.0216;
  st.x = {Vec3(0.0, 0.0, c), Vec3(0.0, 0.0, c)};
  const Mat3 tilt = domino_sim::test::rotY(0.35);
  st.q = {Quat(tilt), Quat::Identity()};
  BodyWork bw;
  bw.R = {tilt, Mat3::Identity()};
  // b just touched by a's top edge
  st.x[1].x() = worldSupport(m.shapeOf(0), Pose{st.x[0], tilt}, Vec3::UnitX()).x() + 0.00385 - 2e-4;
  PairContact pc;
  WorldStats stats;
  solvePair(m, 0, 1, st, bw, 7, pc, stats);
  EXPECT_TRUE(pc.near);
  EXPECT_EQ(pc.solved, 7u);
  EXPECT_GT(pc.state.geom.depth, 0.0);
  EXPECT_LT(pc.state.geom.depth, 2e-4);
  EXPECT_GT(pc.hist.count, 0);
  EXPECT_EQ(stats.pair_tests, 1u);
  EXPECT_EQ(stats.pair_solves, 1u);
  EXPECT_EQ(stats.cold_starts, 1u) << "a new pair starts cold";
  solvePair(m, 0, 1, st, bw, 8, pc, stats);
  EXPECT_EQ(stats.cold_starts, 1u) << "then warm";
  // far apart: the boxes miss, no solve, the warm start is forgotten
  st.x[1].x() += 0.05;
  solvePair(m, 0, 1, st, bw, 9, pc, stats);
  EXPECT_FALSE(pc.near);
  EXPECT_EQ(pc.hist.count, 0);
  EXPECT_EQ(stats.pair_tests, 3u);
  EXPECT_EQ(stats.pair_solves, 2u);
}
