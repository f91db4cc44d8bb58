#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::paperConfig;
using domino_sim::test::runUntil;
using domino_sim::test::stateHash;
using domino_sim::test::tiltedDomino;

namespace {

double deg(double rad) { return rad * 180.0 / M_PI; }

}  // namespace

TEST(World, LoneStandingDominoStaysStandingTenSeconds) {
  SimConfig cfg = paperConfig();  // sleeping off: the body is integrated every step
  World w(cfg, tiltedDomino(cfg, 0.0));
  const Vec3 x0 = w.state().x[0];
  ASSERT_TRUE(runUntil(w, 10.0));
  EXPECT_LT(w.tilt(0), 1e-9);
  EXPECT_LT((w.state().x[0] - x0).head<2>().norm(), 1e-9) << "creeping";
  EXPECT_NEAR(w.state().x[0].z(), x0.z(), 1e-9);
  EXPECT_LT(w.state().v[0].norm(), 1e-9);
  EXPECT_EQ(w.stats().awake, 1);
}

class CriticalTilt : public ::testing::TestWithParam<double> {};

// Released at rest a little below its critical tilt a domino rocks back, a little above it
// falls; for equal exponents p the critical tilt is atan((T/H)^(p/(p-2))).
TEST_P(CriticalTilt, RocksBackBelowFallsAbove) {
  const double p = GetParam();
  SimConfig cfg = paperConfig();
  cfg.domino.squareness = {p, p, p};
  const double crit = criticalTiltEqualExponents(0.5 * cfg.domino.thickness,
                                                 0.5 * cfg.domino.height, p);
  {
    World w(cfg, tiltedDomino(cfg, 0.95 * crit));
    double max_tilt = 0.0, min_tilt = 1.0;
    for (int k = 0; k < 20000; ++k) {
      ASSERT_TRUE(w.step());
      max_tilt = std::max(max_tilt, w.tilt(0));
      min_tilt = std::min(min_tilt, w.tilt(0));
    }
    EXPECT_LT(max_tilt, crit) << "p = " << p;
    EXPECT_LT(min_tilt, 0.3 * crit) << "p = " << p << ": did not rock back";
  }
  {
    World w(cfg, tiltedDomino(cfg, 1.05 * crit));
    ASSERT_TRUE(runUntil(w, 1.5));
    EXPECT_GT(deg(w.tilt(0)), 60.0) << "p = " << p << ": did not fall";
  }
}

INSTANTIATE_TEST_SUITE_P(Exponents, CriticalTilt, ::testing::Values(4.0, 7.0, 20.0));

TEST(World, QuaternionsStayNormalized) {
  for (IntegratorType it : {IntegratorType::kAB3, IntegratorType::kVerlet, IntegratorType::kEuler}) {
    SimConfig cfg = paperConfig();
    cfg.solver.integrator = it;
    World w(cfg);
    double worst = 0.0;
    for (int k = 0; k < 12000; ++k) {
      ASSERT_TRUE(w.step());
      if (k % 100 == 0)
        for (const Quat& q : w.state().q) worst = std::max(worst, std::abs(q.norm() - 1.0));
    }
    EXPECT_LT(worst, 1e-14) << toString(it);
  }
}

TEST(World, SameSeedSameTrajectoryBitForBit) {
  SimConfig cfg = paperConfig();
  cfg.solver.sleep = true;
  World a(cfg), b(cfg);
  ASSERT_TRUE(runUntil(a, 0.4));
  ASSERT_TRUE(runUntil(b, 0.4));
  EXPECT_EQ(stateHash(a), stateHash(b));
  const auto& ta = a.metrics().contact_times;
  const auto& tb = b.metrics().contact_times;
  ASSERT_EQ(ta.size(), tb.size());
  EXPECT_EQ(std::memcmp(ta.data(), tb.data(), ta.size() * sizeof(double)), 0);
  cfg.scene.seed = 2;
  World c(cfg);
  ASSERT_TRUE(runUntil(c, 0.4));
  EXPECT_NE(stateHash(a), stateHash(c));
}

