#include "domino_sim/core/integrator.h"

#include <algorithm>

namespace domino_sim {
namespace core {

namespace {

// q (x) (0, w) as (w, x, y, z) coefficients
inline Vec4 quatTimesPure(const Quat& q, const Vec3& w) {
  const Vec3 qv = q.vec();
  const Vec3 v = q.w() * w + qv.cross(w);
  return Vec4(-qv.dot(w), v.x(), v.y(), v.z());
}
inline Vec4 toVec4(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }
inline Quat toQuat(const Vec4& c) { return Quat(c[0], c[1], c[2], c[3]).normalized(); }

// exp of a rotation vector as a unit quaternion
inline Quat expMap(const Vec3& phi) {
  const double a = phi.norm();
  if (a < 1e-12) return Quat(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  const Vec3 ax = phi / a;
  return Quat(Eigen::AngleAxisd(a, ax));
}

}  // namespace

void History::resize(std::size_t n) {
  for (int k = 0; k < 2; ++k) {
    a[k].assign(n, Vec3::Zero());
    v[k].assign(n, Vec3::Zero());
    al[k].assign(n, Vec3::Zero());
    qd[k].assign(n, Vec4::Zero());
  }
  a_last.assign(n, Vec3::Zero());
  al_last.assign(n, Vec3::Zero());
  count.assign(n, 0);
}

void History::rest(int i) {
  for (int k = 0; k < 2; ++k) {
    a[k][i].setZero();
    v[k][i].setZero();
    al[k][i].setZero();
    qd[k][i].setZero();
  }
  a_last[i].setZero();
  al_last[i].setZero();
  count[i] = 2;
}

Derivs derivs(const Model& m, int i, const SimState& st, const BodyWork& bw) {
  // translation in world axes; rotation from Euler's equations in body axes
  Derivs d;
  const Vec3& w = st.w[i];
  const int s = m.shape[i];
  d.a = bw.f[i] * m.inv_mass[s];
  const Vec3 tb = bw.R[i].transpose() * bw.tau[i];
  d.al = (tb - w.cross(m.inertia[s].cwiseProduct(w))).cwiseProduct(m.inv_inertia[s]);
  d.qd = 0.5 * quatTimesPure(st.q[i], w);
  d.v = st.v[i];
  return d;
}

void integrateBody(const Model& m, int i, const Derivs& d, SimState& st, History& h) {
  const double dt = m.cfg.solver.dt;
  Vec3& x = st.x[i];
  Vec3& v = st.v[i];
  Vec3& w = st.w[i];
  Quat& q = st.q[i];
  const Vec3& a = d.a;
  const Vec3& al = d.al;

  switch (m.cfg.solver.integrator) {
    case IntegratorType::kAB3: {
      const Vec4& qd = d.qd;
      const Vec4 qc = toVec4(q);
      const int n = h.count[i];
      Vec3 dx, dv, dw;
      Vec4 dq;
      if (n == 0) {
        // not reached from World: a body without a history takes a Heun step
        dx = dt * v;
        dv = dt * a;
        dw = dt * al;
        dq = dt * qd;
      } else if (n == 1) {
        // second step: two-step Adams-Bashforth
        dx = dt * (1.5 * v - 0.5 * h.v[0][i]);
        dv = dt * (1.5 * a - 0.5 * h.a[0][i]);
        dw = dt * (1.5 * al - 0.5 * h.al[0][i]);
        dq = dt * (1.5 * qd - 0.5 * h.qd[0][i]);
      } else {
        // third-order Adams-Bashforth: y+ = y + dt (23 f0 - 16 f1 + 5 f2) / 12
        constexpr double c0 = 23.0 / 12.0, c1 = -16.0 / 12.0, c2 = 5.0 / 12.0;
        dx = dt * (c0 * v + c1 * h.v[0][i] + c2 * h.v[1][i]);
        dv = dt * (c0 * a + c1 * h.a[0][i] + c2 * h.a[1][i]);
        dw = dt * (c0 * al + c1 * h.al[0][i] + c2 * h.al[1][i]);
        dq = dt * (c0 * qd + c1 * h.qd[0][i] + c2 * h.qd[1][i]);
      }
      h.v[1][i] = h.v[0][i];
      h.v[0][i] = v;
      h.a[1][i] = h.a[0][i];
      h.a[0][i] = a;
      h.al[1][i] = h.al[0][i];
      h.al[0][i] = al;
      h.qd[1][i] = h.qd[0][i];
      h.qd[0][i] = qd;
      h.count[i] = static_cast<std::int8_t>(std::min(n + 1, 2));
      x += dx;
      v += dv;
      w += dw;
      q = toQuat(qc + dq);
      break;
    }
    case IntegratorType::kVerlet: {
      // v and w hold the predicted velocities used by the forces; correct them first
      const Vec3 al0 = h.count[i] ? h.al_last[i] : al;
      const Vec3 a0 = h.count[i] ? h.a_last[i] : a;
      const Vec3 vk = v + 0.5 * dt * (a - a0);
      const Vec3 wk = w + 0.5 * dt * (al - al0);
      x += dt * vk + 0.5 * dt * dt * a;
      q = (q * expMap(dt * (wk + 0.5 * dt * al))).normalized();
      v = vk + dt * a;
      w = wk + dt * al;
      h.a_last[i] = a;
      h.al_last[i] = al;
      h.count[i] = 1;
      break;
    }
    case IntegratorType::kEuler: {
      v += dt * a;
      w += dt * al;
      x += dt * v;
      q = (q * expMap(dt * w)).normalized();
      break;
    }
  }
}

void heunPredict(const Model& m, int i, const Derivs& d0, SimState& st) {
  const double dt = m.cfg.solver.dt;
  st.x[i] += dt * d0.v;
  st.v[i] += dt * d0.a;
  st.w[i] += dt * d0.al;
  st.q[i] = toQuat(toVec4(st.q[i]) + dt * d0.qd);
}

void heunCorrect(const Model& m, int i, const BodyPose& p, const Derivs& d0, const Derivs& d1,
                 SimState& st, History& h) {
  const double dt = m.cfg.solver.dt;
  st.x[i] = p.x + 0.5 * dt * (d0.v + d1.v);
  st.v[i] = p.v + 0.5 * dt * (d0.a + d1.a);
  st.w[i] = p.w + 0.5 * dt * (d0.al + d1.al);
  st.q[i] = toQuat(toVec4(p.q) + 0.5 * dt * (d0.qd + d1.qd));
  // the slopes at the start become the AB history
  h.v[0][i] = d0.v;
  h.a[0][i] = d0.a;
  h.al[0][i] = d0.al;
  h.qd[0][i] = d0.qd;
  h.count[i] = 1;
}

}  // namespace core
}  // namespace domino_sim
