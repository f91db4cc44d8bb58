// Bodies that start at rest share one settling trajectory, and that is exact: the same
// states and events as integrating every body, on rows of several spacings, shapes,
// integrators and mass models, also when a resting body is reached while it settles.
#include <gtest/gtest.h>

#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::runUntil;
using domino_sim::test::stateHash;

namespace {

struct Case {
  double spacing;
  double squareness;
  IntegratorType integrator;
  MassModel mass;
};

std::uint64_t eventHash(const std::vector<ContactEvent>& ev) {
  std::uint64_t h = 1469598103934665603ull;
  for (const ContactEvent& e : ev)
    for (double v : {static_cast<double>(e.body_a), static_cast<double>(e.body_b), e.time,
                     e.normal_force, e.overlap, e.point.x()})
      h = (h ^ std::hash<double>()(v)) * 1099511628211ull;
  return h;
}

}  // namespace

TEST(SharedSettling, SameTrajectoryAsIntegratingEveryBody) {
  const Case cases[] = {{0.3, 7.0, IntegratorType::kAB3, MassModel::kSuperquadric},
                        {1.0, 4.0, IntegratorType::kAB3, MassModel::kCuboid},
                        {2.6, 7.3, IntegratorType::kAB3, MassModel::kSuperquadric},
                        {1.8, 10.0, IntegratorType::kVerlet, MassModel::kSuperquadric},
                        {1.8, 2.0, IntegratorType::kEuler, MassModel::kCuboid}};
  for (const Case& c : cases) {
    SimConfig cfg;
    cfg.scene.count = 20;
    cfg.scene.spacing_ratio = c.spacing;
    cfg.scene.position_noise = c.spacing < 1.0 ? 1e-4 : 5e-4;
    cfg.domino.squareness = {c.squareness, c.squareness, c.squareness};
    cfg.domino.mass_model = c.mass;
    cfg.solver.integrator = c.integrator;
    const Scene sc = dominoRow(cfg);
    WorldOptions each;
    each.shared_settling = false;
    World shared(cfg, sc), every(cfg, sc, each);
    std::vector<ContactEvent> ev_s, ev_e;
    for (double t : {0.1, 0.3, 0.6}) {
      while (shared.time() < t - 1e-9) {
        ASSERT_TRUE(shared.step() && every.step()) << shared.errorMessage() << every.errorMessage();
        ev_s.insert(ev_s.end(), shared.events().begin(), shared.events().end());
        ev_e.insert(ev_e.end(), every.events().begin(), every.events().end());
        shared.clearEvents();
        every.clearEvents();
      }
      EXPECT_EQ(stateHash(shared), stateHash(every))
          << "s = " << c.spacing << ", [" << c.squareness << "], " << toString(c.integrator)
          << ", t = " << t;
    }
    EXPECT_EQ(ev_s.size(), ev_e.size());
    EXPECT_EQ(eventHash(ev_s), eventHash(ev_e));
    EXPECT_LT(shared.stats().body_steps, every.stats().body_steps)
        << "s = " << c.spacing << ", [" << c.squareness << "]: nothing was shared";
  }
}

// A body reached while its group settles (here: pushed) joins with the settling state.
TEST(SharedSettling, ABodyReachedWhileSettlingJoinsExactly) {
  SimConfig cfg;
  cfg.scene.count = 12;
  const Scene sc = dominoRow(cfg);
  WorldOptions each;
  each.shared_settling = false;
  World shared(cfg, sc), every(cfg, sc, each);
  for (World* w : {&shared, &every}) {
    ASSERT_TRUE(runUntil(*w, 0.02));  // within sleep_time: the group still settles
    w->push(6, 12.0);
    ASSERT_TRUE(runUntil(*w, 0.5));
  }
  EXPECT_EQ(stateHash(shared), stateHash(every));
  EXPECT_GT(shared.tilt(6), 0.3) << "the pushed domino fell";
}

// A standing row costs one body while it settles: its representative.
TEST(SharedSettling, AStandingRowCostsOneBody) {
  SimConfig cfg;
  cfg.scene.count = 2000;
  cfg.scene.omega0 = 0.0;
  World w(cfg);
  EXPECT_EQ(w.awakeBodies().size(), 0u);
  ASSERT_TRUE(runUntil(w, 0.1));
  EXPECT_EQ(w.stats().body_steps, 0u);
  EXPECT_EQ(w.stats().contacts, 2000) << "every domino stands on the floor";
  w.push(0, 10.0);
  ASSERT_TRUE(runUntil(w, 0.6));
  EXPECT_GT(w.metrics().front, 10);
}