TEST(World, FreeFallIsExactForConstantAcceleration) {
  for (IntegratorType it : {IntegratorType::kAB3, IntegratorType::kVerlet}) {
    SimConfig cfg = paperConfig();
    cfg.solver.integrator = it;
    Scene sc = tiltedDomino(cfg, 0.0);
    sc.floor = false;
    sc.bodies[0].v = Vec3(0.1, 0.0, 0.5);
    World w(cfg, sc);
    const Vec3 x0 = w.state().x[0];
    ASSERT_TRUE(runUntil(w, 0.2));
    const double t = w.state().time;
    const Vec3 x = x0 + t * Vec3(0.1, 0.0, 0.5) - 0.5 * 9.81 * t * t * Vec3::UnitZ();
    EXPECT_LT((w.state().x[0] - x).norm(), 1e-12) << toString(it);
  }
}

// A body spinning freely about an axis close to its intermediate principal axis tumbles;
// the integrators must converge at their order to a fine-step reference.
TEST(World, IntegratorsConvergeAtTheirOrder) {
  auto run = [](IntegratorType it, double dt) {
    SimConfig cfg = paperConfig();
    cfg.solver.integrator = it;
    cfg.solver.gravity = 0.0;
    cfg.solver.dt = dt;
    Scene sc = tiltedDomino(cfg, 0.0);
    sc.floor = false;
    sc.bodies[0].w = Vec3(3.0, 20.0, 1.0);
    World w(cfg, sc);
    runUntil(w, 0.1);
    return w.state().q[0];
  };
  const Quat ref = run(IntegratorType::kAB3, 1e-6);
  struct Case { IntegratorType it; double order; };
  for (Case c : {Case{IntegratorType::kAB3, 3.0}, Case{IntegratorType::kVerlet, 2.0},
                 Case{IntegratorType::kEuler, 1.0}}) {
    const double e1 = run(c.it, 2e-4).angularDistance(ref);
    const double e2 = run(c.it, 1e-4).angularDistance(ref);
    const double rate = std::log2(e1 / e2);
    EXPECT_NEAR(rate, c.order, 0.3) << toString(c.it) << " errors " << e1 << " " << e2;
  }
}

TEST(World, AngularMomentumConservedInFreeTumbling) {
  SimConfig cfg = paperConfig();
  cfg.solver.gravity = 0.0;
  Scene sc = tiltedDomino(cfg, 0.0);
  sc.floor = false;
  sc.bodies[0].w = Vec3(3.0, 20.0, 1.0);
  World w(cfg, sc);
  auto L = [&w]() {
    const Mat3 R = w.state().q[0].toRotationMatrix();
    return Vec3(R * w.mass(0).inertia.cwiseProduct(w.state().w[0]));
  };
  const Vec3 L0 = L();
  const double e0 = w.kineticEnergy();
  ASSERT_TRUE(runUntil(w, 1.0));
  EXPECT_LT((L() - L0).norm(), 1e-6 * L0.norm());
  EXPECT_NEAR(w.kineticEnergy(), e0, 1e-5 * e0);
}

TEST(World, BlowUpIsDetectedAndStateStaysFinite) {
  SimConfig cfg = paperConfig();
  cfg.solver.gravity = 0.0;
  // two spheres driven into each other far faster than the soft springs can stop
  World w(cfg, domino_sim::test::twoSpheres(0.01, 631.0, 0.0201, 200.0));
  bool failed = false;
  for (int k = 0; k < 100 && !failed; ++k) failed = !w.step();
  ASSERT_TRUE(failed);
  EXPECT_EQ(w.status(), WorldStatus::kError);
  EXPECT_NE(w.errorMessage().find("numerical blow-up"), std::string::npos) << w.errorMessage();
  EXPECT_NE(w.errorMessage().find("max_overlap_ratio"), std::string::npos) << w.errorMessage();
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    EXPECT_TRUE(w.state().x[i].allFinite());
    EXPECT_TRUE(w.state().q[i].coeffs().allFinite());
  }
  const auto steps = w.state().steps;
  EXPECT_FALSE(w.step());
  EXPECT_EQ(w.state().steps, steps) << "a failed world must not advance";
}

