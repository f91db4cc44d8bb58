#include "domino_sim/core/forces.h"

namespace domino_sim {
namespace core {

ContactForce applyContactForce(const PairLaw& law, int a, int b, const ContactGeom& g, double dt,
                               Vec3& delta_t, const SimState& st, BodyWork& bw, bool onset) {
  // velocity of b relative to a at the contact point (the floor is at rest)
  const Vec3 rb = g.point - st.x[b];
  Vec3 vrel = st.v[b] + (bw.R[b] * st.w[b]).cross(rb);
  Vec3 ra = Vec3::Zero();
  if (a >= 0) {
    ra = g.point - st.x[a];
    vrel -= st.v[a] + (bw.R[a] * st.w[a]).cross(ra);
  }
  const ContactForce cf = contactForce(law, g.normal, g.depth, vrel, dt, delta_t, onset);
  bw.f[b] += cf.force;
  bw.tau[b] += rb.cross(cf.force);
  if (a >= 0) {
    bw.f[a] -= cf.force;
    bw.tau[a] -= ra.cross(cf.force);
  }
  return cf;
}

}  // namespace core
}  // namespace domino_sim
