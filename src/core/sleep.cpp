#include "domino_sim/core/sleep.h"

namespace domino_sim {
namespace core {

void updateSleep(const Model& m, SimState& st, History& h, ContactCache& contacts,
                 AwakeSet& awake, SleepState& s) {
  const SolverSpec& sol = m.cfg.solver;
  const double vs = sol.sleep_speed;
  const double ts = sol.sleep_time;
  const std::vector<int>& list = awake.sorted();
  for (const int i : list) {
    // still: slow, or jittering in place. A flat face on a single contact point rocks in a
    // tiny limit cycle (~1e-5 rad, see doc/contact.md) faster than sleep_speed allows; its
    // pose stays within still_drift and still_angle of where the still period began.
    const bool slow = st.v[i].norm() < vs && st.w[i].norm() * m.radius[m.shape[i]] < vs;
    const bool in_place = s.still_time[i] > 0.0 &&
                          (st.x[i] - s.anchor_x[i]).norm() < sol.still_drift &&
                          st.q[i].angularDistance(s.anchor_q[i]) < sol.still_angle;
    if (slow || in_place) {
      if (s.still_time[i] == 0.0) {
        s.anchor_x[i] = st.x[i];
        s.anchor_q[i] = st.q[i];
      }
      s.still_time[i] += sol.dt;
    } else {
      s.still_time[i] = 0.0;
    }
    s.cand[i] = s.still_time[i] >= ts;
  }
  // not while an awake body it touches is moving
  for (const int i : list) {
    if (!s.cand[i]) continue;
    for (int k = contacts.first(i); k >= 0; k = contacts.next(k, i)) {
      const PairLink& l = contacts.link(k);
      const int j = l.a == i ? l.b : l.a;
      if (contacts.at(k).state.active && st.awake[j] && s.still_time[j] < ts) {
        s.cand[i] = 0;
        break;
      }
    }
  }
  bool any = false;
  for (const int i : list) {
    if (!s.cand[i]) continue;
    st.awake[i] = 0;
    putAtRest(i, st, h);
    any = true;
  }
  if (!any) return;
  // remember each sleeping contact's overlap, to notice when an awake partner disturbs it
  for (const int i : list) {
    if (!s.cand[i]) continue;
    for (int k = contacts.first(i); k >= 0; k = contacts.next(k, i)) {
      PairContact& c = contacts.at(k);
      if (c.state.active) c.sleep_depth = c.last_depth;
    }
    s.cand[i] = 0;
  }
  awake.compact(st);
}

}  // namespace core
}  // namespace domino_sim
