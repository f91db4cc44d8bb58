// Forces stage: gravity starts each awake body's sums, a contact pushes b and pulls a by the
// same force (the floor only pushes), and the torques are r x F about each centre.
#include <gtest/gtest.h>

#include "domino_sim/core/forces.h"
#include "sim_test_context.h"

using namespace domino_sim::core;

TEST(Forces, GravityThenActionAndReaction) {
  SimConfig cfg;
  cfg.scene.count = 2;
  const Scene sc = dominoRow(cfg);
  const Model m = buildModel(cfg, sc);
  SimState st;
  st.x = {Vec3(0.0, 0.0, 0.02), Vec3(0.015, 0.001, 0.021)};
  st.q = {Quat::Identity(), Quat::Identity()};
  st.v = {Vec3(0.2, 0.0, 0.0), Vec3::Zero()};
  st.w = {Vec3(0.0, 5.0, 0.0), Vec3::Zero()};
  BodyWork bw;
  bw.R = {Mat3::Identity(), Mat3::Identity()};
  bw.f.assign(2, Vec3::Constant(7.0));
  bw.tau.assign(2, Vec3::Constant(7.0));
  for (int i = 0; i < 2; ++i) applyGravity(m, i, bw);
  EXPECT_NEAR(bw.f[0].z(), -cfg.solver.gravity * m.shapes[0].mass.mass, 1e-15);
  EXPECT_EQ(bw.tau[0], Vec3::Zero());

  ContactGeom g;
  g.depth = 2e-4;
  g.normal = Vec3(1.0, 0.0, 0.0);
  g.point = Vec3(0.0075, 0.0005, 0.04);
  Vec3 delta_t = Vec3::Zero();
  const Vec3 f0 = bw.f[0], f1 = bw.f[1];
  const ContactForce cf = applyContactForce(m.lawOf(0, 1), 0, 1, g, cfg.solver.dt, delta_t, st, bw);
  EXPECT_GT(cf.fn, 0.0);
  EXPECT_LT(cf.vn, 0.0) << "a approaches b";
  EXPECT_NEAR(((bw.f[0] - f0) + (bw.f[1] - f1)).norm(), 0.0, 1e-15) << "action = -reaction";
  EXPECT_NEAR((bw.tau[1] - (g.point - st.x[1]).cross(cf.force)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((bw.tau[0] + (g.point - st.x[0]).cross(cf.force)).norm(), 0.0, 1e-15);
  EXPECT_GT(delta_t.norm(), 0.0) << "the sliding velocity stretches the tangential spring";

  // the floor (a = -1) pushes b only
  const Vec3 before0 = bw.f[0];
  ContactGeom fl;
  fl.depth = 5e-6;
  fl.normal = Vec3::UnitZ();
  fl.point = Vec3(0.015, 0.001, 0.0);
  Vec3 dtf = Vec3::Zero();
  const ContactForce ff = applyContactForce(m.floorLawOf(1), -1, 1, fl, cfg.solver.dt, dtf, st, bw);
  EXPECT_NEAR(ff.fn, m.floorLawOf(1).kn * fl.depth, 1e-15);
  EXPECT_EQ(bw.f[0], before0);
}
