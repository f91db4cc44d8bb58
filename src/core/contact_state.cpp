#include "domino_sim/core/contact_state.h"

#include <algorithm>

namespace domino_sim {
namespace core {

Transition advanceContact(ContactState& s, bool touching, double t) {
  if (touching) {
    Transition tr = Transition::kNone;
    if (!s.active) {
      s.active = true;
      s.begin_time = t;
      s.peak_fn = 0.0;
      tr = Transition::kBegan;
    }
    s.peak_fn = std::max(s.peak_fn, s.force.fn);
    s.last_ft = s.force.ft;
    return tr;
  }
  if (!s.active) return Transition::kNone;
  s.active = false;
  s.delta_t.setZero();
  return Transition::kEnded;
}

ContactEvent contactEvent(int a, int b, Transition tr, const ContactState& s, double t) {
  ContactEvent e;
  e.body_a = a < 0 ? 0u : static_cast<std::uint32_t>(a + 1);
  e.body_b = static_cast<std::uint32_t>(b + 1);
  e.kind = tr == Transition::kBegan ? ContactEventKind::kBegin : ContactEventKind::kEnd;
  e.time = t;
  e.point = s.geom.point;
  e.normal = s.geom.normal;
  e.overlap = s.geom.depth;
  e.height = s.geom.point.z();
  if (tr == Transition::kBegan) {
    e.normal_force = s.force.fn;
    e.tangential_force = s.force.ft;
    e.normal_speed = -s.force.vn;
  } else {
    e.normal_force = s.peak_fn;
    e.tangential_force = s.last_ft;
    e.duration = t - s.begin_time;
  }
  return e;
}

}  // namespace core
}  // namespace domino_sim
