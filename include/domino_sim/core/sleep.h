// Sleeping: the awake set, and which bodies leave and join it. A body sleeps once it and
// every awake body it touches have been still for sleep_time; unlike whole-island sleeping
// this lets the fallen rows behind a running wave sleep while the front moves. A sleeper
// keeps its contacts and is woken when an awake body touches it anew or changes a contact
// of its by more than wake_overlap. Every per-step loop of the World runs over the awake
// set, so a step costs what the awake bodies and their contacts cost, whatever the count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "domino_sim/core/contact_cache.h"
#include "domino_sim/core/integrator.h"
#include "domino_sim/core/model.h"
#include "domino_sim/core/state.h"

namespace domino_sim {
namespace core {

/// The awake bodies as a list (kept in ascending order when sorted() is called), mirrored
/// by the flags in SimState::awake.
class AwakeSet {
 public:
  void reset(std::size_t n) {
    list_.clear();
    list_.reserve(std::min<std::size_t>(n, 1024));
  }
  /// Add body i (its flag must be 0); sets the flag.
  void add(int i, SimState& st) {
    st.awake[i] = 1;
    list_.push_back(i);
    sorted_ = false;
  }
  /// The list in ascending order.
  const std::vector<int>& sorted() {
    if (!sorted_) std::sort(list_.begin(), list_.end());
    sorted_ = true;
    return list_;
  }
  const std::vector<int>& list() const { return list_; }
  std::size_t size() const { return list_.size(); }
  /// Remove every body whose flag has been cleared (keeps the order).
  void compact(const SimState& st) {
    std::size_t k = 0;
    for (int i : list_)
      if (st.awake[i]) list_[k++] = i;
    list_.resize(k);
  }
  /// Drop the last n entries (the bodies added since size() was n, whose flags the caller
  /// has cleared).
  void truncate(std::size_t n) { list_.resize(n); sorted_ = false; }

 private:
  std::vector<int> list_;
  bool sorted_ = true;
};

/// Per-body memory of the sleep test.
struct SleepState {
  std::vector<double> still_time;   ///< how long the body has been still (s)
  std::vector<Vec3> anchor_x;       ///< pose where the still period began
  std::vector<Quat> anchor_q;
  std::vector<std::uint8_t> cand;   ///< scratch: may fall asleep now

  void resize(std::size_t n) {
    still_time.assign(n, 0.0);
    anchor_x.assign(n, Vec3::Zero());
    anchor_q.assign(n, Quat::Identity());
    cand.assign(n, 0);
  }
};

/// Whether an awake body disturbs sleeping body's contact c (just solved): it touches
/// anew, or an active contact's overlap moved by more than wake_overlap since it slept.
inline bool disturbs(const PairContact& c, double wake_overlap) {
  const double d = c.near ? std::max(c.state.geom.depth, 0.0) : 0.0;
  return c.state.active ? std::abs(d - c.sleep_depth) > wake_overlap : d > 0.0;
}

/// Body i at rest: no velocity, and the history of a body at rest.
inline void putAtRest(int i, SimState& st, History& h) {
  st.v[i].setZero();
  st.w[i].setZero();
  h.rest(i);
}

/// After an integration step: update every awake body's stillness, put to sleep those
/// that (with all they touch) have been still for sleep_time, and remember the overlap of
/// their active contacts. Bodies put to sleep are removed from `awake`.
void updateSleep(const Model& m, SimState& st, History& h, ContactCache& contacts,
                 AwakeSet& awake, SleepState& s);

}  // namespace core
}  // namespace domino_sim
