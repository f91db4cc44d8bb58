// Integrators of one body: AB3 is exact for motion under a constant force once it has a
// history, its start-up (Heun) step hands over the right history, a body at rest has the
// all-zero history, and every scheme keeps the quaternion normalized.
#include <gtest/gtest.h>

#include "domino_sim/core/integrator.h"
#include "sim_test_context.h"

using namespace domino_sim::core;

namespace {

struct OneBody {
  Model m;
  SimState st;
  BodyWork bw;
  History h;
  explicit OneBody(IntegratorType it) {
    SimConfig cfg;
    cfg.solver.integrator = it;
    Scene sc = domino_sim::test::tiltedDomino(cfg, 0.0);
    sc.floor = false;
    m = buildModel(cfg, sc);
    st.x = {Vec3(0.0, 0.0, 1.0)};
    st.q = {Quat::Identity()};
    st.v = {Vec3(0.3, -0.1, 2.0)};
    st.w = {Vec3::Zero()};
    st.awake = {1};
    bw.R = {Mat3::Identity()};
    bw.f = {m.gravity / m.invMass(0)};
    bw.tau = {Vec3::Zero()};
    h.resize(1);
  }
};

}  // namespace

TEST(Integrator, AB3IsExactUnderAConstantForce) {
  OneBody b(IntegratorType::kAB3);
  const double dt = b.m.cfg.solver.dt;
  const Vec3 g = b.m.gravity;
  // the history of a body that has been falling freely all along
  const Vec3 v0 = b.st.v[0];
  b.h.count[0] = 2;
  b.h.v[0][0] = v0 - g * dt;
  b.h.v[1][0] = v0 - 2.0 * g * dt;
  b.h.a[0][0] = b.h.a[1][0] = g;
  const Vec3 x0 = b.st.x[0];
  for (int k = 1; k <= 100; ++k) {
    integrateBody(b.m, 0, derivs(b.m, 0, b.st, b.bw), b.st, b.h);
    const double t = k * dt;
    EXPECT_NEAR((b.st.x[0] - (x0 + v0 * t + 0.5 * g * t * t)).norm(), 0.0, 1e-13);
    EXPECT_NEAR((b.st.v[0] - (v0 + g * t)).norm(), 0.0, 1e-13);
  }
}

TEST(Integrator, HeunStartHandsOverTheSlopesAtTheStart) {
  OneBody b(IntegratorType::kAB3);
  const double dt = b.m.cfg.solver.dt;
  const BodyPose p{b.st.x[0], b.st.v[0], b.st.w[0], b.st.q[0]};
  const Derivs d0 = derivs(b.m, 0, b.st, b.bw);
  heunPredict(b.m, 0, d0, b.st);
  EXPECT_NEAR((b.st.x[0] - (p.x + dt * p.v)).norm(), 0.0, 1e-15);
  const Derivs d1 = derivs(b.m, 0, b.st, b.bw);
  heunCorrect(b.m, 0, p, d0, d1, b.st, b.h);
  EXPECT_EQ(b.h.count[0], 1);
  EXPECT_EQ(b.h.v[0][0], d0.v);
  EXPECT_EQ(b.h.a[0][0], d0.a);
  // a constant force: the mean slope is exact
  const Vec3 g = b.m.gravity;
  EXPECT_NEAR((b.st.x[0] - (p.x + p.v * dt + 0.5 * g * dt * dt)).norm(), 0.0, 1e-15);
}

TEST(Integrator, ABodyAtRestHasTheZeroHistory) {
  OneBody b(IntegratorType::kAB3);
  b.h.count[0] = 1;
  b.h.a[0][0] = Vec3(1, 2, 3);
  b.h.qd[1][0] = Vec4(1, 2, 3, 4);
  b.h.rest(0);
  EXPECT_EQ(b.h.count[0], 2);
  EXPECT_EQ(b.h.a[0][0], Vec3::Zero());
  EXPECT_EQ(b.h.qd[1][0], Vec4::Zero());
  b.h.forget(0);
  EXPECT_EQ(b.h.count[0], 0);
}

TEST(Integrator, QuaternionStaysNormalizedWhileSpinning) {
  for (IntegratorType it : {IntegratorType::kAB3, IntegratorType::kVerlet, IntegratorType::kEuler}) {
    OneBody b(it);
    b.bw.f[0].setZero();
    b.st.w[0] = Vec3(3.0, 20.0, 1.0);
    b.h.count[0] = it == IntegratorType::kAB3 ? 2 : 0;
    for (int k = 0; k < 20000; ++k) {
      integrateBody(b.m, 0, derivs(b.m, 0, b.st, b.bw), b.st, b.h);
      b.bw.R[0] = b.st.q[0].toRotationMatrix();
    }
    EXPECT_NEAR(b.st.q[0].norm(), 1.0, 1e-14) << toString(it);
  }
}
