// Contact state: what every contact keeps from one step to the next, pair and floor alike
// (the floor is body 0, an infinite-mass body): whether it touches, the tangential spring
// of Eq. (2), and the bookkeeping of its begin/end events (onset time, peak force).
#pragma once

#include <cstdint>
#include <vector>

#include "domino_sim/core/contact.h"
#include "domino_sim/core/events.h"
#include "domino_sim/core/force.h"

namespace domino_sim {
namespace core {

struct ContactState {
  bool active = false;          ///< overlap > 0 at the last evaluation
  Vec3 delta_t = Vec3::Zero();  ///< tangential spring of Eq. (2), world frame (m)
  double begin_time = 0.0;      ///< time the overlap began (s)
  double peak_fn = 0.0;         ///< largest normal force since then (N)
  double last_ft = 0.0;         ///< tangential force at the last step in contact (N)
  ContactGeom geom;             ///< geometry of the last evaluation that computed it
  ContactForce force;           ///< force of the last evaluation in contact
};

enum class Transition : std::uint8_t { kNone, kBegan, kEnded };

/// Advance one contact by one evaluation at time t (s). touching: overlap > 0 now, with the
/// force state.force already computed. Ending a contact releases its tangential spring.
Transition advanceContact(ContactState& state, bool touching, double t);

/// The begin or end event of a contact between body_a (-1: the floor) and body_b (0-based)
/// at time t, from its state after advanceContact.
ContactEvent contactEvent(int body_a, int body_b, Transition tr, const ContactState& state,
                          double t);

}  // namespace core
}  // namespace domino_sim
