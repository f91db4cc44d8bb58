#include <gtest/gtest.h>

#include <cmath>

#include "domino_sim/core/force.h"
#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::paperConfig;
using domino_sim::test::twoSpheres;

namespace {

// sphere of about a [7 7 7] domino's mass, so a collision lasts ~43 steps as in the paper
constexpr double kR = 0.0117;
constexpr double kRho = 631.0;

struct Collision {
  double restitution;
  double duration;  // from overlap onset to overlap end, interpolated between steps (s)
};

// head-on collision of two equal spheres at closing speed 2 v, zero gravity; the initial
// gap puts the onset of contact at a chosen fraction `phase` of a time step
Collision collide(const SimConfig& cfg, double v, double phase) {
  const double gap = 2 * v * cfg.solver.dt * (2.0 + phase);
  World w(cfg, twoSpheres(kR, kRho, 2 * kR + gap, v));
  const double dt = cfg.solver.dt;
  double t_begin = NAN, t_end = NAN;
  double prev = 2 * kR - (w.state().x[1] - w.state().x[0]).norm();
  for (int k = 0; k < 4000; ++k) {
    EXPECT_TRUE(w.step());
    const double d = 2 * kR - (w.state().x[1] - w.state().x[0]).norm();
    const double t = w.state().time;
    if (prev <= 0.0 && d > 0.0 && std::isnan(t_begin)) t_begin = t - dt * d / (d - prev);
    if (prev > 0.0 && d <= 0.0 && std::isnan(t_end)) t_end = t - dt * d / (d - prev);
    prev = d;
  }
  const double vrel = w.state().v[1].x() - w.state().v[0].x();
  return {vrel / (2 * v), t_end - t_begin};
}

// The dashpot force jumps from 0 to 2 eta sqrt(m k) v at onset, and an explicit scheme sees
// the jump only at the next step: a single collision at the paper's dt is off by up to
// +-2-4% depending on where the onset falls between steps (doc/accuracy.md). Averaged over
// the onset phase the error is 0.1-0.2%. This is the mean over 20 phases.
Collision collideAveraged(const SimConfig& cfg, double v) {
  const int n = 20;
  Collision sum{0.0, 0.0};
  for (int k = 0; k < n; ++k) {
    const Collision c = collide(cfg, v, (k + 0.5) / n);
    sum.restitution += c.restitution / n;
    sum.duration += c.duration / n;
  }
  return sum;
}

SimConfig sphereConfig(double eta, bool clip) {
  SimConfig c = paperConfig();
  c.solver.gravity = 0.0;
  c.contact.eta_n = c.contact.eta_t = eta;
  c.contact.no_attraction = clip;
  return c;
}

// step until a contact has begun and every contact has ended again
bool stepThroughOneContact(World& w) {
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    if (!w.step()) return false;
    if (w.stats().contacts > 0) touched = true;
    else if (touched) return true;
  }
  return false;
}

double sphereMass() { return kRho * 4.0 / 3.0 * M_PI * kR * kR * kR; }

}  // namespace

class Restitution : public ::testing::TestWithParam<double> {};

// Without the max(0, .) the contact is the damped linear oscillator:
// e = exp(-pi eta / sqrt(1 - eta^2)), contact time pi / sqrt(k/m_eff (1 - eta^2)).
TEST_P(Restitution, WithoutClipMatchesDampedOscillator) {
  const double eta = GetParam();
  const Collision c = collideAveraged(sphereConfig(eta, false), 0.5);
  const double e = std::exp(-M_PI * eta / std::sqrt(1 - eta * eta));
  const double k = 0.5 * 1e4, m_eff = 0.5 * sphereMass();
  const double tc = M_PI / std::sqrt(k / m_eff * (1 - eta * eta));
  EXPECT_NEAR(c.restitution, e, 0.01 * e);
  EXPECT_NEAR(c.duration, tc, 0.01 * tc);
  EXPECT_NEAR(restitutionFromEta(eta), e, 1e-15);
}

