#include "domino_sim/core/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "domino_sim/core/forces.h"
#include "domino_sim/core/layout.h"
#include "domino_sim/core/narrow_phase.h"
#include "domino_sim/core/params.h"

namespace domino_sim {
namespace core {

namespace {

// The broad-phase box of a body exceeds its narrow-phase box by this much (m), more than
// the slack of the oriented-box test itself (1e-12 of the extents), so that every pair the
// test can pass is in the contact cache.
constexpr double kBoxSlack = 1e-9;

std::string fmtDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.5g", v);
  return buf;
}

std::string domino(int i) { return "domino " + std::to_string(i + 1); }

}  // namespace

World::World(const SimConfig& cfg) : World(cfg, sceneOf(cfg)) {}

World::World(const SimConfig& cfg, const Scene& scene, const WorldOptions& opt) {
  const std::string err = opt.check_config ? validateConfig(cfg) : std::string();
  if (!err.empty()) throw std::invalid_argument(err);
  m_ = buildModel(cfg, scene);
  init(scene, cfg.solver.sleep && opt.shared_settling);
}

World::World(const SimConfig& cfg, const Scene& scene, GhostTag) {
  m_ = buildModel(cfg, scene);
  init(scene, false);
}

void World::init(const Scene& scene, bool rest_groups) {
  scene_ = scene;
  pair_opt_ = pairOptions(m_);
  const std::size_t n = scene.bodies.size();
  st_ = SimState();
  st_.x.resize(n);
  st_.q.resize(n);
  st_.v.resize(n);
  st_.w.resize(n);
  st_.awake.assign(n, 0);
  bw_.R.resize(n);
  bw_.f.assign(n, Vec3::Zero());
  bw_.tau.assign(n, Vec3::Zero());
  hist_.resize(n);
  sleep_.resize(n);
  awake_.reset(n);
  floor_.assign(n, ContactState());
  for (std::size_t i = 0; i < n; ++i) {
    const BodyInit& b = scene.bodies[i];
    st_.x[i] = b.x;
    st_.q[i] = b.q.normalized();
    st_.v[i] = b.v;
    bw_.R[i] = st_.q[i].toRotationMatrix();
    st_.w[i] = bw_.R[i].transpose() * b.w;
  }

  // the broad phase: every body's box in the grid, a contact for every overlapping pair
  const std::size_t reserve = std::min<std::size_t>(3 * n, 4096) + 64;
  broad_.reset(m_.cell_size, n);
  pairs_.reset(n, reserve);
  for (std::size_t i = 0; i < n; ++i) {
    const int b = static_cast<int>(i);
    const Aabb tight = orientedBoxBounds(m_.box_half[m_.shape[b]], Pose{st_.x[b], bw_.R[b]}, kBoxSlack);
    broad_.setFatBox(b, tight.grown(m_.fat_margin));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int a = static_cast<int>(i);
    broad_.query(a, [&](int j) {
      if (j > a && pairs_.find(a, j) < 0) pairs_.create(a, j);
    });
  }
  // scratch of the step loop, sized so that a wave does not reallocate it
  touched_.reserve(reserve);
  jobs_.reserve(reserve);
  job_contact_.reserve(reserve);
  job_shift_.reserve(reserve);
  drop_.reserve(64);
  prev_.reserve(std::min<std::size_t>(n, 4096));

  events_.clear();
  events_.reserve(std::min<std::size_t>(4 * n, 4096) + 64);
  const std::size_t np = n > 0 ? n - 1 : 0;
  metrics_.contact_times.assign(np, kNoValue);
  metrics_.contact_heights.assign(np, kNoValue);
  metrics_.contact_speeds.assign(np, kNoValue);
  metrics_.front = n > 0 ? 1 : 0;

  // every body is awake and starts its integrator, but for those that settle together
  rest_of_.assign(n, -1);
  if (rest_groups) formRestGroups(scene);
  for (std::size_t i = 0; i < n; ++i)
    if (rest_of_[i] < 0) awake_.add(static_cast<int>(i), st_);
  awake_.sorted();
  stats_.cached_pairs = pairs_.size();
}

void World::fail(const std::string& msg) {
  status_ = WorldStatus::kError;
  error_ = msg;
}

bool World::step() {
  if (status_ != WorldStatus::kRunning) return false;
  // poses of the awake bodies
  updatePoses();
  // broad phase: refresh the boxes of the bodies that moved; make and drop contacts
  updatePairs(true);
  // narrow phase, wake-ups, forces, contact state, events and wave metrics
  if (!collide(Pass::kStep)) return false;
  savePrevious();
  // integration (under AB3 a body without a history starts with a Heun step)
  if (!integrate()) return false;
  // blow-up: a non-finite state restores the last good step
  if (!checkFinite()) return false;
  stats_.body_steps += stats_.awake;
  // sleeping: bodies still for sleep_time with all they touch leave the awake set
  if (m_.cfg.solver.sleep) updateSleep(m_, st_, hist_, pairs_, awake_, sleep_);
  // the shared settling of the bodies that started at rest
  if (!rest_.empty()) advanceRestGroups();
  ++st_.steps;
  st_.time = static_cast<double>(st_.steps) * m_.cfg.solver.dt;
  stats_.cached_pairs = pairs_.size();
  return true;
}

std::uint64_t World::step(std::uint64_t n) {
  std::uint64_t k = 0;
  while (k < n && step()) ++k;
  return k;
}

// ---------------------------------------------------------------------------------------
// poses and broad phase

void World::updatePoses() {
  for (const int i : awake_.sorted()) bw_.R[i] = st_.q[i].toRotationMatrix();
}

void World::updatePairs(bool drop) {
  const std::vector<int>& awake = awake_.sorted();
  for (const int i : awake) {
    const Aabb tight = orientedBoxBounds(m_.box_half[m_.shape[i]], Pose{st_.x[i], bw_.R[i]}, kBoxSlack);
    if (broad_.fatBox(i).contains(tight)) continue;
    broad_.setFatBox(i, tight.grown(m_.fat_margin));
    ++stats_.box_refreshes;
    broad_.query(i, [&](int j) {
      if (pairs_.find(i, j) >= 0) return;
      pairs_.create(i, j);
      ++stats_.pairs_created;
    });
  }
  if (!drop) return;
  // contacts of awake bodies whose boxes no longer overlap (each pair once)
  std::vector<int>& gone = drop_;
  gone.clear();
  for (const int i : awake)
    for (int k = pairs_.first(i); k >= 0; k = pairs_.next(k, i)) {
      const PairLink& l = pairs_.link(k);
      const int j = l.a == i ? l.b : l.a;
      if (st_.awake[j] && j < i) continue;
      if (!broad_.fatBox(i).overlaps(broad_.fatBox(j))) gone.push_back(k);
    }
  for (const int k : gone) {
    ContactState& s = pairs_.at(k).state;
    const PairLink l = pairs_.link(k);
    if (s.active) {
      // moved apart by more than the broad-phase margin in one step
      advanceContact(s, false, st_.time);
      events_.push_back(contactEvent(l.a, l.b, Transition::kEnded, s, st_.time));
      --active_;
    }
    pairs_.destroy(k);
    ++stats_.pairs_dropped;
  }
  gone.clear();
}

// ---------------------------------------------------------------------------------------
// narrow phase, wake-ups, forces, contact state

void World::gatherContacts(int body) {
  for (int k = pairs_.first(body); k >= 0; k = pairs_.next(k, body)) {
    PairContact& c = pairs_.at(k);
    if (c.gathered == eval_id_) continue;
    c.gathered = eval_id_;
    touched_.push_back(k);
  }
}

void World::solveTouched(std::size_t from) {
  // the box tests, then the near pairs' solves (together in SIMD lanes with pair_batch, else
  // one by one: pairs are independent, so the order of the two passes changes nothing), then
  // their results back into the contacts
  jobs_.clear();
  job_contact_.clear();
  job_shift_.clear();
  for (std::size_t n = from; n < touched_.size(); ++n) {
    const int k = touched_[n];
    if (predicting_) undo_.pairs.emplace_back(k, pairs_.at(k));
    const PairLink& l = pairs_.link(k);
    PairJob job;
    Vec3 shift;
    if (!preparePair(m_, l.a, l.b, st_, bw_, eval_id_, pairs_.at(k), stats_, job, shift))
      continue;
    jobs_.push_back(job);
    job_contact_.push_back(k);
    job_shift_.push_back(shift);
  }
  if (jobs_.empty()) return;
  if (m_.cfg.solver.pair_batch) {
    pairContactBatch(jobs_.data(), static_cast<int>(jobs_.size()), pair_opt_);
  } else {
    for (PairJob& j : jobs_)
      j.geom = pairContact(*j.A, j.pa, *j.B, j.pb, *j.hist, &j.info, pair_opt_);
  }
  for (std::size_t n = 0; n < jobs_.size(); ++n)
    finishPairSolve(jobs_[n], job_shift_[n], pairs_.at(job_contact_[n]), stats_);
}

void World::wakeBody(int k, Pass pass) {
  // a resting body that an awake body touches joins with the state of its group's
  // representative (world_rest.cpp): until then nothing has acted on it. The prediction of
  // a Heun step wakes it only for that prediction, at rest.
  if (pass == Pass::kStep && !rest_.empty() && rest_of_[k] >= 0) {
    materialize(k);
    if (st_.awake[k]) return;
  }
  // the history of a body at rest is all zeros (set when it fell asleep) and stays valid
  awake_.add(k, st_);
  sleep_.still_time[k] = 0.0;
  if (predicting_) undo_.woken.push_back(k);
}

bool World::collide(Pass pass) {
  const SolverSpec& sol = m_.cfg.solver;
  const double dt = sol.dt;
  const double t = st_.time;
  ++eval_id_;

  // the contacts of the awake bodies
  touched_.clear();
  for (std::size_t n = 0; n < awake_.size(); ++n) gatherContacts(awake_.list()[n]);

  // narrow phase
  solveTouched(0);

  // wake sleeping bodies that an awake body touches anew, or whose contact with an awake
  // body has changed by more than wake_overlap since they fell asleep; solve their pairs
  if (sol.sleep) {
    bool woke = true;
    while (woke) {
      woke = false;
      const std::size_t bodies = awake_.size(), contacts = touched_.size();
      for (std::size_t n = 0; n < contacts; ++n) {
        const int k = touched_[n];
        const PairLink& l = pairs_.link(k);
        if (st_.awake[l.a] == st_.awake[l.b]) continue;
        if (disturbs(pairs_.at(k), sol.wake_overlap)) {
          wakeBody(st_.awake[l.a] ? l.b : l.a, pass);
          woke = true;
        }
      }
      if (woke) {
        for (std::size_t n = bodies; n < awake_.size(); ++n) gatherContacts(awake_.list()[n]);
        solveTouched(contacts);
      }
    }
  }
  std::sort(touched_.begin(), touched_.end(),
            [this](int x, int y) { return pairs_.key(x) < pairs_.key(y); });
  const std::vector<int>& awake = awake_.sorted();
  stats_.awake = static_cast<int>(awake.size());

  // the floor contacts to evaluate: the awake bodies', and at the very first step also
  // those of the resting bodies (their contacts begin then, as every body's does)
  floor_ids_.clear();
  if (m_.floor) {
    if (st_.steps == 0 && pass == Pass::kStep && !rest_.empty()) {
      for (std::size_t i = 0; i < bodyCount(); ++i)
        if (st_.awake[i] || rest_of_[i] >= 0) floor_ids_.push_back(static_cast<int>(i));
    } else {
      floor_ids_.assign(awake.begin(), awake.end());
    }
  }

  // forces: gravity, then Eqs. (1)-(2) at every touching contact (pairs by body pair, then
  // the floor); an overlap beyond the bound is a numerical blow-up
  for (const int i : awake) applyGravity(m_, i, bw_);
  for (const int k : touched_) {
    PairContact& c = pairs_.at(k);
    if (!c.near) continue;
    const PairLink& l = pairs_.link(k);
    const ContactGeom& g = c.state.geom;
    if (!std::isfinite(g.depth)) {
      fail("numerical blow-up: contact solve between " + domino(l.a) + " and " + domino(l.b) +
           " returned a non-finite overlap");
      return false;
    }
    if (g.depth <= 0.0) continue;
    if (g.depth > m_.maxDepthOf(l.a, l.b)) {
      fail("numerical blow-up: overlap " + fmtDouble(g.depth) + " m between " + domino(l.a) +
           " and " + domino(l.b) + " exceeds the bound " + fmtDouble(m_.maxDepthOf(l.a, l.b)) +
           " m (max_overlap_ratio times the smaller body's smallest half length): raise kn, "
           "or lower dt if the run is unstable");
      return false;
    }
    // a contact that did not touch at the last evaluation began within the last step (at
    // the very first step every contact is as the scene set it: no onset)
    c.state.force = applyContactForce(m_.lawOf(l.a, l.b), l.a, l.b, g, dt, c.state.delta_t, st_, bw_,
                                      !c.state.active && st_.steps > 0);
  }
  // the floor contacts' geometry (together in SIMD lanes with pair_batch)
  floor_jobs_.resize(floor_ids_.size());
  for (std::size_t n = 0; n < floor_ids_.size(); ++n) {
    const int i = floor_ids_[n];
    floor_jobs_[n].s = &m_.shapeOf(i);
    floor_jobs_[n].p = Pose{st_.x[i], bw_.R[i]};
  }
  if (sol.pair_batch) {
    floorContactBatch(floor_jobs_.data(), static_cast<int>(floor_jobs_.size()));
  } else {
    for (FloorJob& j : floor_jobs_) j.geom = floorContact(*j.s, j.p);
  }
  for (std::size_t n = 0; n < floor_ids_.size(); ++n) {
    const int i = floor_ids_[n];
    ContactState& fs = floor_[i];
    if (predicting_) undo_.floor.emplace_back(i, fs);
    fs.geom = floor_jobs_[n].geom;
    if (fs.geom.depth <= 0.0) continue;
    if (fs.geom.depth > m_.maxFloorDepthOf(i)) {
      fail("numerical blow-up: overlap " + fmtDouble(fs.geom.depth) + " m between " + domino(i) +
           " and the floor exceeds the bound " + fmtDouble(m_.maxFloorDepthOf(i)) +
           " m (max_overlap_ratio times its smallest full length): the contact is too soft for "
           "this load; raise kn, or lower dt if the run is unstable");
      return false;
    }
    fs.force = applyContactForce(m_.floorLawOf(i), -1, i, fs.geom, dt, fs.delta_t, st_, bw_,
                                 !fs.active && st_.steps > 0);
  }

  // contact state: begin and end events, and the wave's first contacts
  for (const int k : touched_) {
    PairContact& c = pairs_.at(k);
    const PairLink& l = pairs_.link(k);
    const bool touching = c.near && c.state.geom.depth > 0.0;
    const Transition tr = advanceContact(c.state, touching, t);
    if (tr != Transition::kNone) {
      events_.push_back(contactEvent(l.a, l.b, tr, c.state, t));
      active_ += tr == Transition::kBegan ? 1 : -1;
    }
    if (tr == Transition::kBegan &&
        recordFirstContact(metrics_, l.a, l.b, t, dt, c.state.geom.depth, c.state.geom.point,
                           c.state.force.vn, c.have_last_depth, c.last_depth) &&
        predicting_)
      undo_.metric_pairs.push_back(l.a);
    c.have_last_depth = c.near;
    c.last_depth = c.near ? c.state.geom.depth : 0.0;
  }
  for (const int i : floor_ids_) {
    ContactState& fs = floor_[i];
    const Transition tr = advanceContact(fs, fs.geom.depth > 0.0, t);
    if (tr != Transition::kNone) {
      if (floor_events_) events_.push_back(contactEvent(-1, i, tr, fs, t));
      active_ += tr == Transition::kBegan ? 1 : -1;
    }
  }
  stats_.contacts = active_;
  return true;
}

// ---------------------------------------------------------------------------------------
// integration

void World::savePrevious() {
  const std::vector<int>& awake = awake_.list();
  prev_.resize(awake.size());
  for (std::size_t n = 0; n < awake.size(); ++n) {
    const int i = awake[n];
    prev_[n] = {st_.x[i], st_.v[i], st_.w[i], st_.q[i]};
  }
}

void World::restoreState() {
  const std::vector<int>& awake = awake_.list();
  for (std::size_t n = 0; n < awake.size(); ++n) {
    const int i = awake[n];
    st_.x[i] = prev_[n].x;
    st_.q[i] = prev_[n].q;
    st_.v[i] = prev_[n].v;
    st_.w[i] = prev_[n].w;
  }
}

bool World::integrate() {
  const std::vector<int>& awake = awake_.list();
  if (m_.cfg.solver.integrator == IntegratorType::kAB3)
    for (const int i : awake)
      if (hist_.count[i] == 0) return heunStart();
  for (const int i : awake) integrateBody(m_, i, derivs(m_, i, st_, bw_), st_, hist_);
  return true;
}

bool World::heunStart() {
  // A multistep method needs a history; a body without one takes a Heun (RK2) step, whose
  // local error O(dt^3) keeps AB3 third order: predict by Euler, evaluate the forces there,
  // correct with the mean slope. Bodies with a history take their AB step as usual, and the
  // prediction sees them where they will be.
  fresh_.clear();
  fresh_prev_.clear();
  d0_.clear();
  const std::vector<int>& awake = awake_.list();
  for (std::size_t n = 0; n < awake.size(); ++n) {
    const int i = awake[n];
    if (hist_.count[i] > 0) {
      integrateBody(m_, i, derivs(m_, i, st_, bw_), st_, hist_);
      continue;
    }
    fresh_.push_back(i);
    fresh_prev_.push_back(n);
    d0_.push_back(derivs(m_, i, st_, bw_));
    heunPredict(m_, i, d0_.back(), st_);
  }

  // forces at the prediction; everything it changes in contacts, events, metrics and
  // the awake set is undone (contacts the broad phase made for it stay, untouched)
  undo_.pairs.clear();
  undo_.floor.clear();
  undo_.metric_pairs.clear();
  undo_.woken.clear();
  undo_.front = metrics_.front;
  undo_.last_hit_time = metrics_.last_hit_time;
  undo_.events = events_.size();
  undo_.active = active_;
  undo_.stats = stats_;
  predicting_ = true;
  updatePoses();
  updatePairs(false);
  const bool ok = collide(Pass::kPredict);
  predicting_ = false;
  for (auto it = undo_.pairs.rbegin(); it != undo_.pairs.rend(); ++it) pairs_.at(it->first) = it->second;
  for (auto it = undo_.floor.rbegin(); it != undo_.floor.rend(); ++it) floor_[it->first] = it->second;
  for (const int a : undo_.metric_pairs)
    metrics_.contact_times[a] = metrics_.contact_heights[a] = metrics_.contact_speeds[a] = kNoValue;
  metrics_.front = undo_.front;
  metrics_.last_hit_time = undo_.last_hit_time;
  events_.resize(undo_.events);
  active_ = undo_.active;
  stats_ = undo_.stats;
  for (const int k : undo_.woken) st_.awake[k] = 0;
  if (!undo_.woken.empty()) awake_.compact(st_);
  undo_.woken.clear();
  if (!ok) {
    restoreState();
    return false;
  }
  for (std::size_t n = 0; n < fresh_.size(); ++n) {
    const int i = fresh_[n];
    heunCorrect(m_, i, prev_[fresh_prev_[n]], d0_[n], derivs(m_, i, st_, bw_), st_, hist_);
  }
  return true;
}

bool World::checkFinite() {
  for (const int i : awake_.list()) {
    if (st_.x[i].allFinite() && st_.v[i].allFinite() && st_.w[i].allFinite() &&
        st_.q[i].coeffs().allFinite())
      continue;
    restoreState();
    fail("numerical blow-up: " + domino(i) + " got a non-finite state at t = " +
         fmtDouble(st_.time) + " s; the state of the last good step is kept");
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// user actions and read-outs

void World::push(std::size_t i, double omega) {
  ScenePush p;
  p.body = static_cast<int>(i);
  push(p, omega);
}

void World::push(const ScenePush& push, double omega) {
  const std::size_t i = static_cast<std::size_t>(push.body);
  if (push.body < 0 || i >= bodyCount()) throw std::invalid_argument("push: no body " + std::to_string(push.body));
  // a body in a shared settling group becomes an ordinary body first (setBodyState would too,
  // but the push reads its pose)
  if (!rest_.empty() && rest_of_[i] >= 0) materialize(push.body);
  ScenePush p = push;
  if (!p.forward && p.dir.isZero()) p.dir = st_.q[i].toRotationMatrix().col(0);
  if (!p.forward && !(std::hypot(p.dir.x(), p.dir.y()) > 1e-12))
    throw std::invalid_argument("direction: not horizontal; give a heading");
  const auto vw = pushVelocity(p, m_.shapes[m_.shape[i]], st_.x[i], st_.q[i], omega);
  setBodyState(i, st_.x[i], st_.q[i], vw.first, vw.second);
}

void World::pushStart(double omega) {
  if (scene_.pushes.empty()) {
    push(0, omega);
    return;
  }
  for (const ScenePush& p : scene_.pushes) push(p, omega);
}

void World::setBodyState(std::size_t i, const Vec3& x, const Quat& q, const Vec3& v,
                         const Vec3& w_world) {
  if (i >= bodyCount()) throw std::invalid_argument("setBodyState: no body " + std::to_string(i));
  if (!x.allFinite() || !q.coeffs().allFinite() || !v.allFinite() || !w_world.allFinite() ||
      q.norm() < 1e-6)
    throw std::invalid_argument("setBodyState: non-finite position, orientation or velocity");
  const int b = static_cast<int>(i);
  if (!rest_.empty() && rest_of_[b] >= 0) materialize(b);
  if (!st_.awake[b]) wakeBody(b, Pass::kStep);
  awake_.sorted();
  st_.x[b] = x;
  st_.q[b] = q.normalized();
  bw_.R[b] = st_.q[b].toRotationMatrix();
  st_.v[b] = v;
  st_.w[b] = bw_.R[b].transpose() * w_world;
  sleep_.still_time[b] = 0.0;
  hist_.forget(b);
}

void World::currentContacts(std::vector<ContactInfo>& out) const {
  out.clear();
  std::vector<int> ks;
  for (const int k : pairs_.all())
    if (pairs_.at(k).state.active) ks.push_back(k);
  std::sort(ks.begin(), ks.end(), [this](int x, int y) { return pairs_.key(x) < pairs_.key(y); });
  for (const int k : ks) {
    const PairLink& l = pairs_.link(k);
    out.push_back({static_cast<std::uint32_t>(l.a + 1), static_cast<std::uint32_t>(l.b + 1),
                   pairs_.at(k).state.geom});
  }
  for (std::size_t i = 0; i < floor_.size(); ++i)
    if (floor_[i].active) out.push_back({0u, static_cast<std::uint32_t>(i + 1), floor_[i].geom});
}

std::vector<std::pair<int, int>> World::cachedPairs() const {
  std::vector<std::pair<int, int>> out;
  for (const int k : pairs_.all()) out.emplace_back(pairs_.link(k).a, pairs_.link(k).b);
  std::sort(out.begin(), out.end());
  return out;
}

double World::tilt(std::size_t i) const {
  const Quat& q = st_.q[i];
  const double c = 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y());
  return std::acos(std::max(-1.0, std::min(1.0, c)));
}

double World::kineticEnergy() const {
  // a body at rest has exactly zero velocities, so the sum over the awake bodies (in
  // ascending order) is the sum over all of them, bit for bit
  double e = 0.0;
  for (const int i : awake_.list()) {
    const int s = m_.shape[i];
    e += 0.5 * st_.v[i].squaredNorm() / m_.inv_mass[s] +
         0.5 * st_.w[i].dot(m_.inertia[s].cwiseProduct(st_.w[i]));
  }
  return e;
}

double World::maxSpeed() const {
  // sleeping and resting bodies have zero velocities
  double v = 0.0;
  for (const int i : awake_.list())
    v = std::max({v, st_.v[i].norm(), st_.w[i].norm() * m_.radius[m_.shape[i]]});
  return v;
}

double World::elasticEnergy() const {
  // 1/2 k_n delta^2 + 1/2 k_t |delta_t|^2 of every touching contact, with the law's series
  // stiffnesses. The overlaps are those of the current poses: a contact with an awake body is
  // measured anew (the floor in closed form, a pair by the midway solve warm-started from a
  // copy of its history), since the last evaluation saw the poses before the integration.
  // Contacts between resting bodies keep the overlap of their last evaluation (neither body
  // has been integrated since, but for the last step of one falling asleep); a resting body's
  // floor contact not yet evaluated (before the first step) is measured.
  auto springs = [](const PairLaw& law, double depth, const Vec3& delta_t) {
    if (!(depth > 0.0)) return 0.0;
    double e = 0.5 * law.kn * depth * depth;
    if (law.spring) e += 0.5 * law.kt * delta_t.squaredNorm();
    return e;
  };
  auto pose = [this](int i) { return Pose{st_.x[i], st_.q[i].toRotationMatrix()}; };
  double e = 0.0;
  for (std::size_t i = 0; i < bodyCount(); ++i) {
    const int a = static_cast<int>(i);
    if (m_.floor) {
      const ContactState& fs = floor_[i];
      const double depth = st_.awake[i] || !fs.active ? floorContact(m_.shapeOf(a), pose(a)).depth
                                                      : fs.geom.depth;
      e += springs(m_.floorLawOf(a), depth, fs.delta_t);
    }
    for (int k = pairs_.first(a); k >= 0; k = pairs_.next(k, a)) {
      const PairLink& l = pairs_.link(k);
      if (l.a != a) continue;  // each pair once
      const PairContact& c = pairs_.at(k);
      double depth = 0.0;
      if (st_.awake[l.a] || st_.awake[l.b]) {
        // in the frame narrow_phase.cpp solves in (the whole metres of body a's position)
        const Vec3 shift = wholeMetres(st_.x[l.a]);
        Pose pa = pose(l.a), pb = pose(l.b);
        pa.pos -= shift;
        pb.pos -= shift;
        const Superquadric &A = m_.shapeOf(l.a), &B = m_.shapeOf(l.b);
        if (boxesOverlap(A.half(), pa, B.half(), pb, m_.box_margin)) {
          MidwayHistory h = c.hist;
          if (!c.near) h.reset();
          for (int n = 0; n < h.count; ++n) h.x[n] -= shift;
          depth = pairContact(A, pa, B, pb, h, nullptr, pair_opt_).depth;
        }
      } else if (c.state.active && c.near) {
        depth = c.state.geom.depth;
      }
      e += springs(m_.lawOf(l.a, l.b), depth, c.state.delta_t);
    }
  }
  return e;
}

double World::potentialEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < bodyCount(); ++i)
    e += m_.cfg.solver.gravity * st_.x[i].z() / m_.invMass(static_cast<int>(i));
  return e;
}

}  // namespace core
}  // namespace domino_sim
