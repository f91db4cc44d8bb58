// Time integration of one body by its force and torque: third-order Adams-Bashforth for
// x, v, q and the body-frame angular velocity (the paper's scheme) with a Heun start-up
// step for a body without a history, velocity Verlet, or symplectic Euler.
#pragma once

#include <cstdint>
#include <vector>

#include "domino_sim/core/model.h"
#include "domino_sim/core/state.h"

namespace domino_sim {
namespace core {

/// Time derivatives of one body's state from its accumulated force and torque.
struct Derivs {
  Vec3 v;   ///< dx/dt (m/s)
  Vec3 a;   ///< dv/dt (m/s^2)
  Vec3 al;  ///< dw/dt, body frame (rad/s^2)
  Vec4 qd;  ///< dq/dt as (w, x, y, z)
};

/// Multistep memory of every body (AB3: the last two derivatives; Verlet: the last
/// accelerations). A body at rest has the all-zero history with count 2, so that waking
/// continues the multistep method as if it had been integrated all along.
struct History {
  std::vector<Vec3> a[2], v[2], al[2];  ///< AB3 derivatives, newest first
  std::vector<Vec4> qd[2];
  std::vector<Vec3> a_last, al_last;    ///< Verlet: accelerations of the last step
  std::vector<std::int8_t> count;       ///< valid entries (0: the next step is a start-up)

  void resize(std::size_t n);
  /// The history of a body at rest (and zero velocities are the caller's business).
  void rest(int i);
  /// Forget: the next step of body i is a start-up step.
  void forget(int i) { count[i] = 0; }
};

/// The last good state of a body, kept to restore it after a blow-up.
struct BodyPose {
  Vec3 x, v, w;
  Quat q;
};

Derivs derivs(const Model& m, int i, const SimState& st, const BodyWork& bw);

/// One step of the configured integrator for body i from its derivatives d at the start.
/// Under AB3 a body must have a history (count > 0): start-ups go through heunPredict /
/// heunCorrect.
void integrateBody(const Model& m, int i, const Derivs& d, SimState& st, History& h);

/// Heun start-up, step 1: an Euler prediction from the slopes d0 at the start.
void heunPredict(const Model& m, int i, const Derivs& d0, SimState& st);
/// Step 2: from the start state p, the mean of the slopes d0 (start) and d1 (prediction);
/// d0 becomes the first history entry.
void heunCorrect(const Model& m, int i, const BodyPose& p, const Derivs& d0, const Derivs& d1,
                 SimState& st, History& h);

}  // namespace core
}  // namespace domino_sim
