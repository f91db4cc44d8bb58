#include "domino_sim/core/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "domino_sim/core/params.h"

namespace domino_sim {
namespace core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// q (x) (0, w) as (w, x, y, z) coefficients
inline Vec4 quatTimesPure(const Quat& q, const Vec3& w) {
  const Vec3 qv = q.vec();
  const Vec3 v = q.w() * w + qv.cross(w);
  return Vec4(-qv.dot(w), v.x(), v.y(), v.z());
}
inline Vec4 quatTimesPure(const Vec4& q, const Vec3& w) {
  return quatTimesPure(Quat(q[0], q[1], q[2], q[3]), w);
}
inline Vec4 toVec4(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }
inline Quat toQuat(const Vec4& c) { return Quat(c[0], c[1], c[2], c[3]).normalized(); }

// exp of a rotation vector as a unit quaternion
inline Quat expMap(const Vec3& phi) {
  const double a = phi.norm();
  if (a < 1e-12) return Quat(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  const Vec3 ax = phi / a;
  return Quat(Eigen::AngleAxisd(a, ax));
}

std::string fmtDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.5g", v);
  return buf;
}

}  // namespace

World::World(const SimConfig& cfg) : World(cfg, dominoRow(cfg)) {}

World::World(const SimConfig& cfg, const Scene& scene) : cfg_(cfg) {
  const std::string err = validateConfig(cfg);
  if (!err.empty()) throw std::invalid_argument(err);
  init(scene);
}

void World::init(const Scene& scene) {
  scene_ = scene;
  const std::size_t n = scene.bodies.size();
  st_ = SimState();
  st_.x.resize(n);
  st_.q.resize(n);
  st_.v.resize(n);
  st_.w.resize(n);
  st_.awake.assign(n, 1);
  shape_.resize(n);
  inv_mass_.resize(n);
  inertia_.resize(n);
  inv_inertia_.resize(n);
  radius_.resize(n);
  R_.resize(n);
  f_.assign(n, Vec3::Zero());
  tau_.assign(n, Vec3::Zero());
  for (int k = 0; k < 2; ++k) {
    a_hist_[k].assign(n, Vec3::Zero());
    v_hist_[k].assign(n, Vec3::Zero());
    al_hist_[k].assign(n, Vec3::Zero());
    qd_hist_[k].assign(n, Vec4::Zero());
  }
  a_last_.assign(n, Vec3::Zero());
  d0_.assign(n, Derivs{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec4::Zero()});
  al_last_.assign(n, Vec3::Zero());
  hist_.assign(n, 0);
  x_prev_.resize(n);
  v_prev_.resize(n);
  w_prev_.resize(n);
  q_prev_.resize(n);
  still_time_.assign(n, 0.0);
  sleep_cand_.assign(n, 0);
  anchor_x_.assign(n, Vec3::Zero());
  anchor_q_.assign(n, Quat::Identity());

  double min_half = kInf;
  for (const ShapeDef& s : scene.shapes) min_half = std::min(min_half, s.shape.half().minCoeff());
  max_depth_ = cfg_.solver.max_overlap_ratio * min_half;
  box_margin_ = std::min(cfg_.solver.box_margin, cfg_.solver.box_margin_ratio * min_half);

  for (std::size_t i = 0; i < n; ++i) {
    const BodyInit& b = scene.bodies[i];
    if (b.shape < 0 || static_cast<std::size_t>(b.shape) >= scene.shapes.size())
      throw std::invalid_argument("scene: body shape index out of range");
    const ShapeDef& s = scene.shapes[b.shape];
    shape_[i] = b.shape;
    inv_mass_[i] = 1.0 / s.mass.mass;
    inertia_[i] = s.mass.inertia;
    inv_inertia_[i] = s.mass.inertia.cwiseInverse();
    radius_[i] = s.shape.boundingRadius();
    st_.x[i] = b.x;
    st_.q[i] = b.q.normalized();
    st_.v[i] = b.v;
    R_[i] = st_.q[i].toRotationMatrix();
    st_.w[i] = R_[i].transpose() * b.w;
  }

  pairs_.clear();
  const int window = 2;  // pairs (i, i+1) and (i, i+2); pair_window is retired
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 1; d <= window && i + d < n; ++d) {
      PairSlot s;
      s.a = static_cast<int>(i);
      s.b = static_cast<int>(i + d);
      s.law = makePairLaw(cfg_.contact, mass(s.a).mass, mass(s.b).mass, cfg_.contact.mu_dd);
      pairs_.push_back(s);
    }
  floor_.assign(n, FloorSlot());
  for (std::size_t i = 0; i < n; ++i)
    floor_[i].law = makePairLaw(cfg_.contact, mass(i).mass, kInf, cfg_.contact.mu_df);

  events_.clear();
  events_.reserve(4 * (pairs_.size() + n) + 64);
  const std::size_t np = n > 0 ? n - 1 : 0;
  metrics_.contact_times.assign(np, kNoValue);
  metrics_.contact_heights.assign(np, kNoValue);
  metrics_.contact_speeds.assign(np, kNoValue);
  metrics_.front = n > 0 ? 1 : 0;
}

