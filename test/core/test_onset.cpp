// contact.onset_correction (doc/onset.md): the normal dashpot at a contact's first step.
// An explicit scheme's impulse over a contact is dt * sum_j F(t_j); the dashpot jumps from 0
// to c v at the onset, which falls tau before the first step that sees it, so the sum is off
// by c v (dt/2 - tau): zero on average over the onset phase, +-c v dt/2 for one collision.
// midpoint weights that first dashpot by 1/2 + tau/dt and removes it; fraction (tau/dt)
// removes the scatter too but leaves a bias of -c v dt/2 (half a step of dashpot missing).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "domino_sim/core/force.h"
#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::paperConfig;

namespace {

constexpr double kV0 = 0.5;     // approach speed (m/s)
constexpr double kPre = 1e-3;   // free flight before the onset (s), a whole number of steps
constexpr double kClipE = 0.5804;  // closed form with the clip at eta = 0.194 (test_force.cpp)

// The paper's settings without gravity, at time step dt, with the correction corr.
SimConfig freeFlight(OnsetCorrection corr, double dt) {
  SimConfig cfg = paperConfig();
  cfg.solver.gravity = 0.0;
  cfg.solver.dt = dt;
  cfg.contact.onset_correction = corr;
  return cfg;
}

// Steps w through one collision, to 5 steps after its last contact (AB3 carries the last
// forces two more steps).
void runThroughCollision(World& w) {
  bool touched = false;
  int after = 0;
  for (int k = 0; k < 100000 && after < 5; ++k) {
    EXPECT_TRUE(w.step());
    if (w.stats().contacts > 0) touched = true;
    else if (touched) ++after;
  }
  EXPECT_TRUE(touched);
}

// A [7 7 7] domino lying flat (thickness vertical) falls onto the floor at kV0 without
// gravity; the onset falls at kPre + phase * dt. Returns the restitution v_out / v_in.
double flatDrop(OnsetCorrection corr, double dt, double phase) {
  const SimConfig cfg = freeFlight(corr, dt);
  Scene sc;
  sc.shapes.push_back({dominoShape(cfg.domino), dominoMass(cfg.domino)});
  BodyInit b;
  b.q = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  b.x = Vec3(0, 0, 0.5 * cfg.domino.thickness + kV0 * (kPre + phase * dt));
  b.v = Vec3(0, 0, -kV0);
  sc.bodies = {b};
  World w(cfg, sc);
  runThroughCollision(w);
  return w.state().v[0].z() / kV0;
}

// two dominoes face to face closing at kV0
double faceCollision(OnsetCorrection corr, double dt, double phase) {
  const SimConfig cfg = freeFlight(corr, dt);
  Scene sc;
  sc.floor = false;
  sc.shapes.push_back({dominoShape(cfg.domino), dominoMass(cfg.domino)});
  const double a = 0.5 * cfg.domino.thickness, gap = kV0 * (kPre + phase * dt);
  BodyInit p, q;
  p.x = Vec3(-a - 0.5 * gap, 0, 0);
  q.x = Vec3(a + 0.5 * gap, 0, 0);
  p.v = Vec3(0.5 * kV0, 0, 0);
  q.v = Vec3(-0.5 * kV0, 0, 0);
  sc.bodies = {p, q};
  World w(cfg, sc);
  runThroughCollision(w);
  return (w.state().v[1].x() - w.state().v[0].x()) / kV0;
}

struct PhaseStats {
  double mean_err = 0.0;      // mean over phases of (e - exact) / exact
  double mean_abs_err = 0.0;  // mean over phases of |e - exact| / exact
  double sd = 0.0;            // sd over phases
};

template <class F>
PhaseStats overPhases(F collide, OnsetCorrection corr, double dt, int n) {
  std::vector<double> err;
  PhaseStats s;
  for (int k = 0; k < n; ++k) {
    err.push_back(collide(corr, dt, (k + 0.5) / n) / kClipE - 1.0);
    s.mean_err += err.back() / n;
    s.mean_abs_err += std::abs(err.back()) / n;
  }
  for (double e : err) s.sd += (e - s.mean_err) * (e - s.mean_err) / (n - 1);
  s.sd = std::sqrt(s.sd);
  return s;
}

}  // namespace

