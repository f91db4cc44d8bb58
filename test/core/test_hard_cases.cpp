// Hard cases (issue 7): the first domino pushed at 10x and 100x the paper's angular velocity,
// a domino dropped from 1 m onto the row, and a 60 s run after the wave. Through the impacts the
// bodies' energy (kinetic plus m g z) must never rise above its value right after the push;
// after the wave the model's energy (the bodies' plus the contact springs') must never rise;
// quaternions stay unit, and, with sleeping on (the default), resting dominoes do not creep.
// What does not pass (creep and a slow energy gain with sleeping off, the upright drop stopped
// by the overlap bound) is measured in doc/accuracy.md ("Hard cases"), not asserted here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "domino_sim/core/params.h"
#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;

namespace {

/// Energy without input may not rise by more than this (J): m g dz of one domino for
/// dz = 0.2 um, against a row's mechanical energy of ~1e-2 J. Round-off is ~1e-14 J.
constexpr double kEnergyTol = 1e-8;

/// What the bodies carry: kinetic and m g z. Through impacts it is checked against its start:
/// the model's energy (below) is not bounded by its start there, since a contact first seen
/// with overlap d0 (up to the approach speed times dt) holds 1/2 k_n d0^2 that no force has
/// paid for, the explicit onset's gain (seeds 1..8: up to 7.7e-5 J at the 10x push, 2.1e-5 J
/// at the tilted drop; doc/accuracy.md), which the collision then dissipates with much more.
double bodyEnergy(const World& w) { return w.kineticEnergy() + w.potentialEnergy(); }

/// The model's mechanical energy: the bodies' and the contact springs' (World::elasticEnergy,
/// ~1e-5 J in the fallen row). Without impacts this is what cannot rise: KE + PE alone rises by
/// up to 2.7e-8 J after the wave while a settling domino's contacts unload (doc/accuracy.md).
double energy(const World& w) { return bodyEnergy(w) + w.elasticEnergy(); }

double worstQuatError(const World& w) {
  double e = 0.0;
  for (const Quat& q : w.state().q) e = std::max(e, std::abs(q.norm() - 1.0));
  return e;
}

bool finiteState(const World& w) {
  const SimState& s = w.state();
  for (std::size_t i = 0; i < w.bodyCount(); ++i)
    if (!s.x[i].allFinite() || !s.q[i].coeffs().allFinite() || !s.v[i].allFinite() ||
        !s.w[i].allFinite())
      return false;
  return true;
}

/// What a run did, checked every step.
struct Watch {
  double e0 = 0.0;         ///< bodies' energy at the start (right after the push)
  double above = -1e300;   ///< largest bodyEnergy(t) - e0
  double quat = 0.0;       ///< largest | |q| - 1 |
  bool finite = true;
};

/// Step w until time t or an error, watching energy and quaternions every step.
Watch runWatched(World& w, double t) {
  Watch r;
  r.e0 = bodyEnergy(w);
  while (w.time() < t - 1e-12 && w.step()) {
    r.above = std::max(r.above, bodyEnergy(w) - r.e0);
    r.quat = std::max(r.quat, worstQuatError(w));
  }
  r.finite = finiteState(w);
  return r;
}

/// The paper row standing (omega0 = 0), domino 1 set rotating about its leading bottom edge
/// with omega (rad/s): a scene built by hand, so omega may lie beyond the parameter table.
Scene pushedRow(const SimConfig& cfg, double omega) {
  SimConfig c = cfg;
  c.scene.omega0 = 0.0;
  Scene sc = dominoRow(c);
  BodyInit& b = sc.bodies.front();
  const auto vw = edgeRotationVelocity(sc.shapes[0], b.x, b.q, omega);
  b.v = vw.first;
  b.w = vw.second;
  return sc;
}

double waveSpeed(const World& w) {
  return intrinsicSpeed(waveSpeeds(w.metrics().contact_times, w.scene().pitch));
}

}  // namespace