void World::fail(const std::string& msg) {
  status_ = WorldStatus::kError;
  error_ = msg;
}

void World::solvePair(PairSlot& s) {
  s.solved_step = eval_id_;
  ++stats_.pair_tests;
  const Pose pa{st_.x[s.a], R_[s.a]}, pb{st_.x[s.b], R_[s.b]};
  const Superquadric& A = shape(s.a);
  const Superquadric& B = shape(s.b);
  if (!boxesOverlap(A.half(), pa, B.half(), pb, box_margin_)) {
    s.near = false;
    s.hist.reset();
    return;
  }
  s.near = true;
  SolveInfo info;
  s.geom = pairContact(A, pa, B, pb, s.hist, &info);
  ++stats_.pair_solves;
  stats_.newton_iterations += info.iterations;
  if (info.cold) ++stats_.cold_starts;
  if (info.fallback) ++stats_.fallbacks;
}

void World::wake(int k) {
  // the history of a body at rest is all zeros (set when it fell asleep) and stays valid
  st_.awake[k] = 1;
  still_time_[k] = 0.0;
}

ContactForce World::applyContact(int a, int b, const ContactGeom& g, const PairLaw& law,
                                 Vec3& delta_t) {
  const Vec3 rb = g.point - st_.x[b];
  Vec3 vrel = st_.v[b] + (R_[b] * st_.w[b]).cross(rb);
  Vec3 ra = Vec3::Zero();
  if (a >= 0) {
    ra = g.point - st_.x[a];
    vrel -= st_.v[a] + (R_[a] * st_.w[a]).cross(ra);
  }
  const ContactForce cf = contactForce(law, g.normal, g.depth, vrel, cfg_.solver.dt, delta_t);
  f_[b] += cf.force;
  tau_[b] += rb.cross(cf.force);
  if (a >= 0) {
    f_[a] -= cf.force;
    tau_[a] -= ra.cross(cf.force);
  }
  return cf;
}

ContactEvent World::makeEvent(int a, int b, ContactEventKind kind, const ContactGeom& g) const {
  ContactEvent e;
  e.body_a = a < 0 ? 0u : static_cast<std::uint32_t>(a + 1);
  e.body_b = static_cast<std::uint32_t>(b + 1);
  e.kind = kind;
  e.time = st_.time;
  e.point = g.point;
  e.normal = g.normal;
  e.overlap = g.depth;
  e.height = g.point.z();
  return e;
}