// With the clip the force reaches zero while the overlap is still positive, at
// w_d t* = pi - atan(2 eta sqrt(1-eta^2) / (1 - 2 eta^2)), and the bodies fly apart with
// the velocity of that instant: e is higher than the oscillator's.
TEST_P(Restitution, WithClipMatchesForceZeroCrossing) {
  const double eta = GetParam();
  const Collision c = collideAveraged(sphereConfig(eta, true), 0.5);
  const double s = std::sqrt(1 - eta * eta);
  const double phase = M_PI - std::atan(2 * eta * s / (1 - 2 * eta * eta));
  const double e = std::exp(-eta / s * phase) * std::abs(std::cos(phase) - eta / s * std::sin(phase));
  EXPECT_NEAR(c.restitution, e, 0.01 * e);
  EXPECT_GT(c.restitution, std::exp(-M_PI * eta / s));
}

INSTANTIATE_TEST_SUITE_P(Eta, Restitution, ::testing::Values(0.095, 0.194, 0.325));

TEST(Restitution, PaperValues) {
  // the paper's eta = 0.194: 0.537 without the clip, about 0.580 with it
  EXPECT_NEAR(collideAveraged(sphereConfig(0.194, false), 0.5).restitution, 0.537, 0.005);
  EXPECT_NEAR(collideAveraged(sphereConfig(0.194, true), 0.5).restitution, 0.580, 0.005);
  // a finer step resolves the onset: single collisions converge to the closed form
  SimConfig fine = sphereConfig(0.194, true);
  fine.solver.dt = 2e-6;
  for (double phase : {0.1, 0.5, 0.9})
    EXPECT_NEAR(collide(fine, 0.5, phase).restitution, 0.5804, 0.0015);
  EXPECT_NEAR(etaFromRestitution(0.54), 0.1925, 1e-4);
  EXPECT_NEAR(restitutionFromEta(etaFromRestitution(0.34)), 0.34, 1e-14);
}

TEST(EnergyConservation, HeadOnSpheresWithoutDamping) {
  SimConfig cfg = sphereConfig(0.0, true);
  cfg.contact.mu_dd = cfg.contact.mu_df = 0.0;
  World w(cfg, twoSpheres(kR, kRho, 2 * kR + 1e-4, 0.5));
  const double e0 = w.kineticEnergy();
  ASSERT_TRUE(domino_sim::test::runUntil(w, 0.02));
  EXPECT_NEAR(w.kineticEnergy(), e0, 0.005 * e0);
}

// An edge of a spinning domino strikes the face of another: the contact force, applied on
// the line through the two support points, is the gradient of k delta^2 / 2, so without
// damping and friction the collision is elastic up to the time discretization. At the
// paper's step the contact lasts ~22 steps and a single collision loses 0.3-0.7% depending
// on where its onset falls between steps, so the paper-step check averages 10 onset phases;
// at dt = 1e-5 single collisions must be elastic to 0.05%.
double obliqueEnergyError(double dt, double shift) {
  SimConfig cfg = paperConfig();
  cfg.solver.dt = dt;
  cfg.solver.gravity = 0.0;
  cfg.contact.eta_n = cfg.contact.eta_t = 0.0;
  cfg.contact.mu_dd = cfg.contact.mu_df = 0.0;
  Scene sc;
  sc.floor = false;
  sc.shapes.push_back({dominoShape(cfg.domino), dominoMass(cfg.domino)});
  BodyInit a, b;
  a.q = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  a.w = Vec3(0.0, 8.0, 1.0);
  a.v = Vec3(0.3, 0.0, 0.0);
  b.x = Vec3(0.020 + shift, 0.002, -0.005);
  sc.bodies = {a, b};
  World w(cfg, sc);
  const double e0 = w.kineticEnergy();
  EXPECT_TRUE(stepThroughOneContact(w));
  EXPECT_GT(w.state().v[1].norm(), 0.05) << "the struck domino must have moved";
  return (w.kineticEnergy() - e0) / e0;
}

TEST(EnergyConservation, ObliqueDominoCollisionWithoutDampingOrFriction) {
  double mean = 0.0;
  for (int k = 0; k < 10; ++k) mean += obliqueEnergyError(5e-5, 2e-6 * k) / 10;  // ~1 step
  EXPECT_LT(std::abs(mean), 0.005);
  for (double shift : {0.0, 7e-6}) EXPECT_LT(std::abs(obliqueEnergyError(1e-5, shift)), 5e-4);
}