TEST(World, AThinDominoLandingFlatIsNotABlowUp) {
  // T = 2 mm: the last domino lands flat on its face with nothing to lean on and sinks its
  // soft spring ~0.5 mm, more than half its half thickness; that converges with dt (0.549 mm
  // at 5e-5 s, 0.506 mm at 1e-5 s), so it is the model, not an instability: the floor's depth
  // is exact at any depth and its bound is the smallest full length (2 mm x 0.5)
  SimConfig cfg = paperConfig();
  cfg.domino.thickness = 0.002;
  World w(cfg, dominoRow(cfg));
  double deepest = 0.0;
  std::vector<ContactInfo> cs;
  for (int k = 0; k < 80000 && w.status() != WorldStatus::kError; ++k) {
    ASSERT_TRUE(w.step()) << w.errorMessage();
    if (k % 10 == 0) {
      w.currentContacts(cs);
      for (const ContactInfo& c : cs)
        if (c.body_a == 0) deepest = std::max(deepest, c.geom.depth);
    }
  }
  EXPECT_GT(deepest, 0.5 * 0.5 * cfg.domino.thickness);  // beyond the old bound (pair's)
  EXPECT_LT(deepest, 0.5 * cfg.domino.thickness);
  EXPECT_EQ(w.status(), WorldStatus::kRunning);
}

TEST(World, ABodyDrivenThroughTheFloorIsABlowUp) {
  SimConfig cfg = paperConfig();
  Scene sc = domino_sim::test::twoSpheres(0.01, 631.0, 0.05, 0.0);
  sc.floor = true;
  sc.bodies.resize(1);
  sc.bodies[0].x = Vec3(0.0, 0.0, 0.0101);
  sc.bodies[0].v = Vec3(0.0, 0.0, -60.0);
  World w(cfg, sc);
  bool failed = false;
  for (int k = 0; k < 200 && !failed; ++k) failed = !w.step();
  ASSERT_TRUE(failed);
  EXPECT_NE(w.errorMessage().find("and the floor exceeds the bound 0.01 m"), std::string::npos) << w.errorMessage();
  EXPECT_NE(w.errorMessage().find("raise kn"), std::string::npos) << w.errorMessage();
}

TEST(World, RejectsNonFiniteBodyState) {
  SimConfig cfg = paperConfig();
  World w(cfg);
  EXPECT_THROW(w.setBodyState(0, Vec3(NAN, 0, 0), Quat::Identity(), Vec3::Zero(), Vec3::Zero()),
               std::invalid_argument);
  EXPECT_TRUE(w.state().x[0].allFinite());
}

TEST(World, StandingRowFallsAsleepAndPushWakesIt) {
  SimConfig cfg;  // sleeping on (the default)
  cfg.scene.omega0 = 0.0;
  cfg.scene.count = 10;
  World w(cfg);
  ASSERT_TRUE(runUntil(w, 0.2));
  EXPECT_EQ(w.stats().awake, 0);
  const Vec3 x0 = w.state().x[0];
  w.push(0, 10.0);
  ASSERT_TRUE(w.step());
  EXPECT_EQ(w.stats().awake, 1);
  ASSERT_TRUE(runUntil(w, 1.2));
  EXPECT_EQ(w.metrics().front, 10) << "the push must start a wave through the sleeping row";
  EXPECT_NE(w.state().x[0], x0);
}