bool World::evaluate() {
  const double dt = cfg_.solver.dt;
  const double t = st_.time;
  const std::size_t n = bodyCount();
  const bool sleep = cfg_.solver.sleep;
  std::uint8_t* awake = st_.awake.data();
  ++eval_id_;

  // poses
  for (std::size_t i = 0; i < n; ++i)
    if (awake[i]) R_[i] = st_.q[i].toRotationMatrix();

  // broad and narrow phase of the pairs that have an awake body
  for (PairSlot& s : pairs_)
    if (awake[s.a] || awake[s.b]) solvePair(s);

  // wake sleeping bodies that an awake body touches anew, or whose contact with an awake
  // body has changed by more than wake_overlap since they fell asleep; solve their pairs
  if (sleep) {
    bool woke = true;
    while (woke) {
      woke = false;
      for (PairSlot& s : pairs_) {
        if (s.solved_step != eval_id_ || awake[s.a] == awake[s.b]) continue;
        const double d = s.near ? std::max(s.geom.depth, 0.0) : 0.0;
        const bool disturbed = s.active ? std::abs(d - s.sleep_depth) > cfg_.solver.wake_overlap
                                        : d > 0.0;
        if (disturbed) {
          wake(awake[s.a] ? s.b : s.a);
          woke = true;
        }
      }
      if (woke)
        for (PairSlot& s : pairs_)
          if (s.solved_step != eval_id_ && (awake[s.a] || awake[s.b])) solvePair(s);
    }
  }

  // gravity
  const Vec3 g(0.0, 0.0, -cfg_.solver.gravity);
  int awake_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!awake[i]) continue;
    ++awake_count;
    f_[i] = g / inv_mass_[i];
    tau_[i].setZero();
  }
  int contacts = 0;

  // pair forces and events
  for (PairSlot& s : pairs_) {
    if (s.solved_step != eval_id_) {
      contacts += s.active;  // asleep pair, kept as it was
      continue;
    }
    const ContactGeom& geo = s.geom;
    if (s.near && !std::isfinite(geo.depth)) {
      fail("numerical blow-up: contact solve between domino " + std::to_string(s.a + 1) +
           " and domino " + std::to_string(s.b + 1) + " returned a non-finite overlap");
      return false;
    }
    if (s.near && geo.depth > 0.0) {
      if (geo.depth > max_depth_) {
        fail("numerical blow-up: overlap " + fmtDouble(geo.depth) + " m between domino " +
             std::to_string(s.a + 1) + " and domino " + std::to_string(s.b + 1) +
             " exceeds the bound " + fmtDouble(max_depth_) +
             " m (max_overlap_ratio times the smallest half length)");
        return false;
      }
      const ContactForce cf = applyContact(s.a, s.b, geo, s.law, s.delta_t);
      ++contacts;
      if (!s.active) {
        s.active = true;
        s.begin_time = t;
        s.peak_fn = 0.0;
        ContactEvent e = makeEvent(s.a, s.b, ContactEventKind::kBegin, geo);
        e.normal_force = cf.fn;
        e.tangential_force = cf.ft;
        e.normal_speed = -cf.vn;
        events_.push_back(e);
        // wave measurements: first contact of neighbours
        if (s.b == s.a + 1 && std::isnan(metrics_.contact_times[s.a])) {
          double tc = t;
          if (s.have_last_depth && s.last_depth <= 0.0)
            tc = t - dt * geo.depth / (geo.depth - s.last_depth);
          metrics_.contact_times[s.a] = tc;
          metrics_.contact_heights[s.a] = geo.point.z();
          metrics_.contact_speeds[s.a] = -cf.vn;
          metrics_.front = std::max(metrics_.front, s.b + 1);
        }
      }
      s.peak_fn = std::max(s.peak_fn, cf.fn);
      s.last_ft = cf.ft;
    } else if (s.active) {
      s.active = false;
      s.delta_t.setZero();
      ContactEvent e = makeEvent(s.a, s.b, ContactEventKind::kEnd, geo);
      e.normal_force = s.peak_fn;
      e.tangential_force = s.last_ft;
      e.duration = t - s.begin_time;
      events_.push_back(e);
    }
    s.have_last_depth = s.near;
    s.last_depth = s.near ? geo.depth : 0.0;
  }

  // floor contacts
  if (scene_.floor) {
    for (std::size_t i = 0; i < n; ++i) {
      FloorSlot& fs = floor_[i];
      if (!awake[i]) {
        contacts += fs.active;
        continue;
      }
      const ContactGeom geo = floorContact(shape(i), Pose{st_.x[i], R_[i]});
      fs.geom = geo;
      const int b = static_cast<int>(i);
      if (geo.depth > 0.0) {
        if (geo.depth > max_depth_) {
          fail("numerical blow-up: overlap " + fmtDouble(geo.depth) + " m between domino " +
               std::to_string(i + 1) + " and the floor exceeds the bound " +
               fmtDouble(max_depth_) + " m (max_overlap_ratio times the smallest half length)");
          return false;
        }
        const ContactForce cf = applyContact(-1, b, geo, fs.law, fs.delta_t);
        ++contacts;
        if (!fs.active) {
          fs.active = true;
          fs.begin_time = t;
          fs.peak_fn = 0.0;
          if (floor_events_) {
            ContactEvent e = makeEvent(-1, b, ContactEventKind::kBegin, geo);
            e.normal_force = cf.fn;
            e.tangential_force = cf.ft;
            e.normal_speed = -cf.vn;
            events_.push_back(e);
          }
        }
        fs.peak_fn = std::max(fs.peak_fn, cf.fn);
        fs.last_ft = cf.ft;
      } else if (fs.active) {
        fs.active = false;
        fs.delta_t.setZero();
        if (floor_events_) {
          ContactEvent e = makeEvent(-1, b, ContactEventKind::kEnd, geo);
          e.normal_force = fs.peak_fn;
          e.tangential_force = fs.last_ft;
          e.duration = t - fs.begin_time;
          events_.push_back(e);
        }
      }
    }
  }

  stats_.awake = awake_count;
  stats_.contacts = contacts;
  return true;
}