TEST(OnsetCorrection, DashpotWeight) {
  const double dt = 1e-4, vn = -0.5;
  // a quarter of the step in contact
  EXPECT_DOUBLE_EQ(onsetDashpotWeight(OnsetCorrection::kFraction, 0.25 * 0.5 * dt, vn, dt), 0.25);
  EXPECT_DOUBLE_EQ(onsetDashpotWeight(OnsetCorrection::kMidpoint, 0.25 * 0.5 * dt, vn, dt), 0.75);
  // in contact for longer than a step (deeper than v dt): tau = dt
  EXPECT_DOUBLE_EQ(onsetDashpotWeight(OnsetCorrection::kFraction, 1e-3, vn, dt), 1.0);
  EXPECT_DOUBLE_EQ(onsetDashpotWeight(OnsetCorrection::kMidpoint, 1e-3, vn, dt), 1.5);
  // off, separating, at rest: no change
  EXPECT_EQ(onsetDashpotWeight(OnsetCorrection::kNone, 1e-6, vn, dt), 1.0);
  EXPECT_EQ(onsetDashpotWeight(OnsetCorrection::kMidpoint, 1e-6, 0.5, dt), 1.0);
  EXPECT_EQ(onsetDashpotWeight(OnsetCorrection::kMidpoint, 1e-6, 0.0, dt), 1.0);
}

TEST(OnsetCorrection, OnlyTheFirstStepOfAContactAndOnlyWhenOn) {
  ContactSpec c;
  const PairLaw none = makePairLaw(c, 0.004, INFINITY, 0.9);
  c.onset_correction = OnsetCorrection::kMidpoint;
  const PairLaw mid = makePairLaw(c, 0.004, INFINITY, 0.9);
  const Vec3 n = Vec3::UnitZ(), v(0.0, 0.0, -0.5);
  const double depth = 1e-5, dt = 5e-5;  // tau = 2e-5 s: weight 0.5 + 0.4
  Vec3 s1 = Vec3::Zero(), s2 = Vec3::Zero(), s3 = Vec3::Zero();
  const ContactForce a = contactForce(none, n, depth, v, dt, s1, true);
  const ContactForce b = contactForce(none, n, depth, v, dt, s2, false);
  EXPECT_EQ(a.fn, b.fn);  // none: bit for bit Eq. (1), onset or not
  const ContactForce m = contactForce(mid, n, depth, v, dt, s3, true);
  EXPECT_NEAR(m.fn, mid.kn * depth + 0.9 * mid.cn * 0.5, 1e-12);
  Vec3 s4 = Vec3::Zero();
  EXPECT_EQ(contactForce(mid, n, depth, v, dt, s4, false).fn, b.fn);  // later steps: Eq. (1)
}

// The floor drop at dt = 2e-4 s (~15 steps per contact) and 5e-5 s: without the correction a
// single collision's restitution scatters with the onset phase (sd 2 eta omega dt / sqrt 12,
// 0.12% per 1e-5 s, bench/onset_error); with midpoint the scatter is gone and the mean |error|
// over phases falls to the truncation error (doc/onset.md). The mean over phases is not
// changed: the onset error averages out.
TEST(OnsetCorrection, MidpointRemovesThePhaseScatterOfAFloorDrop) {
  for (double dt : {5e-5, 2e-4}) {
    const PhaseStats none = overPhases(flatDrop, OnsetCorrection::kNone, dt, 8);
    const PhaseStats mid = overPhases(flatDrop, OnsetCorrection::kMidpoint, dt, 8);
    const PhaseStats frac = overPhases(flatDrop, OnsetCorrection::kFraction, dt, 8);
    SCOPED_TRACE(dt);
    EXPECT_GT(none.sd, 0.5 * 0.00122 * dt / 1e-5);  // the scatter is there (0.122% per 1e-5 s)
    EXPECT_LT(mid.sd, 0.25 * none.sd);
    EXPECT_LT(mid.mean_abs_err, 0.7 * none.mean_abs_err);
    EXPECT_NEAR(mid.mean_err, none.mean_err, 0.003);
    // fraction: no scatter, but half a step of dashpot impulse missing on average: e too high
    // by about eta omega dt (omega = 1085 rad/s)
    EXPECT_LT(frac.sd, 0.25 * none.sd);
    EXPECT_GT(frac.mean_err - none.mean_err, 0.5 * 0.194 * 1085 * dt);
  }
}

// The same for a domino-domino contact (the pair path) at dt = 1e-4 s.
TEST(OnsetCorrection, MidpointRemovesThePhaseScatterOfAPairCollision) {
  const PhaseStats none = overPhases(faceCollision, OnsetCorrection::kNone, 1e-4, 8);
  const PhaseStats mid = overPhases(faceCollision, OnsetCorrection::kMidpoint, 1e-4, 8);
  EXPECT_GT(none.sd, 0.01);
  EXPECT_LT(mid.sd, 0.25 * none.sd);
  EXPECT_LT(mid.mean_abs_err, 0.7 * none.mean_abs_err);
}
