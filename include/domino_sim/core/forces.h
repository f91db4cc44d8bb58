// Forces: gravity on every awake body, and the paper's contact law (force.h, Eqs. 1-2)
// applied at each touching contact: the force on body b, its reaction on body a, and their
// torques about the centres of mass.
#pragma once

#include <vector>

#include "domino_sim/core/force.h"
#include "domino_sim/core/model.h"
#include "domino_sim/core/state.h"

namespace domino_sim {
namespace core {

/// Start the sums of body i: force m g, no torque.
inline void applyGravity(const Model& m, int i, BodyWork& bw) {
  bw.f[i] = m.gravity / m.invMass(i);
  bw.tau[i].setZero();
}

/// Eqs. (1)-(2) at contact g between body a (-1: the floor) and body b (normal from a to
/// b, depth > 0), from the relative velocity at the contact point; updates the tangential
/// spring delta_t and adds the force to b and its reaction to a. Returns the force.
/// onset: the contact's first evaluation in contact (contactForce).
ContactForce applyContactForce(const PairLaw& law, int a, int b, const ContactGeom& g, double dt,
                               Vec3& delta_t, const SimState& st, BodyWork& bw,
                               bool onset = false);

}  // namespace core
}  // namespace domino_sim