bool World::step() {
  if (status_ != WorldStatus::kRunning) return false;
  const double dt = cfg_.solver.dt;
  const std::size_t n = bodyCount();
  const std::uint8_t* awake = st_.awake.data();

  // forces at the current state (contacts, events, measurements)
  if (!evaluate()) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!awake[i]) continue;
    x_prev_[i] = st_.x[i];
    q_prev_[i] = st_.q[i];
    v_prev_[i] = st_.v[i];
    w_prev_[i] = st_.w[i];
  }

  // integrate; bodies that start (t = 0, woken, pushed) take a Heun step under AB3
  bool fresh = false;
  if (cfg_.solver.integrator == IntegratorType::kAB3)
    for (std::size_t i = 0; i < n; ++i) fresh |= awake[i] && hist_[i] == 0;
  if (fresh) {
    if (!heunStart()) return false;
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (awake[i]) integrate(static_cast<int>(i));
  }

  // blow-up: keep the last good state
  for (std::size_t i = 0; i < n; ++i) {
    if (!awake[i]) continue;
    if (!st_.x[i].allFinite() || !st_.v[i].allFinite() || !st_.w[i].allFinite() ||
        !st_.q[i].coeffs().allFinite()) {
      restoreState();
      fail("numerical blow-up: domino " + std::to_string(i + 1) +
           " got a non-finite state at t = " + fmtDouble(st_.time) +
           " s; the state of the last good step is kept");
      return false;
    }
  }

  stats_.body_steps += stats_.awake;
  if (cfg_.solver.sleep) updateSleep();
  ++st_.steps;
  st_.time = static_cast<double>(st_.steps) * dt;
  return true;
}

void World::restoreState() {
  for (std::size_t k = 0; k < bodyCount(); ++k) {
    if (!st_.awake[k]) continue;
    st_.x[k] = x_prev_[k];
    st_.q[k] = q_prev_[k];
    st_.v[k] = v_prev_[k];
    st_.w[k] = w_prev_[k];
  }
}