// The wave is chaotic in detail: a round-off difference (1e-18 m) grows a thousandfold
// every ~15 ms, so two runs that differ in anything (here: whether resting bodies are
// skipped) end with intrinsic speeds ~0.5% apart. Their means over seeds must agree.
TEST(World, SleepingDoesNotChangeTheWave) {
  double sum_on = 0.0, sum_off = 0.0;
  std::uint64_t steps_on = 0, steps_off = 0;
  const int seeds = 4;
  for (int seed = 1; seed <= seeds; ++seed) {
    SimConfig on;
    on.scene.seed = seed;
    SimConfig off = on;
    off.solver.sleep = false;
    World a(on), b(off);
    ASSERT_TRUE(runUntil(a, 1.0));
    ASSERT_TRUE(runUntil(b, 1.0));
    const double pitch = a.scene().pitch;
    const double va = intrinsicSpeed(waveSpeeds(a.metrics().contact_times, pitch));
    const double vb = intrinsicSpeed(waveSpeeds(b.metrics().contact_times, pitch));
    ASSERT_TRUE(std::isfinite(va) && std::isfinite(vb));
    sum_on += va / seeds;
    sum_off += vb / seeds;
    steps_on += a.stats().body_steps;
    steps_off += b.stats().body_steps;
  }
  EXPECT_NEAR(sum_on, sum_off, 0.01 * sum_off);
  EXPECT_LT(steps_on, 0.9 * steps_off) << "sleeping should skip resting bodies";
}

TEST(World, ContactEventsBeginAndEndInPairs) {
  SimConfig cfg = paperConfig();
  cfg.scene.count = 8;
  World w(cfg);
  w.setFloorEvents(false);
  int begins = 0, ends = 0;
  std::uint32_t last_first_pair = 0;
  for (int k = 0; k < 20000; ++k) {
    ASSERT_TRUE(w.step());
    for (const ContactEvent& e : w.events()) {
      ASSERT_GT(e.body_a, 0u);
      ASSERT_LT(e.body_a, e.body_b);
      if (e.kind == ContactEventKind::kBegin) {
        ++begins;
        EXPECT_GT(e.normal_force, 0.0);
        EXPECT_GT(e.height, 0.0);
        EXPECT_LT(e.height, cfg.domino.height);
        if (e.body_b == e.body_a + 1 && e.body_a > last_first_pair) {
          EXPECT_EQ(e.body_a, last_first_pair + 1) << "wave skipped a pair";
          last_first_pair = e.body_a;
        }
      } else {
        ++ends;
        EXPECT_GE(e.duration, 0.0);
      }
    }
    w.clearEvents();
  }
  EXPECT_EQ(last_first_pair, 7u);
  EXPECT_GE(begins, 7);
  EXPECT_LE(begins - ends, 7) << "more contacts open than neighbour pairs";
}

// The paper's scene at its three spacings: the wave reaches the last domino, contacts come
// in order, the first contact is high on the struck domino, and the intrinsic speed is of
// the size every model of this scene gives (0.93-1.10 m/s for rigid blocks, see
// ../shared/peers; the paper's Fig. 2 shows ~1 m/s).
TEST(Wave, PaperSceneReachesTheEnd) {
  for (double s : {1.0, 1.8, 2.6}) {
    SimConfig cfg;
    cfg.scene.spacing_ratio = s;
    World w(cfg);
    ASSERT_TRUE(runUntil(w, 1.5));
    const WaveMetrics& m = w.metrics();
    EXPECT_EQ(m.front, 30) << "s = " << s;
    for (std::size_t k = 1; k < m.contact_times.size(); ++k)
      EXPECT_GT(m.contact_times[k], m.contact_times[k - 1]);
    for (double h : m.contact_heights) {
      EXPECT_GT(h, 0.75 * cfg.domino.height);
      EXPECT_LT(h, cfg.domino.height);
    }
    const double v = intrinsicSpeed(waveSpeeds(m.contact_times, w.scene().pitch));
    EXPECT_GT(v, 0.8) << "s = " << s;
    EXPECT_LT(v, 1.25) << "s = " << s;
    EXPECT_EQ(w.stats().fallbacks, 0u);
  }
}

