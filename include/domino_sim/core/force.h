// Contact force law of the paper, Eqs. (1) and (2):
//   F_n = max(0, k_n,ij delta_n - 2 eta_n sqrt(m_ij k_n,ij) v_n)
//   F_t = min(mu k_n,ij delta_n, |k_t,ij delta_t - 2 eta_t sqrt(m_ij k_t,ij) v_t|)
// with 1/m_ij = 1/m_i + 1/m_j, 1/k_ij = 1/k_i + 1/k_j and delta_t = int v_t dt.
#pragma once

#include "domino_sim/core/config.h"
#include "domino_sim/core/superquadric.h"

namespace domino_sim {
namespace core {

/// Constants of one kind of contact (domino-domino or domino-floor), precomputed.
struct PairLaw {
  double kn;      ///< series normal stiffness k_n,ij (N/m)
  double kt;      ///< series tangential stiffness k_t,ij (N/m)
  double cn;      ///< normal dashpot 2 eta_n sqrt(m_ij k_n,ij) (N s/m)
  double ct;      ///< tangential dashpot 2 eta_t sqrt(m_ij k_t,ij) (N s/m)
  double mu;      ///< Coulomb coefficient (-)
  bool spring;    ///< tangential spring on (FrictionModel::kSpring)
  bool no_attraction;
  bool liggghts_cap = false;  ///< TangentialCap::kLiggghts
  bool total_cap = false;     ///< TangentialCap::kTotal
  OnsetCorrection onset = OnsetCorrection::kNone;  ///< the dashpot at a contact's first step
};

/// Law for a pair of bodies of masses m_i, m_j (m_j = infinity for the floor).
PairLaw makePairLaw(const ContactSpec& c, double m_i, double m_j, double mu);
/// The same for particles whose stiffnesses are s_i and s_j times c.kn and c.kt (a domino k
/// times the size, of the same material: k times as stiff); in series, the floor (m_j = inf)
/// with the particle's own. s_i = s_j gives exactly the law above scaled by s_i.
PairLaw makePairLaw(const ContactSpec& c, double m_i, double m_j, double mu, double s_i, double s_j);

/// Result of the force law for one contact.
struct ContactForce {
  Vec3 force = Vec3::Zero();  ///< total force on body B (on A it is -force) (N)
  double fn = 0.0;            ///< normal force magnitude (N)
  double ft = 0.0;            ///< tangential force magnitude (N)
  double vn = 0.0;            ///< relative normal velocity, > 0 separating (m/s)
};

/// Evaluate the law. normal: unit, A to B; depth > 0; vrel: velocity of B relative to A
/// at the contact point. delta_t (tangential spring, world frame) is updated: rotated
/// onto the current tangent plane, integrated by vt*dt and capped by the Coulomb limit.
/// onset: this is the contact's first evaluation in contact (it did not touch at the last
/// step), where law.onset weights the normal dashpot (OnsetCorrection, doc/onset.md).
ContactForce contactForce(const PairLaw& law, const Vec3& normal, double depth,
                          const Vec3& vrel, double dt, Vec3& delta_t, bool onset = false);

/// The weight of the normal dashpot at a contact's first evaluation (1 when mode is kNone or
/// the contact is not approaching, vn >= 0): tau = min(dt, depth / -vn), then tau/dt
/// (kFraction) or 1/2 + tau/dt (kMidpoint).
double onsetDashpotWeight(OnsetCorrection mode, double depth, double vn, double dt);

}  // namespace core
}  // namespace domino_sim