World::Derivs World::derivs(int i) const {
  Derivs d;
  const Vec3& w = st_.w[i];
  d.a = f_[i] * inv_mass_[i];
  const Vec3 tb = R_[i].transpose() * tau_[i];
  d.al = (tb - w.cross(inertia_[i].cwiseProduct(w))).cwiseProduct(inv_inertia_[i]);
  d.qd = 0.5 * quatTimesPure(st_.q[i], w);
  d.v = st_.v[i];
  return d;
}

bool World::heunStart() {
  // A multistep method needs a history; a body without one takes a Heun (RK2) step, whose
  // local error O(dt^3) keeps AB3 third order: predict by Euler, evaluate the forces there,
  // correct with the mean slope. Bodies with a history take their AB step as usual, and the
  // prediction sees them where they will be.
  const double dt = cfg_.solver.dt;
  const std::size_t n = bodyCount();
  pairs_saved_ = pairs_;
  floor_saved_ = floor_;
  const std::size_t events_saved = events_.size();
  metrics_saved_ = metrics_;
  const WorldStats stats_saved = stats_;
  awake_saved_ = st_.awake;
  hist_saved_ = hist_;
  for (std::size_t i = 0; i < n; ++i) {
    if (!st_.awake[i]) continue;
    if (hist_[i] > 0) {
      integrate(static_cast<int>(i));
      continue;
    }
    d0_[i] = derivs(static_cast<int>(i));
    st_.x[i] += dt * d0_[i].v;
    st_.v[i] += dt * d0_[i].a;
    st_.w[i] += dt * d0_[i].al;
    st_.q[i] = toQuat(toVec4(st_.q[i]) + dt * d0_[i].qd);
  }
  const bool ok = evaluate();
  // forget the prediction's contacts, events and wake-ups
  pairs_ = pairs_saved_;
  floor_ = floor_saved_;
  events_.resize(events_saved);
  metrics_ = metrics_saved_;
  stats_ = stats_saved;
  for (std::size_t i = 0; i < n; ++i)
    if (!awake_saved_[i] && st_.awake[i]) st_.awake[i] = 0;
  if (!ok) {
    restoreState();
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!st_.awake[i] || hist_saved_[i] > 0) continue;
    const Derivs d1 = derivs(static_cast<int>(i));
    const Derivs& d0 = d0_[i];
    st_.x[i] = x_prev_[i] + 0.5 * dt * (d0.v + d1.v);
    st_.v[i] = v_prev_[i] + 0.5 * dt * (d0.a + d1.a);
    st_.w[i] = w_prev_[i] + 0.5 * dt * (d0.al + d1.al);
    st_.q[i] = toQuat(toVec4(q_prev_[i]) + 0.5 * dt * (d0.qd + d1.qd));
    // the slopes at the start become the AB history
    v_hist_[0][i] = d0.v;
    a_hist_[0][i] = d0.a;
    al_hist_[0][i] = d0.al;
    qd_hist_[0][i] = d0.qd;
    hist_[i] = 1;
  }
  return true;
}

std::uint64_t World::step(std::uint64_t n) {
  std::uint64_t k = 0;
  while (k < n && step()) ++k;
  return k;
}

