// Bodies that start at rest and alone share one settling trajectory.
//
// A body placed at rest (zero velocities) with no other body within reach of its
// narrow-phase box feels only gravity and the floor, and its motion does not depend on
// where it stands: for two such bodies of the same shape, height and orientation every
// force, torque and integrator value is the same, bit for bit (the horizontal position
// enters only as p - x, which is exactly 0). So the bodies of such a group are not
// integrated one by one while they settle: one representative, a World of that body alone,
// is, until it falls asleep after sleep_time. A member counts as sleeping; the moment an
// awake body touches it (the wake-up test of a sleeper) it joins with the representative's
// state at its own x and y, awake, exactly as if it had been integrated all along. When the
// representative falls asleep (or moves) the remaining members become ordinary bodies. A
// standing row of any length costs one body while it settles, and its trajectory is the one
// of integrating every body (test_world_rest, test_golden).
//
// Only while a member rests this way does its reported state differ from the integrated
// one, in its velocity: the settling jitter of a standing paper domino is ~1e-14 m/s. The one
// case that is not bit-identical: a body without a history (pushed, or at t = 0) whose Heun
// prediction touches a member: the prediction sees the member at rest instead of jittering.
#include <array>
#include <cstring>
#include <map>

#include "domino_sim/core/world.h"

namespace domino_sim {
namespace core {

World::~World() = default;

void World::formRestGroups(const Scene& scene) {
  const std::size_t n = bodyCount();
  // candidates: at rest, and no other body within reach of the narrow-phase box
  std::vector<std::uint8_t> ok(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    ok[i] = scene.bodies[i].v == Vec3::Zero() && scene.bodies[i].w == Vec3::Zero();
  for (const int k : pairs_.all()) {
    const PairLink& l = pairs_.link(k);
    if (boxesOverlap(m_.shapeOf(l.a).half(), Pose{st_.x[l.a], bw_.R[l.a]}, m_.shapeOf(l.b).half(),
                     Pose{st_.x[l.b], bw_.R[l.b]}, m_.box_margin))
      ok[l.a] = ok[l.b] = 0;
  }
  // groups: the same shape, height and orientation, bit for bit
  using Key = std::array<std::uint64_t, 6>;
  auto bits = [](double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  std::map<Key, std::vector<int>> by_key;
  std::vector<Key> order;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i]) continue;
    const Quat& q = st_.q[i];
    const Key key{static_cast<std::uint64_t>(m_.shape[i]), bits(st_.x[i].z()), bits(q.w()),
                  bits(q.x()), bits(q.y()), bits(q.z())};
    auto& list = by_key[key];
    if (list.empty()) order.push_back(key);
    list.push_back(static_cast<int>(i));
  }
  for (const Key& key : order) {
    const std::vector<int>& members = by_key[key];
    if (members.size() < 2) continue;  // a lone body is simply integrated
    const int first = members.front();
    Scene alone;
    alone.floor = scene.floor;
    alone.shapes = {scene.shapes[m_.shape[first]]};
    BodyInit b = scene.bodies[first];
    b.shape = 0;
    alone.bodies = {b};
    auto g = std::make_unique<RestGroup>();
    g->ghost.reset(new World(m_.cfg, alone, GhostTag{}));
    g->x0 = g->ghost->st_.x[0];
    g->q0 = g->ghost->st_.q[0];
    g->members = members;
    const auto index = static_cast<std::int32_t>(rest_.size());
    for (const int i : members) {
      rest_of_[i] = index;
      hist_.rest(i);
    }
    rest_.push_back(std::move(g));
  }
}

void World::materialize(int i) {
  RestGroup& g = *rest_[rest_of_[i]];
  const World& G = *g.ghost;
  rest_of_[i] = -1;
  // the representative's state, at this body's place
  st_.x[i].z() = G.st_.x[0].z();
  st_.q[i] = G.st_.q[0];
  st_.v[i] = G.st_.v[0];
  st_.w[i] = G.st_.w[0];
  bw_.R[i] = G.bw_.R[0];
  for (int k = 0; k < 2; ++k) {
    hist_.a[k][i] = G.hist_.a[k][0];
    hist_.v[k][i] = G.hist_.v[k][0];
    hist_.al[k][i] = G.hist_.al[k][0];
    hist_.qd[k][i] = G.hist_.qd[k][0];
  }
  hist_.a_last[i] = G.hist_.a_last[0];
  hist_.al_last[i] = G.hist_.al_last[0];
  hist_.count[i] = G.hist_.count[0];
  sleep_.still_time[i] = G.sleep_.still_time[0];
  sleep_.anchor_x[i] = Vec3(st_.x[i].x(), st_.x[i].y(), G.sleep_.anchor_x[0].z());
  sleep_.anchor_q[i] = G.sleep_.anchor_q[0];
  const bool was_active = floor_[i].active;
  floor_[i] = G.floor_[0];
  Vec3& p = floor_[i].geom.point;
  p.x() = st_.x[i].x() + (p.x() - G.st_.x[0].x());
  p.y() = st_.x[i].y() + (p.y() - G.st_.x[0].y());
  active_ += static_cast<int>(floor_[i].active) - static_cast<int>(was_active);
  if (G.st_.awake[0]) awake_.add(i, st_);
}

void World::advanceRestGroups() {
  bool any_left = false;
  for (std::size_t index = 0; index < rest_.size(); ++index) {
    if (!rest_[index]) continue;
    RestGroup& g = *rest_[index];
    World& G = *g.ghost;
    const bool ok = G.step();
    G.clearEvents();
    const bool moved = G.st_.x[0] != g.x0 || G.st_.q[0].coeffs() != g.q0.coeffs();
    if (ok && G.st_.awake[0] && !moved) {
      any_left = true;
      continue;
    }
    // the representative fell asleep (or moves): its members become ordinary bodies
    for (const int i : g.members)
      if (rest_of_[i] == static_cast<std::int32_t>(index)) materialize(i);
    rest_[index].reset();
  }
  if (!any_left) rest_.clear();
}

}  // namespace core
}  // namespace domino_sim
