// Model: built once from config and scene: the contact law of each material pair (series
// stiffness, reduced mass), margins and the grid cell from the named settings.
#include <gtest/gtest.h>

#include <cmath>

#include "domino_sim/core/model.h"
#include "sim_test_context.h"

using namespace domino_sim::core;

TEST(Model, LawsPerMaterialPairAndTheFloor) {
  SimConfig cfg;
  Scene sc = dominoRow(cfg);
  sc.shapes.push_back(domino_sim::test::shapeDef(Vec3(0.01, 0.02, 0.04), Vec3(4, 4, 4), 631.0));
  sc.bodies[3].shape = 1;
  const Model m = buildModel(cfg, sc);
  const double m0 = sc.shapes[0].mass.mass, m1 = sc.shapes[1].mass.mass;
  const PairLaw& l01 = m.lawOf(2, 3);
  EXPECT_DOUBLE_EQ(l01.kn, 0.5 * cfg.contact.kn) << "series stiffness of two equal particles";
  EXPECT_DOUBLE_EQ(l01.cn, 2.0 * cfg.contact.eta_n * std::sqrt(m0 * m1 / (m0 + m1) * l01.kn));
  EXPECT_DOUBLE_EQ(l01.mu, cfg.contact.mu_dd);
  EXPECT_DOUBLE_EQ(m.lawOf(3, 2).cn, l01.cn);
  const PairLaw& fl = m.floorLawOf(3);
  EXPECT_DOUBLE_EQ(fl.cn, 2.0 * cfg.contact.eta_n * std::sqrt(m1 * fl.kn)) << "the floor's mass is infinite";
  EXPECT_DOUBLE_EQ(fl.mu, cfg.contact.mu_df);
  EXPECT_EQ(m.bodyCount(), 30u);
  EXPECT_EQ(&m.shapeOf(3), &m.shapes[1].shape);
}

TEST(Model, MarginsFromTheNamedSettings) {
  SimConfig cfg;
  const Model m = buildModel(cfg, dominoRow(cfg));
  const double L = 0.5 * cfg.domino.thickness;
  EXPECT_DOUBLE_EQ(m.box_margin, std::min(cfg.solver.box_margin, cfg.solver.box_margin_ratio * L));
  EXPECT_DOUBLE_EQ(m.max_depth, cfg.solver.max_overlap_ratio * L);
  EXPECT_DOUBLE_EQ(m.fat_margin, cfg.solver.broadphase_margin);
  EXPECT_NEAR(m.cell_size, 2.0 * (m.radius[0] + m.box_margin + m.fat_margin), 1e-15);
  EXPECT_EQ(m.box_half[0], m.shapes[0].shape.half() + Vec3::Constant(m.box_margin));
  cfg.solver.box_margin = 1e-5;
  EXPECT_DOUBLE_EQ(buildModel(cfg, dominoRow(cfg)).box_margin, 1e-5);
}

TEST(Model, ABodyWithoutItsShapeIsRefusedByName) {
  SimConfig cfg;
  Scene sc = dominoRow(cfg);
  sc.bodies[4].shape = 2;
  try {
    buildModel(cfg, sc);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("body 5"), std::string::npos) << e.what();
  }
}