void World::integrate(int i) {
  const double dt = cfg_.solver.dt;
  Vec3& x = st_.x[i];
  Vec3& v = st_.v[i];
  Vec3& w = st_.w[i];
  Quat& q = st_.q[i];
  // accelerations: translation in world, rotation from Euler's equations in body axes
  const Derivs d = derivs(i);
  const Vec3& a = d.a;
  const Vec3& al = d.al;

  switch (cfg_.solver.integrator) {
    case IntegratorType::kAB3: {
      const Vec4& qd = d.qd;
      const Vec4 qc = toVec4(q);
      const int h = hist_[i];
      Vec3 dx, dv, dw;
      Vec4 dq;
      if (h == 0) {
        // not reached: step() gives bodies without a history a Heun step (heunStart)
        dx = dt * v;
        dv = dt * a;
        dw = dt * al;
        dq = dt * qd;
      } else if (h == 1) {
        // second step: two-step Adams-Bashforth
        dx = dt * (1.5 * v - 0.5 * v_hist_[0][i]);
        dv = dt * (1.5 * a - 0.5 * a_hist_[0][i]);
        dw = dt * (1.5 * al - 0.5 * al_hist_[0][i]);
        dq = dt * (1.5 * qd - 0.5 * qd_hist_[0][i]);
      } else {
        // third-order Adams-Bashforth: y+ = y + dt (23 f0 - 16 f1 + 5 f2) / 12
        constexpr double c0 = 23.0 / 12.0, c1 = -16.0 / 12.0, c2 = 5.0 / 12.0;
        dx = dt * (c0 * v + c1 * v_hist_[0][i] + c2 * v_hist_[1][i]);
        dv = dt * (c0 * a + c1 * a_hist_[0][i] + c2 * a_hist_[1][i]);
        dw = dt * (c0 * al + c1 * al_hist_[0][i] + c2 * al_hist_[1][i]);
        dq = dt * (c0 * qd + c1 * qd_hist_[0][i] + c2 * qd_hist_[1][i]);
      }
      v_hist_[1][i] = v_hist_[0][i];
      v_hist_[0][i] = v;
      a_hist_[1][i] = a_hist_[0][i];
      a_hist_[0][i] = a;
      al_hist_[1][i] = al_hist_[0][i];
      al_hist_[0][i] = al;
      qd_hist_[1][i] = qd_hist_[0][i];
      qd_hist_[0][i] = qd;
      hist_[i] = std::min(h + 1, 2);
      x += dx;
      v += dv;
      w += dw;
      q = toQuat(qc + dq);
      break;
    }
    case IntegratorType::kVerlet: {
      // v and w hold the predicted velocities used by the forces; correct them first
      const Vec3 al0 = hist_[i] ? al_last_[i] : al;
      const Vec3 a0 = hist_[i] ? a_last_[i] : a;
      const Vec3 vk = v + 0.5 * dt * (a - a0);
      const Vec3 wk = w + 0.5 * dt * (al - al0);
      x += dt * vk + 0.5 * dt * dt * a;
      q = (q * expMap(dt * (wk + 0.5 * dt * al))).normalized();
      v = vk + dt * a;
      w = wk + dt * al;
      a_last_[i] = a;
      al_last_[i] = al;
      hist_[i] = 1;
      break;
    }
    case IntegratorType::kEuler: {
      v += dt * a;
      w += dt * al;
      x += dt * v;
      q = (q * expMap(dt * w)).normalized();
      break;
    }
  }
}

void World::updateSleep() {
  // A body sleeps once it and every awake body it touches have been still for sleep_time.
  // Unlike whole-island sleeping this lets the fallen rows behind a running wave sleep
  // while the front moves; a sleeper is woken when a contact with an awake body changes.
  const std::size_t n = bodyCount();
  const double vs = cfg_.solver.sleep_speed;
  const double ts = cfg_.solver.sleep_time;
  const double dt = cfg_.solver.dt;
  std::uint8_t* awake = st_.awake.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (!awake[i]) continue;
    // still: slow, or jittering in place. A flat face on a single contact point rocks in a
    // tiny limit cycle (~1e-5 rad, see doc/contact.md) faster than sleep_speed allows; its
    // pose stays within still_drift and still_angle of where the still period began.
    const bool slow = st_.v[i].norm() < vs && st_.w[i].norm() * radius_[i] < vs;
    const bool in_place = still_time_[i] > 0.0 && (st_.x[i] - anchor_x_[i]).norm() < cfg_.solver.still_drift &&
                          st_.q[i].angularDistance(anchor_q_[i]) < cfg_.solver.still_angle;
    if (slow || in_place) {
      if (still_time_[i] == 0.0) {
        anchor_x_[i] = st_.x[i];
        anchor_q_[i] = st_.q[i];
      }
      still_time_[i] += dt;
    } else {
      still_time_[i] = 0.0;
    }
    sleep_cand_[i] = still_time_[i] >= ts;
  }
  for (const PairSlot& s : pairs_) {
    if (!s.active || !awake[s.a] || !awake[s.b]) continue;
    if (still_time_[s.b] < ts) sleep_cand_[s.a] = 0;
    if (still_time_[s.a] < ts) sleep_cand_[s.b] = 0;
  }
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!awake[i] || !sleep_cand_[i]) continue;
    awake[i] = 0;
    restHistory(static_cast<int>(i));
    any = true;
  }
  if (!any) return;
  // remember each sleeping contact's overlap, to notice when an awake partner disturbs it
  for (PairSlot& s : pairs_)
    if (s.active && (sleep_cand_[s.a] || sleep_cand_[s.b])) s.sleep_depth = s.last_depth;
  for (std::size_t i = 0; i < n; ++i) sleep_cand_[i] = 0;
}