TEST(EnergyConservation, DominoBouncingOnFloorWithoutDamping) {
  SimConfig cfg = paperConfig();
  cfg.contact.eta_n = cfg.contact.eta_t = 0.0;
  cfg.contact.mu_df = 0.0;
  Scene sc;
  sc.shapes.push_back({dominoShape(cfg.domino), dominoMass(cfg.domino)});
  BodyInit a;
  a.q = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitY()));
  a.x = Vec3(0, 0, 0.03);
  a.w = Vec3(0, 2.0, 0);
  sc.bodies = {a};
  World w(cfg, sc);
  const double e0 = w.kineticEnergy() + w.potentialEnergy();
  ASSERT_TRUE(stepThroughOneContact(w));
  const double e1 = w.kineticEnergy() + w.potentialEnergy();
  EXPECT_NEAR(e1, e0, 0.005 * std::abs(e0));
}

TEST(ForceLaw, EffectiveMassAndSeriesStiffness) {
  ContactSpec c;
  const PairLaw pair = makePairLaw(c, 0.004, 0.006, 0.11);
  EXPECT_DOUBLE_EQ(pair.kn, 5000.0);
  EXPECT_DOUBLE_EQ(pair.kt, 2500.0);
  EXPECT_NEAR(pair.cn, 2 * 0.194 * std::sqrt(0.0024 * 5000.0), 1e-15);
  const PairLaw floor = makePairLaw(c, 0.004, INFINITY, 0.9);
  EXPECT_NEAR(floor.cn, 2 * 0.194 * std::sqrt(0.004 * 5000.0), 1e-15);
  EXPECT_NEAR(floor.ct, 2 * 0.194 * std::sqrt(0.004 * 2500.0), 1e-15);
}