// The paper's blockiness study (its Figs. 6-7): with the mass and inertia of the cuboid for
// every shape, the first-contact point sits higher and the wave runs faster as the
// exponents grow, most of all between [2 2 2] and [4 4 4].
TEST(Wave, BlockinessRaisesContactHeightAndSpeed) {
  double prev_v = 0.0, prev_h = 0.0;
  for (double e : {2.0, 4.0, 10.0}) {
    SimConfig cfg;
    cfg.domino.squareness = {e, e, e};
    cfg.domino.mass_model = MassModel::kCuboid;
    World w(cfg);
    ASSERT_TRUE(runUntil(w, 1.5));
    const WaveMetrics& m = w.metrics();
    ASSERT_EQ(m.front, 30) << "e = " << e;
    double h = 0.0;
    for (double x : m.contact_heights) h += x / m.contact_heights.size();
    const double v = intrinsicSpeed(waveSpeeds(m.contact_times, w.scene().pitch));
    EXPECT_GT(h, prev_h + 0.01 * cfg.domino.height) << "e = " << e;
    EXPECT_GT(v, prev_v + 0.01) << "e = " << e;
    prev_h = h;
    prev_v = v;
  }
}

// World::elasticEnergy: the springs of Eqs. (1)-(2) with the law's series stiffnesses, at the
// current poses. A domino standing at its static floor overlap d holds 1/2 k_n d^2 (k_n the
// floor law's). Two spheres released from an overlap without damping or gravity trade it for
// kinetic energy, kinetic + elastic staying what the spring held to 9e-5 of it (an overlap one
// step behind the poses would be off by 2%); set sliding as well, they load the tangential
// spring, whose first-order update lets the sum drift by ~1.5e-3 of it while it sticks.
TEST(World, ElasticEnergyIsTheContactSprings) {
  {
    const SimConfig cfg = paperConfig();
    World w(cfg, tiltedDomino(cfg, 0.0));
    const double d = domino_sim::core::staticFloorOverlap(cfg, w.mass(0).mass);
    const double e = 0.5 * w.model().floorLawOf(0).kn * d * d;
    EXPECT_NEAR(w.elasticEnergy(), e, 1e-9 * e);
    ASSERT_TRUE(runUntil(w, 0.2));
    EXPECT_NEAR(w.elasticEnergy(), e, 1e-6 * e);
  }
  SimConfig cfg = paperConfig();
  cfg.solver.gravity = 0.0;
  cfg.solver.dt = 1e-5;
  cfg.contact.eta_n = cfg.contact.eta_t = 0.0;
  cfg.contact.mu_dd = 1.0;  // the tangential spring sticks for the first half of the contact
  const double r = 0.01, d0 = 1e-5;
  const Scene sc = domino_sim::test::twoSpheres(r, 631.0, 2.0 * r - d0, 0.0);
  for (const double slide : {0.0, 1e-2}) {
    World w(cfg, sc);
    const PairLaw& law = w.model().lawOf(0, 1);
    EXPECT_NEAR(w.elasticEnergy(), 0.5 * law.kn * d0 * d0, 1e-12 * law.kn * d0 * d0);
    w.setBodyState(1, w.state().x[1], w.state().q[1], Vec3(0.0, slide, 0.0), Vec3::Zero());
    const double e0 = w.kineticEnergy() + w.elasticEnergy();
    double worst = 0.0, tangential = 0.0;
    std::vector<ContactInfo> cs;
    // until the spheres are apart at the poses now (slide: while the spring sticks, 0.5 ms)
    for (int n = 0; n < (slide > 0.0 ? 50 : 10000) && w.step(); ++n) {
      w.currentContacts(cs);
      const double el = w.elasticEnergy();
      if (cs.empty() || el == 0.0) break;
      worst = std::max(worst, std::abs(w.kineticEnergy() + el - e0));
      tangential = std::max(tangential, el - 0.5 * law.kn * cs[0].geom.depth * cs[0].geom.depth);
    }
    if (slide > 0.0) {
      EXPECT_LT(worst, 3e-3 * e0);
      EXPECT_GT(tangential, 0.01 * e0) << "the tangential spring took no energy";
    } else {
      EXPECT_LT(worst, 2e-4 * e0);
      EXPECT_LT(tangential, 1e-12 * e0);
    }
  }
}