void World::restHistory(int i) {
  // at rest: no velocity, and a derivative history of zeros, so that waking up continues
  // the multistep method exactly as if the body had been integrated all along
  st_.v[i].setZero();
  st_.w[i].setZero();
  for (int k = 0; k < 2; ++k) {
    a_hist_[k][i].setZero();
    v_hist_[k][i].setZero();
    al_hist_[k][i].setZero();
    qd_hist_[k][i].setZero();
  }
  a_last_[i].setZero();
  al_last_[i].setZero();
  hist_[i] = 2;
}

void World::push(std::size_t i, double omega) {
  const auto vw = edgeRotationVelocity(scene_.shapes[shape_[i]], st_.x[i], st_.q[i], omega);
  setBodyState(i, st_.x[i], st_.q[i], vw.first, vw.second);
}

void World::setBodyState(std::size_t i, const Vec3& x, const Quat& q, const Vec3& v,
                         const Vec3& w_world) {
  if (i >= bodyCount()) throw std::invalid_argument("setBodyState: no body " + std::to_string(i));
  if (!x.allFinite() || !q.coeffs().allFinite() || !v.allFinite() || !w_world.allFinite() ||
      q.norm() < 1e-6)
    throw std::invalid_argument("setBodyState: non-finite position, orientation or velocity");
  if (!st_.awake[i]) wake(static_cast<int>(i));
  st_.x[i] = x;
  st_.q[i] = q.normalized();
  R_[i] = st_.q[i].toRotationMatrix();
  st_.v[i] = v;
  st_.w[i] = R_[i].transpose() * w_world;
  still_time_[i] = 0.0;
  resetHistory(static_cast<int>(i));
}

void World::currentContacts(std::vector<ContactInfo>& out) const {
  out.clear();
  for (const PairSlot& s : pairs_)
    if (s.active)
      out.push_back({static_cast<std::uint32_t>(s.a + 1), static_cast<std::uint32_t>(s.b + 1), s.geom});
  for (std::size_t i = 0; i < floor_.size(); ++i)
    if (floor_[i].active) out.push_back({0u, static_cast<std::uint32_t>(i + 1), floor_[i].geom});
}

double World::tilt(std::size_t i) const {
  const Quat& q = st_.q[i];
  const double c = 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y());
  return std::acos(std::max(-1.0, std::min(1.0, c)));
}

double World::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < bodyCount(); ++i)
    e += 0.5 * st_.v[i].squaredNorm() / inv_mass_[i] +
         0.5 * st_.w[i].dot(inertia_[i].cwiseProduct(st_.w[i]));
  return e;
}

double World::potentialEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < bodyCount(); ++i)
    e += cfg_.solver.gravity * st_.x[i].z() / inv_mass_[i];
  return e;
}

}  // namespace core
}  // namespace domino_sim
