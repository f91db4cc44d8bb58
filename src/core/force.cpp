#include "domino_sim/core/force.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace domino_sim {
namespace core {

PairLaw makePairLaw(const ContactSpec& c, double m_i, double m_j, double mu) {
  return makePairLaw(c, m_i, m_j, mu, 1.0, 1.0);
}

PairLaw makePairLaw(const ContactSpec& c, double m_i, double m_j, double mu, double s_i, double s_j) {
  // effective mass 1/m_ij = 1/m_i + 1/m_j (m_j = inf for the floor gives m_ij = m_i)
  const double m = std::isinf(m_j) ? m_i : m_i * m_j / (m_i + m_j);
  // the floor has the particle's own stiffness; every contact has the two in series (k/2 for
  // equal particles: 0.5 * s exactly, so that s = 1 is the paper's k/2 bit for bit)
  if (std::isinf(m_j)) s_j = s_i;
  const double series = s_i == s_j ? 0.5 * s_i : s_i * s_j / (s_i + s_j);
  PairLaw law;
  law.kn = series * c.kn;
  law.kt = series * c.kt;
  law.cn = 2.0 * c.eta_n * std::sqrt(m * law.kn);
  law.ct = 2.0 * c.eta_t * std::sqrt(m * law.kt);
  law.mu = mu;
  law.spring = c.friction_model == FrictionModel::kSpring;
  law.no_attraction = c.no_attraction;
  law.liggghts_cap = c.tangential_cap == TangentialCap::kLiggghts;
  law.total_cap = c.tangential_cap == TangentialCap::kTotal;
  law.onset = c.onset_correction;
  return law;
}

double onsetDashpotWeight(OnsetCorrection mode, double depth, double vn, double dt) {
  if (mode == OnsetCorrection::kNone || !(vn < 0.0) || !(depth > 0.0)) return 1.0;
  // the overlap grew at the approach speed since the onset, tau before this evaluation
  const double frac = std::min(1.0, depth / (-vn * dt));
  return mode == OnsetCorrection::kFraction ? frac : 0.5 + frac;
}

ContactForce contactForce(const PairLaw& law, const Vec3& n, double depth, const Vec3& vrel,
                          double dt, Vec3& delta_t, bool onset) {
  ContactForce out;
  out.vn = vrel.dot(n);
  const Vec3 vt = vrel - out.vn * n;

  // normal: linear spring-dashpot, Eq. (1); at a contact's first step the dashpot may be
  // weighted for the part of the last step the contact already lasted (OnsetCorrection)
  // (a weight of 1 leaves the product as it is, bit for bit)
  const double w = onset ? onsetDashpotWeight(law.onset, depth, out.vn, dt) : 1.0;
  double fn = law.kn * depth - w * law.cn * out.vn;
  if (law.no_attraction && fn < 0.0) fn = 0.0;

  // tangential: Eq. (2), capped by mu k_n delta_n
  const double cap = law.total_cap ? law.mu * std::abs(fn) : law.mu * law.kn * depth;
  Vec3 ft;
  if (law.liggghts_cap) {
    // LIGGGHTS (tangential history): the spring alone against mu |F_n|; sliding: the spring
    // is shortened to carry the limit and no damping is added; sticking: spring plus damping
    const double lim = law.mu * std::abs(fn);
    if (law.spring) {
      const double len = delta_t.norm();
      delta_t -= delta_t.dot(n) * n;
      const double len_p = delta_t.norm();
      if (len_p > 0.0) delta_t *= len / len_p;
      delta_t += vt * dt;
      const Vec3 fs = -law.kt * delta_t;
      const double mag = fs.norm();
      if (mag > lim) {
        delta_t *= lim / mag;
        ft = -law.kt * delta_t;
      } else {
        ft = fs - law.ct * vt;
      }
    } else {
      ft = -law.ct * vt;
      const double mag = ft.norm();
      if (mag > lim) ft *= lim / mag;
    }
  } else if (law.spring) {
    // keep the spring in the current tangent plane, with its length
    const double len = delta_t.norm();
    delta_t -= delta_t.dot(n) * n;
    const double len_p = delta_t.norm();
    if (len_p > 0.0) delta_t *= len / len_p;
    delta_t += vt * dt;
    ft = -law.kt * delta_t - law.ct * vt;
    const double mag = ft.norm();
    if (mag > cap) {
      // sliding: force at the Coulomb limit, spring stretched to carry it
      ft *= cap / mag;
      delta_t = -ft / law.kt;
    }
  } else {
    ft = -law.ct * vt;
    const double mag = ft.norm();
    if (mag > cap) ft *= cap / mag;
  }
  out.fn = fn;
  out.ft = ft.norm();
  out.force = fn * n + ft;
  return out;
}

}  // namespace core
}  // namespace domino_sim
