#include "domino_sim/core/broad_phase.h"

#include <algorithm>
#include <cmath>

namespace domino_sim {
namespace core {

Aabb orientedBoxBounds(const Vec3& half, const Pose& p, double slack) {
  const Vec3 e = p.R.cwiseAbs() * half + Vec3::Constant(slack);
  return {p.pos - e, p.pos + e};
}

void BroadPhase::reset(double cell, std::size_t bodies) {
  inv_cell_ = 1.0 / cell;
  fat_.assign(bodies, Aabb());
  range_.assign(bodies, Range());
  cells_.clear();
  nodes_.clear();
  free_.clear();
  big_.clear();
  // room for every body in 2 x 2 cells, so that a wave does not reallocate
  nodes_.reserve(4 * bodies + 16);
  free_.reserve(4 * bodies + 16);
  cells_.reserve(2 * bodies + 16);
}

BroadPhase::Range BroadPhase::rangeOf(const Aabb& b) const {
  // cell index of a coordinate, clamped far inside int32 (a body flung far away stays valid)
  auto cell = [this](double v) {
    const double c = std::floor(v * inv_cell_);
    if (!(c > -1e9)) return static_cast<std::int32_t>(-1000000000);
    if (!(c < 1e9)) return static_cast<std::int32_t>(1000000000);
    return static_cast<std::int32_t>(c);
  };
  Range r;
  r.ix0 = cell(b.lo.x());
  r.ix1 = cell(b.hi.x());
  r.iy0 = cell(b.lo.y());
  r.iy1 = cell(b.hi.y());
  const long n = (static_cast<long>(r.ix1) - r.ix0 + 1) * (static_cast<long>(r.iy1) - r.iy0 + 1);
  r.big = n > kMaxCells;
  r.in = true;
  return r;
}

void BroadPhase::insert(int i, const Range& r) {
  if (r.big) {
    big_.push_back(i);
    return;
  }
  for (std::int32_t ix = r.ix0; ix <= r.ix1; ++ix)
    for (std::int32_t iy = r.iy0; iy <= r.iy1; ++iy) {
      std::int32_t n;
      if (!free_.empty()) {
        n = free_.back();
        free_.pop_back();
      } else {
        n = static_cast<std::int32_t>(nodes_.size());
        nodes_.push_back(Node());
      }
      auto it = cells_.find(key(ix, iy));
      if (it == cells_.end()) it = cells_.insert({key(ix, iy), -1}).first;
      nodes_[n] = {i, it->second};
      it.value() = n;
    }
}

void BroadPhase::remove(int i, const Range& r) {
  if (r.big) {
    big_.erase(std::find(big_.begin(), big_.end(), i));
    return;
  }
  for (std::int32_t ix = r.ix0; ix <= r.ix1; ++ix)
    for (std::int32_t iy = r.iy0; iy <= r.iy1; ++iy) {
      auto it = cells_.find(key(ix, iy));
      std::int32_t prev = -1;
      for (std::int32_t n = it->second; n >= 0; prev = n, n = nodes_[n].next) {
        if (nodes_[n].body != i) continue;
        if (prev < 0)
          it.value() = nodes_[n].next;
        else
          nodes_[prev].next = nodes_[n].next;
        free_.push_back(n);
        break;
      }
    }
}

void BroadPhase::setFatBox(int i, const Aabb& fat) {
  const Range r = rangeOf(fat);
  const Range& old = range_[i];
  if (!old.in || old.big || r.big || old.ix0 != r.ix0 || old.ix1 != r.ix1 ||
      old.iy0 != r.iy0 || old.iy1 != r.iy1) {
    if (old.in) remove(i, old);
    insert(i, r);
    range_[i] = r;
  }
  fat_[i] = fat;
}

}  // namespace core
}  // namespace domino_sim
