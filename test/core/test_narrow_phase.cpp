// Narrow phase: the oriented-box test gates the midway solve; a miss forgets the warm start,
// a near pair gets its geometry and the counters say what was done.
#include <gtest/gtest.h>

#include "domino_sim/core/narrow_phase.h"
#include "domino_sim/core/world.h"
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

// Kilometres from the origin a pair is solved as well as next to it: a row moved 2 km
// along x runs its wave with no failed solve (world coordinates used to eat the solver's
// last bits: at 1.5 km the row blew up at its first contact), and one pair at 10 km has the
// geometry it has at the origin.
TEST(NarrowPhase, FarFromTheOriginAsNearIt) {
  SimConfig cfg;
  Scene sc = dominoRow(cfg);
  for (BodyInit& b : sc.bodies) b.x.x() += 2000.0;
  World w(cfg, sc);
  ASSERT_TRUE(domino_sim::test::runUntil(w, 1.5)) << w.errorMessage();
  EXPECT_EQ(w.metrics().front, 30);
  EXPECT_EQ(w.stats().fallbacks, 0u);

  const Model m = buildModel(cfg, dominoRow(cfg));
  const Mat3 tilt = domino_sim::test::rotY(0.3);
  // b just touched by a's top edge
  const double gap = worldSupport(m.shapeOf(0), Pose{Vec3::Zero(), tilt}, Vec3::UnitX()).x() +
                     0.00385 - 2e-4;
  auto solveAt = [&](double x0) {
    SimState st;
    st.x = {Vec3(x0, 0.0, 0.0216), Vec3(x0 + gap, 0.001, 0.0216)};
    BodyWork bw;
    bw.R = {tilt, Mat3::Identity()};
    PairContact pc;
    WorldStats stats;
    for (int k = 0; k < 3; ++k) solvePair(m, 0, 1, st, bw, k, pc, stats);
    EXPECT_EQ(stats.fallbacks, 0u) << "x = " << x0;
    return pc.state.geom;
  };
  const ContactGeom g0 = solveAt(0.3), g1 = solveAt(10000.3);
  ASSERT_GT(g0.depth, 0.0);
  EXPECT_NEAR(g1.depth, g0.depth, 1e-12);
  EXPECT_LT((g1.normal - g0.normal).norm(), 1e-9);
  EXPECT_NEAR(g1.point.x() - 10000.0, g0.point.x(), 1e-9);
}
