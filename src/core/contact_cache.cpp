#include "domino_sim/core/contact_cache.h"

#include <algorithm>

namespace domino_sim {
namespace core {

void ContactCache::reset(std::size_t bodies, std::size_t reserve) {
  hot_.clear();
  links_.clear();
  free_.clear();
  head_.assign(bodies, -1);
  map_.clear();
  hot_.reserve(reserve);
  links_.reserve(reserve);
  free_.reserve(reserve);
  map_.reserve(reserve);
}

int ContactCache::find(int i, int j) const {
  const auto it = map_.find(keyOf(std::min(i, j), std::max(i, j)));
  return it == map_.end() ? -1 : it->second;
}

int ContactCache::create(int i, int j) {
  const int a = std::min(i, j), b = std::max(i, j);
  int k;
  if (!free_.empty()) {
    k = free_.back();
    free_.pop_back();
    hot_[k] = PairContact();
  } else {
    k = static_cast<int>(hot_.size());
    hot_.emplace_back();
    links_.emplace_back();
  }
  PairLink& l = links_[k];
  l.a = a;
  l.b = b;
  l.next_a = head_[a];
  l.next_b = head_[b];
  head_[a] = k;
  head_[b] = k;
  map_.insert({keyOf(a, b), k});
  return k;
}

void ContactCache::unlink(int body, int k) {
  int prev = -1;
  for (int c = head_[body]; c >= 0; prev = c, c = next(c, body)) {
    if (c != k) continue;
    const int after = next(c, body);
    if (prev < 0)
      head_[body] = after;
    else if (links_[prev].a == body)
      links_[prev].next_a = after;
    else
      links_[prev].next_b = after;
    return;
  }
}

void ContactCache::destroy(int k) {
  PairLink& l = links_[k];
  unlink(l.a, k);
  unlink(l.b, k);
  map_.erase(keyOf(l.a, l.b));
  l = PairLink();
  free_.push_back(k);
}

std::vector<int> ContactCache::all() const {
  std::vector<int> out;
  for (const auto& kv : map_) out.push_back(kv.second);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace core
}  // namespace domino_sim
