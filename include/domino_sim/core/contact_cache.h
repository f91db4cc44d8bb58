// The contact cache: one persistent contact per pair of bodies whose broad-phase boxes
// overlap, created when they start to overlap and dropped when they stop, so that the
// midway solver's warm start and the tangential spring survive from step to step.
// Contacts are keyed by their body pair; each body lists its own contacts, so the contacts
// of the awake bodies are found without looking at the others (after Box2D's contact
// graph). Hot data (solver and contact state, touched every step while awake) is kept apart
// from the cold links (touched only when contacts are made or dropped).
#pragma once

#include <tsl/robin_map.h>

#include <cstdint>
#include <vector>

#include "domino_sim/core/contact.h"
#include "domino_sim/core/contact_state.h"
#include "domino_sim/core/hash.h"

namespace domino_sim {
namespace core {

/// The per-step data of one body pair (hot).
struct PairContact {
  ContactState state;
  MidwayHistory hist;          ///< warm start of the midway-point solver
  bool near = false;           ///< narrow-phase boxes overlapped at the last evaluation
  bool have_last_depth = false;
  double last_depth = 0.0;     ///< overlap at the last evaluation (m), for the onset time
  double sleep_depth = 0.0;    ///< overlap when a body of the active pair fell asleep (m)
  std::uint64_t solved = ~0ull;    ///< evaluation that last solved it
  std::uint64_t gathered = ~0ull;  ///< evaluation that last listed it among the awake contacts
};

/// The identity and graph links of one body pair (cold).
struct PairLink {
  std::int32_t a = -1, b = -1;     ///< bodies, a < b (0-based)
  std::int32_t next_a = -1;        ///< next contact in body a's list
  std::int32_t next_b = -1;        ///< next contact in body b's list
};

class ContactCache {
 public:
  /// Room for `bodies` bodies and about `reserve` contacts.
  void reset(std::size_t bodies, std::size_t reserve);

  /// Index of the contact of bodies i and j (either order), -1 if none.
  int find(int i, int j) const;
  /// Create the contact of i and j (i != j, none yet); returns its index. Indices of dropped
  /// contacts are reused.
  int create(int i, int j);
  /// Drop contact k.
  void destroy(int k);

  PairContact& at(int k) { return hot_[k]; }
  const PairContact& at(int k) const { return hot_[k]; }
  const PairLink& link(int k) const { return links_[k]; }
  /// 64-bit key (a, b) of contact k: sorting by it orders contacts by body pair.
  std::uint64_t key(int k) const { return keyOf(links_[k].a, links_[k].b); }

  /// First contact of body i, -1 if none; then next(k, i).
  int first(int i) const { return head_[i]; }
  int next(int k, int i) const { return links_[k].a == i ? links_[k].next_a : links_[k].next_b; }

  std::size_t size() const { return map_.size(); }
  /// Every contact index in use, in no particular order (tests).
  std::vector<int> all() const;

 private:
  static std::uint64_t keyOf(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }
  void unlink(int body, int k);

  std::vector<PairContact> hot_;
  std::vector<PairLink> links_;
  std::vector<std::int32_t> free_;
  std::vector<std::int32_t> head_;
  tsl::robin_map<std::uint64_t, std::int32_t, MixHash> map_;
};

}  // namespace core
}  // namespace domino_sim