// 10x the paper's push (100 rad/s, inside the table's [0, 200]): the wave runs the row, the
// energy never exceeds what the push gave, and the intrinsic wave speed forgets the push
// (the paper's point: v_inf depends on the spacing, not on how the wave was started).
TEST(HardCases, PushTenTimesThePaper) {
  const SimConfig cfg;  // the paper scene, sleeping on
  World base(cfg, pushedRow(cfg, cfg.scene.omega0));
  const Watch b = runWatched(base, 1.5);
  ASSERT_EQ(base.status(), WorldStatus::kRunning) << base.errorMessage();

  World w(cfg, pushedRow(cfg, 10.0 * cfg.scene.omega0));
  const Watch r = runWatched(w, 1.5);
  ASSERT_EQ(w.status(), WorldStatus::kRunning) << w.errorMessage();
  EXPECT_TRUE(r.finite);
  EXPECT_EQ(w.metrics().front, cfg.scene.count);
  EXPECT_LT(r.above, kEnergyTol) << "energy rose above the push's";
  EXPECT_LT(b.above, kEnergyTol) << "energy rose above the push's (paper push)";
  EXPECT_LT(r.quat, 1e-12);
  EXPECT_EQ(w.stats().fallbacks, 0u);
  const double v10 = waveSpeed(base), v100 = waveSpeed(w);
  ASSERT_TRUE(std::isfinite(v10) && std::isfinite(v100));
  // single seeds scatter by ~0.3% (doc/accuracy.md); 2% separates "forgets the push" from
  // "keeps it" (at 150 rad/s the same measure reads 1.17 m/s, +18%)
  EXPECT_NEAR(v100 / v10, 1.0, 0.02) << "v_inf " << v100 << " against " << v10;
}

// 100x (1000 rad/s, beyond the table): the top of domino 1 moves at ~43 m/s, 2 mm per step.
// At the paper's stiffness and step the run must stop with the blow-up message (overlap
// bound), not go on with NaN; following the message (kn x100, dt / 10) it runs.
TEST(HardCases, PushHundredTimesThePaper) {
  {
    const SimConfig cfg;
    World w(cfg, pushedRow(cfg, 100.0 * cfg.scene.omega0));
    const Watch r = runWatched(w, 0.01);
    ASSERT_EQ(w.status(), WorldStatus::kError);
    EXPECT_LT(w.time(), 0.002);
    EXPECT_NE(w.errorMessage().find("numerical blow-up"), std::string::npos) << w.errorMessage();
    EXPECT_NE(w.errorMessage().find("raise kn"), std::string::npos) << w.errorMessage();
    EXPECT_TRUE(r.finite);
    EXPECT_LT(r.above, kEnergyTol);
  }
  {
    SimConfig cfg;
    cfg.contact.kn = 100.0 * cfg.contact.kn;
    cfg.contact.kt = 100.0 * cfg.contact.kt;
    cfg.solver.dt = cfg.solver.dt / 10.0;
    World w(cfg, pushedRow(cfg, 100.0 * SimConfig().scene.omega0));
    const Watch r = runWatched(w, 0.03);
    ASSERT_EQ(w.status(), WorldStatus::kRunning) << w.errorMessage();
    EXPECT_TRUE(r.finite);
    EXPECT_GE(w.metrics().front, 5);  // the blow-through has reached several dominoes
    EXPECT_LT(r.above, kEnergyTol);
    EXPECT_LT(r.quat, 1e-12);
    EXPECT_LT(bodyEnergy(w), 0.5 * r.e0);  // collisions dissipate
  }
}

class DroppedDomino : public ::testing::TestWithParam<std::pair<double, bool>> {};

// One more domino of the same shape, its bottom 1 m above the floor over the middle of the
// standing row (domino 15), tilted about y; it lands at ~4.4 m/s. Without a push the row is
// at rest, so the drop is the only motion; with the push the wave runs too.
TEST_P(DroppedDomino, LandsWithoutEnergyGainOrBlowUp) {
  const double tilt = GetParam().first;
  const bool push = GetParam().second;
  SimConfig cfg;
  if (!push) cfg.scene.omega0 = 0.0;
  Scene sc = dominoRow(cfg);
  BodyInit b;
  b.shape = 0;
  const double c = sc.shapes[0].shape.half().z();
  b.x = Vec3(14.0 * sc.pitch, 0.0, 1.0 + c);
  b.q = Quat(Eigen::AngleAxisd(tilt, Vec3::UnitY()));
  sc.bodies.push_back(b);
  World w(cfg, sc);
  const std::size_t d = sc.bodies.size() - 1;
  const Watch r = runWatched(w, 3.0);
  ASSERT_EQ(w.status(), WorldStatus::kRunning) << w.errorMessage();
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.above, kEnergyTol);
  EXPECT_LT(r.quat, 1e-12);
  EXPECT_EQ(w.stats().fallbacks, 0u);
  // it landed: came down from 1 m and lies at rest below the centre height of a standing
  // domino, or, when the wave has knocked the row over under it, on the fallen row, whose
  // top is below a standing domino's (2c): its centre then lies below 3c (with the push, tilt
  // 0.5 rests on the fallen row with its centre at 25.2 mm; 23.8 mm with another seed)
  EXPECT_LT(w.state().x[d].z(), push ? 3.0 * c : c);
  EXPECT_GT(w.state().x[d].z(), 0.0);
  EXPECT_LT(w.state().v[d].norm(), 1e-3);
  // the landing knocked the row over (and with the push, the wave reached the end)
  if (push) EXPECT_EQ(w.metrics().front, cfg.scene.count);
  EXPECT_LT(bodyEnergy(w), r.e0 - 0.5 * w.mass(d).mass * cfg.solver.gravity);  // the fall's 1 m is gone
}

