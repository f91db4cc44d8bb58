// Broad phase: which pairs of bodies can touch. Every body has a "fat" axis-aligned box
// around its narrow-phase box (the oriented bounding box grown by the box margin); the fat
// boxes live in a uniform grid over the floor plane (x, y), and a pair is a candidate
// exactly when its fat boxes overlap. A fat box is refreshed only when the narrow-phase
// box leaves it (after Box2D's enlarged AABBs), so the grid is touched only by bodies that
// moved by more than the broad-phase margin.
//
// Why a grid over the floor plane: dominoes stand on the floor, so every layout is planar
// but need not be one-dimensional (curves, spirals, forks, fields of tiles). A sweep along
// the row axis degrades in a field, where a moving box crosses the end points of every tile
// in its column; a grid query costs the same anywhere, and a body's neighbours are found
// from the few cells its box covers. Heights are small, so cells are 2-D and the full 3-D
// box test is done per candidate. The cell edge is the median body's fat-box diameter.
#pragma once

#include <tsl/robin_map.h>

#include <cstdint>
#include <vector>

#include "domino_sim/core/contact.h"
#include "domino_sim/core/hash.h"

namespace domino_sim {
namespace core {

/// Axis-aligned box [lo, hi] (m).
struct Aabb {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  bool overlaps(const Aabb& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() &&
           o.lo.y() <= hi.y() && lo.z() <= o.hi.z() && o.lo.z() <= hi.z();
  }
  bool contains(const Aabb& o) const {
    return lo.x() <= o.lo.x() && lo.y() <= o.lo.y() && lo.z() <= o.lo.z() &&
           o.hi.x() <= hi.x() && o.hi.y() <= hi.y() && o.hi.z() <= hi.z();
  }
  Aabb grown(double m) const { return {lo.array() - m, hi.array() + m}; }
};

/// The world box of an oriented box of half extents `half` at pose p, grown by `slack` (m).
/// It contains every point that boxesOverlap(half, p, ...) can report as overlapping.
Aabb orientedBoxBounds(const Vec3& half, const Pose& p, double slack);

/// Uniform grid of fat boxes over the x-y plane. Bodies are 0-based indices.
class BroadPhase {
 public:
  /// cell: grid cell edge (m), > 0; bodies: how many bodies will be inserted.
  void reset(double cell, std::size_t bodies);

  /// Put body i's fat box into the grid (first time) or move it there.
  void setFatBox(int i, const Aabb& fat);
  bool inGrid(int i) const { return range_[i].in; }
  const Aabb& fatBox(int i) const { return fat_[i]; }

  /// Calls f(j) for every other body j whose fat box overlaps body i's; a j may be
  /// reported more than once (once per shared cell).
  template <class F>
  void query(int i, F&& f) const;

  /// Cells in use and grid memberships (for tests and benchmarks).
  std::size_t cellCount() const { return cells_.size(); }
  std::size_t memberships() const { return nodes_.size() - free_.size(); }

 private:
  struct Range {
    std::int32_t ix0 = 0, iy0 = 0, ix1 = -1, iy1 = -1;  ///< covered cells
    bool in = false;   ///< the body is in the grid
    bool big = false;  ///< covers more than kMaxCells: kept in big_ instead of the cells
  };
  struct Node {
    std::int32_t body;
    std::int32_t next;
  };
  static constexpr long kMaxCells = 1024;

  Range rangeOf(const Aabb& b) const;
  static std::uint64_t key(std::int32_t ix, std::int32_t iy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
           static_cast<std::uint32_t>(iy);
  }
  void insert(int i, const Range& r);
  void remove(int i, const Range& r);

  double inv_cell_ = 1.0;
  std::vector<Aabb> fat_;
  std::vector<Range> range_;
  tsl::robin_map<std::uint64_t, std::int32_t, MixHash> cells_;  ///< cell -> first node (-1: empty)
  std::vector<Node> nodes_;
  std::vector<std::int32_t> free_;
  std::vector<std::int32_t> big_;  ///< bodies too large for the grid, tested with everyone
};

template <class F>
void BroadPhase::query(int i, F&& f) const {
  const Aabb& box = fat_[i];
  const Range& r = range_[i];
  if (r.big) {
    for (std::size_t j = 0; j < fat_.size(); ++j)
      if (static_cast<int>(j) != i && inGrid(static_cast<int>(j)) && box.overlaps(fat_[j]))
        f(static_cast<int>(j));
    return;
  }
  for (std::int32_t ix = r.ix0; ix <= r.ix1; ++ix)
    for (std::int32_t iy = r.iy0; iy <= r.iy1; ++iy) {
      const auto it = cells_.find(key(ix, iy));
      if (it == cells_.end()) continue;
      for (std::int32_t n = it->second; n >= 0; n = nodes_[n].next) {
        const int j = nodes_[n].body;
        if (j != i && box.overlaps(fat_[j])) f(j);
      }
    }
  for (const std::int32_t j : big_)
    if (j != i && box.overlaps(fat_[j])) f(j);
}

}  // namespace core
}  // namespace domino_sim