TEST(ForceLaw, SizeScaledStiffnessKeepsEveryOtherSwitch) {
  ContactSpec c;
  c.tangential_cap = TangentialCap::kLiggghts;
  // particles 1 and 3 times as stiff: in series 3/4 of k; the floor has the particle's own
  const PairLaw pair = makePairLaw(c, 0.004, 0.006, 0.11, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(pair.kn, 0.75 * c.kn);
  EXPECT_DOUBLE_EQ(pair.kt, 0.75 * c.kt);
  EXPECT_TRUE(pair.liggghts_cap);
  const PairLaw floor = makePairLaw(c, 0.004, INFINITY, 0.9, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(floor.kn, c.kn);
  EXPECT_TRUE(floor.liggghts_cap);
  // scale 1 is the unscaled law exactly
  const PairLaw a = makePairLaw(c, 0.004, 0.006, 0.11), b = makePairLaw(c, 0.004, 0.006, 0.11, 1.0, 1.0);
  EXPECT_EQ(a.kn, b.kn);
  EXPECT_EQ(a.cn, b.cn);
  EXPECT_EQ(a.ct, b.ct);
}

TEST(ForceLaw, NoAttraction) {
  ContactSpec c;
  const PairLaw law = makePairLaw(c, 0.004, 0.004, 0.11);
  Vec3 dt = Vec3::Zero();
  const ContactForce f = contactForce(law, Vec3::UnitX(), 1e-6, Vec3(2.0, 0, 0), 5e-5, dt);
  EXPECT_EQ(f.fn, 0.0);
  c.no_attraction = false;
  const PairLaw law2 = makePairLaw(c, 0.004, 0.004, 0.11);
  const ContactForce f2 = contactForce(law2, Vec3::UnitX(), 1e-6, Vec3(2.0, 0, 0), 5e-5, dt);
  EXPECT_LT(f2.fn, 0.0);
}

TEST(ForceLaw, TangentialSpringSticksThenSlidesAtCoulombLimit) {
  ContactSpec c;
  const PairLaw law = makePairLaw(c, 0.004, INFINITY, 0.9);
  const Vec3 n = Vec3::UnitZ();
  const double depth = 1e-5, h = 5e-5;
  Vec3 spring = Vec3::Zero();
  // slow sliding: the spring stretches by vt dt per step
  const Vec3 vt(1e-4, 0, 0);
  ContactForce f;
  for (int k = 0; k < 10; ++k) f = contactForce(law, n, depth, vt, h, spring);
  EXPECT_NEAR(spring.x(), 10 * 1e-4 * h, 1e-18);
  EXPECT_NEAR(f.force.x(), -law.kt * spring.x() - law.ct * vt.x(), 1e-15);
  EXPECT_NEAR(f.force.z(), law.kn * depth, 1e-12);
  // fast sliding: capped at mu k_n delta_n, the spring carries the capped force
  f = contactForce(law, n, depth, Vec3(0.5, 0, 0), h, spring);
  EXPECT_NEAR(f.ft, 0.9 * law.kn * depth, 1e-15);
  EXPECT_NEAR(f.force.x(), -0.9 * law.kn * depth, 1e-15);
  EXPECT_NEAR(law.kt * spring.x(), 0.9 * law.kn * depth, 1e-15);
}

TEST(ForceLaw, SpringFollowsTheTangentPlane) {
  ContactSpec c;
  const PairLaw law = makePairLaw(c, 0.004, INFINITY, 0.9);
  Vec3 spring(1e-6, 0, 0);
  const Vec3 n = Vec3(0.1, 0, 1).normalized();
  contactForce(law, n, 1e-4, Vec3::Zero(), 5e-5, spring);
  EXPECT_NEAR(spring.dot(n), 0.0, 1e-20);
  EXPECT_NEAR(spring.norm(), 1e-6, 1e-18);
}

TEST(ForceLaw, DynamicFrictionHasNoSpring) {
  ContactSpec c;
  c.friction_model = FrictionModel::kDynamic;
  const PairLaw law = makePairLaw(c, 0.004, INFINITY, 0.9);
  Vec3 spring = Vec3::Zero();
  const Vec3 vt(1e-3, 0, 0);
  ContactForce f = contactForce(law, Vec3::UnitZ(), 1e-5, vt, 5e-5, spring);
  EXPECT_EQ(spring.norm(), 0.0);
  EXPECT_NEAR(f.force.x(), -law.ct * vt.x(), 1e-15);
  // at rest there is no friction at all
  f = contactForce(law, Vec3::UnitZ(), 1e-5, Vec3::Zero(), 5e-5, spring);
  EXPECT_EQ(f.ft, 0.0);
}

// tangential_cap=liggghts: the spring alone is held to mu |F_n| (F_n with its damping); when
// sliding the force is exactly that limit with no damping, when sticking spring plus damping.
TEST(ForceLaw, LiggghtsTangentialCap) {
  ContactSpec c;
  c.tangential_cap = TangentialCap::kLiggghts;
  const PairLaw law = makePairLaw(c, 0.004, 0.004, 0.11);
  ContactSpec cp;
  const PairLaw paper = makePairLaw(cp, 0.004, 0.004, 0.11);
  const Vec3 n = Vec3::UnitX();
  const double depth = 2e-4, h = 5e-5;
  // approaching at 0.3 m/s (damping adds to F_n) while sliding fast along y
  const Vec3 v(-0.3, 0.5, 0.0);
  Vec3 s1 = Vec3(0, 1e-4, 0), s2 = s1;
  const ContactForce fl = contactForce(law, n, depth, v, h, s1);
  const ContactForce fp = contactForce(paper, n, depth, v, h, s2);
  EXPECT_DOUBLE_EQ(fl.fn, fp.fn);
  EXPECT_GT(fl.fn, law.kn * depth);                        // damping adds while approaching
  EXPECT_NEAR(fl.ft, 0.11 * fl.fn, 1e-15);                 // LIGGGHTS: mu |F_n|
  EXPECT_NEAR(fp.ft, 0.11 * paper.kn * depth, 1e-15);      // the paper: mu k_n delta_n
  EXPECT_NEAR((law.kt * s1).norm(), 0.11 * fl.fn, 1e-15);  // spring carries the limit
  // sticking: a small spring and a slow slip give spring plus damping in both
  Vec3 a = Vec3(0, 1e-7, 0), b = a;
  const Vec3 slow(0.0, 1e-4, 0.0);
  const ContactForce sl = contactForce(law, n, depth, slow, h, a);
  const ContactForce sp = contactForce(paper, n, depth, slow, h, b);
  EXPECT_NEAR(sl.ft, sp.ft, 1e-15);
  EXPECT_NEAR(sl.ft, (law.kt * (1e-7 + 1e-4 * h) + law.ct * 1e-4), 1e-15);
  // total: Eq. (2)'s structure against mu |F_n|
  ContactSpec ct;
  ct.tangential_cap = TangentialCap::kTotal;
  const PairLaw total = makePairLaw(ct, 0.004, 0.004, 0.11);
  Vec3 s3 = Vec3(0, 1e-4, 0);
  const ContactForce ftot = contactForce(total, n, depth, v, h, s3);
  EXPECT_NEAR(ftot.ft, 0.11 * ftot.fn, 1e-15);
  EXPECT_NEAR((total.kt * s3).norm(), 0.11 * ftot.fn, 1e-15);
}