// Upright without a push is not here: the flat bottom landing on the top face of domino 15
// reaches a pair overlap of 2.3 mm (the same at dt / 2 and dt / 4), beyond the 1.925 mm bound,
// and stops as a blow-up (doc/accuracy.md, "Hard cases").
INSTANTIATE_TEST_SUITE_P(
    Tilts, DroppedDomino,
    ::testing::Values(std::make_pair(0.5, false), std::make_pair(M_PI / 2, false),
                      std::make_pair(0.0, true), std::make_pair(0.5, true)));

// The paper row, 60 s, seeds 1..8: after the wave (over by ~1 s) the model's energy does not
// rise (its largest rise over seeds 1..8 is 3.7e-9 J; KE + PE alone rises by up to 2.7e-8 J),
// every body falls asleep, and over the last 30 s nothing moves (sleeping freezes the resting
// bodies; with sleeping off they creep, doc/accuracy.md). ~1 s a seed.
class SixtySecondsAfterTheWave : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(SixtySecondsAfterTheWave, Sleeping) {
  SimConfig cfg;
  cfg.scene.seed = GetParam();
  ASSERT_TRUE(cfg.solver.sleep);
  World w(cfg);
  ASSERT_TRUE(domino_sim::test::runUntil(w, 2.0)) << w.errorMessage();
  EXPECT_EQ(w.metrics().front, cfg.scene.count);
  // energy never rises: each E(t) against the lowest value before it (the bodies' energy
  // alone is followed the same way for the message only)
  double low = energy(w), rise = 0.0, quat = 0.0;
  double low_bodies = bodyEnergy(w), rise_bodies = 0.0;
  std::vector<Vec3> x30;
  std::vector<Quat> q30;
  double late_speed = 0.0;
  while (w.time() < 60.0 - 1e-12) {
    ASSERT_TRUE(w.step()) << w.errorMessage();
    const double e = energy(w);
    rise = std::max(rise, e - low);
    low = std::min(low, e);
    const double eb = bodyEnergy(w);
    rise_bodies = std::max(rise_bodies, eb - low_bodies);
    low_bodies = std::min(low_bodies, eb);
    if (w.state().steps % 100 == 0) quat = std::max(quat, worstQuatError(w));
    if (x30.empty() && w.time() >= 30.0 - 1e-12) {
      x30 = w.state().x;
      q30 = w.state().q;
    }
    if (!x30.empty()) late_speed = std::max(late_speed, w.maxSpeed());
  }
  EXPECT_LT(rise, kEnergyTol) << "J (KE + PE alone rose by " << rise_bodies << " J)";
  EXPECT_LT(quat, 1e-12);
  EXPECT_EQ(w.stats().awake, 0) << "still awake at 60 s";
  EXPECT_LT(late_speed, 1e-6) << "m/s, over the last 30 s";
  double drift = 0.0, turn = 0.0;
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    drift = std::max(drift, (w.state().x[i] - x30[i]).norm());
    turn = std::max(turn, w.state().q[i].angularDistance(q30[i]));
  }
  EXPECT_LT(drift / 30.0, 1e-6) << "m/s mean drift over the last 30 s";
  EXPECT_LT(turn, 1e-6) << "rad over the last 30 s";
}

INSTANTIATE_TEST_SUITE_P(Seeds, SixtySecondsAfterTheWave, ::testing::Range<std::uint64_t>(1, 9),
                         [](const ::testing::TestParamInfo<std::uint64_t>& p) {
                           return "seed" + std::to_string(p.param);
                         });
