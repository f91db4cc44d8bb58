// Sleeping and the awake set: still bodies leave it, touching a moving body keeps them, and
// a World's work per step follows the awake bodies: a row of 3,000 costs what a row of 100
// costs while the wave is in its first 100 dominoes, body-step for body-step.
#include <gtest/gtest.h>

#include "domino_sim/core/sleep.h"
#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;

TEST(AwakeSet, SortedCompactTruncate) {
  SimState st;
  st.awake.assign(10, 0);
  AwakeSet a;
  a.reset(10);
  for (int i : {7, 2, 9, 4}) a.add(i, st);
  EXPECT_EQ(a.sorted(), (std::vector<int>{2, 4, 7, 9}));
  st.awake[4] = 0;
  a.compact(st);
  EXPECT_EQ(a.list(), (std::vector<int>{2, 7, 9}));
  a.add(5, st);
  a.truncate(3);
  EXPECT_EQ(a.sorted(), (std::vector<int>{2, 7, 9}));
  EXPECT_EQ(st.awake[7], 1);
}

TEST(Sleep, StillBodiesSleepUnlessTheyTouchAMovingOne) {
  SimConfig cfg;
  cfg.scene.count = 3;
  const Model m = buildModel(cfg, dominoRow(cfg));
  SimState st;
  st.x.assign(3, Vec3::Zero());
  st.q.assign(3, Quat::Identity());
  st.v.assign(3, Vec3::Zero());
  st.w.assign(3, Vec3::Zero());
  st.awake.assign(3, 0);
  History h;
  h.resize(3);
  ContactCache c;
  c.reset(3, 4);
  const int k = c.create(1, 2);
  c.at(k).state.active = true;
  c.at(k).last_depth = 1e-5;
  AwakeSet a;
  a.reset(3);
  for (int i = 0; i < 3; ++i) a.add(i, st);
  SleepState s;
  s.resize(3);
  st.v[2] = Vec3(0.5, 0.0, 0.0);  // body 2 moves, and touches body 1
  const int steps = static_cast<int>(cfg.solver.sleep_time / cfg.solver.dt) + 2;
  for (int n = 0; n < steps; ++n) updateSleep(m, st, h, c, a, s);
  EXPECT_EQ(st.awake[0], 0) << "alone and still: asleep";
  EXPECT_EQ(h.count[0], 2) << "with the history of a body at rest";
  EXPECT_EQ(st.awake[1], 1) << "still, but touching a moving body";
  EXPECT_EQ(a.list(), (std::vector<int>{1, 2}));
  st.v[2].setZero();
  for (int n = 0; n < steps; ++n) updateSleep(m, st, h, c, a, s);
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(c.at(k).sleep_depth, 1e-5) << "a sleeping contact remembers its overlap";
}

TEST(Sleep, ContactDisturbsASleeperWhenItsOverlapChanges) {
  PairContact c;
  c.near = true;
  c.state.geom.depth = 1e-5;
  EXPECT_TRUE(disturbs(c, 2e-7)) << "a new touch";
  c.state.active = true;
  c.sleep_depth = 1e-5 - 1e-7;
  EXPECT_FALSE(disturbs(c, 2e-7));
  c.sleep_depth = 1e-5 - 3e-7;
  EXPECT_TRUE(disturbs(c, 2e-7));
  c.near = false;
  c.state.active = false;
  EXPECT_FALSE(disturbs(c, 2e-7));
}

// The wave in the first 100 dominoes of a long row is the same wave, at the same cost:
// the same body-steps, pair tests and solves, and the same states, bit for bit.
TEST(Sleep, CostFollowsTheWaveNotTheRow) {
  SimConfig cfg;
  cfg.scene.count = 100;
  SimConfig big = cfg;
  big.scene.count = 3000;
  World a(cfg), b(big);
  ASSERT_TRUE(domino_sim::test::runUntil(a, 0.9));
  ASSERT_TRUE(domino_sim::test::runUntil(b, 0.9));
  ASSERT_GT(a.metrics().front, 30);
  ASSERT_LT(a.metrics().front, 90);
  EXPECT_EQ(a.metrics().front, b.metrics().front);
  EXPECT_EQ(a.stats().body_steps, b.stats().body_steps);
  EXPECT_EQ(a.stats().pair_tests, b.stats().pair_tests);
  EXPECT_EQ(a.stats().pair_solves, b.stats().pair_solves);
  EXPECT_LT(a.stats().body_steps, 30u * a.state().steps) << "only the dominoes near the front move";
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.state().x[i], b.state().x[i]) << "domino " << i + 1;
    EXPECT_EQ(a.state().q[i].coeffs(), b.state().q[i].coeffs()) << "domino " << i + 1;
  }
}
