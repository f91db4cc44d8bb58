// Bullet peer for the side-by-side benchmark (issue 7, bench/peers/run_peers.py): the paper's
// domino row as Bullet boxes in a btDiscreteDynamicsWorld at Bullet's default fixed step.
//
//   bullet_dominoes [key=value ...]      one JSON line on stdout
//
// Keys (defaults = the common scene of ../shared/peers/README.md):
//   s=1.8 n=30 tend=1.5 dt=0.0041666666666666667 (1/240 s) iters=10 omega=10
//   mu_dd=0.11 mu_df=0.90 restitution=0 margin=0 (0: Bullet's own box margin)
//   T=0.0077 W=0.0219 H=0.0432 rho=631
//
// Scene: dominoes are btBoxShape(T/2, W/2, H/2) of mass rho T W H (cuboid inertia), standing
// on a static plane z = 0, centres at x = k (s + 1) T; domino 1 turns at omega about its
// leading bottom edge (angular velocity omega about +y, centre velocity omega x r from the
// edge). Friction and restitution are set per pair type through Bullet's combine callbacks:
// mu_dd between dominoes, mu_df with the floor, `restitution` for both (Bullet's default is 0;
// the DEM's eta = 0.194 corresponds to e = 0.54). Everything else is Bullet's default:
// sequential impulse solver (iters iterations), ERP 0.2, split impulse off below 4 cm of
// penetration, sleeping after 2 s at rest (longer than the run).
//
// Touch times: Bullet detects contacts at the start of a step, on the poses left by the
// previous step, so a manifold point with distance <= 0 between dominoes k and k+1 found
// during step j (1-based) dates the first touch at (j - 1) dt ("t_touch", the engine's own
// resolution). "t_touch_interp" moves it between the last separated pose and the first
// touching one by linear interpolation of the boxes' signed distance (after the run, not timed).
// V_i = 2 pitch / (t_(i+1) - t_(i-1)) with t_i the touch of dominoes i and i+1 (1-based), as
// domino_run's speeds[] (speeds[i-1] = V_i); v_inf = mean of V_i over i = 15 .. n-2.
// cpu_s: CPU time (CLOCK_PROCESS_CPUTIME_ID) of the stepping loop (stepSimulation and the
// manifold scan); wall_s the same on the steady clock.
#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "domino_sim/core/metrics.h"  // the wave speeds, as domino_run computes them

namespace {

struct Options {
  double s = 1.8, tend = 1.5, dt = 1.0 / 240.0, omega = 10.0;
  double mu_dd = 0.11, mu_df = 0.90, restitution = 0.0, margin = 0.0;
  double T = 0.0077, W = 0.0219, H = 0.0432, rho = 631.0;
  int n = 30, iters = 10;
};

const int kFloor = -1;  // user index of the floor; dominoes are 0 .. n-1
Options g_opt;

btScalar combinedFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return (a->getUserIndex() == kFloor || b->getUserIndex() == kFloor) ? g_opt.mu_df : g_opt.mu_dd;
}
btScalar combinedRestitution(const btCollisionObject*, const btCollisionObject*) {
  return g_opt.restitution;
}

double cpuNow() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

[[noreturn]] void usage(const std::string& why, int code = 2) {
  std::fprintf(code ? stderr : stdout,
               "bullet_dominoes: %s\nusage: bullet_dominoes [s=1.8 n=30 tend=1.5 dt=0.004166666666666667 (1/240) iters=10 omega=10 "
               "mu_dd=0.11 mu_df=0.90 restitution=0 margin=0 T=0.0077 W=0.0219 H=0.0432 rho=631]\n",
               why.c_str());
  std::exit(code);
}

Options parse(int argc, char** argv) {
  Options o;
  std::map<std::string, double*> d = {{"s", &o.s},         {"tend", &o.tend},   {"dt", &o.dt},
                                      {"omega", &o.omega}, {"mu_dd", &o.mu_dd}, {"mu_df", &o.mu_df},
                                      {"restitution", &o.restitution},          {"margin", &o.margin},
                                      {"T", &o.T},         {"W", &o.W},         {"H", &o.H},
                                      {"rho", &o.rho}};
  std::map<std::string, int*> i = {{"n", &o.n}, {"iters", &o.iters}};
  for (int a = 1; a < argc; ++a) {
    std::string arg = argv[a];
    if (arg == "-h" || arg == "--help") usage("the paper's domino row as Bullet boxes; one JSON line on stdout", 0);
    auto eq = arg.find('=');
    if (eq == std::string::npos) usage("not key=value: " + arg);
    std::string k = arg.substr(0, eq), v = arg.substr(eq + 1);
    char* end = nullptr;
    if (d.count(k)) {
      *d[k] = std::strtod(v.c_str(), &end);
    } else if (i.count(k)) {
      *i[k] = static_cast<int>(std::strtol(v.c_str(), &end, 10));
    } else {
      usage("unknown key " + k);
    }
    if (end == v.c_str() || *end != '\0') usage("bad value for " + k + ": " + v);
  }
  if (o.n < 4 || o.dt <= 0 || o.tend <= 0 || o.iters < 1) usage("need n >= 4, dt > 0, tend > 0, iters >= 1");
  return o;
}

// Signed distance between two boxes of half extents h, approximated by their corners: the
// smallest signed distance of a corner of one box to the other box. It is exact for the
// corner/edge-on-face contacts of a domino row; Bullet's own GJK (float) was off by millimetres
// for near-parallel faces, so it is not used.
double pointBox(const btTransform& box, const btVector3& h, const btVector3& p) {
  const btVector3 q = box.invXform(p);
  double out2 = 0, in = -1e300;
  for (int a = 0; a < 3; ++a) {
    const double e = std::fabs(static_cast<double>(q[a])) - h[a];
    if (e > 0) out2 += e * e;
    in = std::max(in, e);
  }
  return out2 > 0 ? std::sqrt(out2) : in;
}
double boxDistance(const btVector3& h, const btTransform& a, const btTransform& b) {
  double d = 1e300;
  for (int c = 0; c < 8; ++c) {
    const btVector3 corner((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z());
    d = std::min(d, pointBox(b, h, a * corner));
    d = std::min(d, pointBox(a, h, b * corner));
  }
  return d;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
std::string array(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + num(v[k]);
  return s + "]";
}

}  // namespace

using domino_sim::core::intrinsicSpeed;
using domino_sim::core::waveSpeeds;

int main(int argc, char** argv) {
  g_opt = parse(argc, argv);
  const Options& o = g_opt;
  const int n = o.n;
  const double pitch = (o.s + 1.0) * o.T;
  const double mass = o.rho * o.T * o.W * o.H;

  gCalculateCombinedFrictionCallback = combinedFriction;
  gCalculateCombinedRestitutionCallback = combinedRestitution;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = o.iters;

  btStaticPlaneShape floorShape(btVector3(0, 0, 1), 0);
  btRigidBody floor(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &floorShape));
  floor.setUserIndex(kFloor);
  world.addRigidBody(&floor);

  const btVector3 half(o.T / 2, o.W / 2, o.H / 2);
  btBoxShape box(half);
  if (o.margin > 0) box.setMargin(o.margin);
  btVector3 inertia;
  box.calculateLocalInertia(mass, inertia);
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  for (int k = 0; k < n; ++k) {
    btTransform tr;
    tr.setIdentity();
    tr.setOrigin(btVector3(k * pitch, 0, o.H / 2));
    btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, &box, inertia);
    ci.m_startWorldTransform = tr;
    bodies.emplace_back(new btRigidBody(ci));
    bodies.back()->setUserIndex(k);
    world.addRigidBody(bodies.back().get());
  }
  // domino 1 turns about its leading bottom edge (x = +T/2, z = 0): v = omega x r
  const btVector3 w(0, o.omega, 0), r(-o.T / 2, 0, o.H / 2);
  bodies[0]->setAngularVelocity(w);
  bodies[0]->setLinearVelocity(w.cross(r));

  const int steps = static_cast<int>(std::lround(o.tend / o.dt));
  std::vector<double> t_touch(n - 1, NAN);
  std::vector<int> touch_step(n - 1, -1);  // the 1-based step in which the touch was found
  std::vector<std::vector<btTransform>> poses(steps + 1, std::vector<btTransform>(n));
  for (int k = 0; k < n; ++k) poses[0][k] = bodies[k]->getWorldTransform();
  int substeps = 0;
  double cpu = 0;
  const auto w0 = std::chrono::steady_clock::now();
  for (int j = 1; j <= steps; ++j) {
    const double c0 = cpuNow();
    substeps += world.stepSimulation(o.dt, 1, o.dt);
    const int m = dispatcher.getNumManifolds();
    for (int q = 0; q < m; ++q) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(q);
      int a = pm->getBody0()->getUserIndex(), b = pm->getBody1()->getUserIndex();
      if (a > b) std::swap(a, b);
      if (a < 0 || b != a + 1 || touch_step[a] >= 0) continue;
      for (int p = 0; p < pm->getNumContacts(); ++p) {
        if (pm->getContactPoint(p).getDistance() <= 0) {
          touch_step[a] = j;
          t_touch[a] = (j - 1) * o.dt;
          break;
        }
      }
    }
    cpu += cpuNow() - c0;
    for (int k = 0; k < n; ++k) poses[j][k] = bodies[k]->getWorldTransform();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();

  // after the run: onsets between poses (touch found in step j: poses[j-1] touches)
  std::vector<double> t_interp(n - 1, NAN);
  for (int a = 0; a + 1 < n; ++a) {
    const int j = touch_step[a];
    if (j < 0) continue;
    const int k1 = j - 1;  // the pose whose contact step j found
    if (k1 == 0) {
      t_interp[a] = 0;
      continue;
    }
    const double d0 = boxDistance(half, poses[k1 - 1][a], poses[k1 - 1][a + 1]);
    const double d1 = boxDistance(half, poses[k1][a], poses[k1][a + 1]);
    t_interp[a] = (d0 > 0 && d1 < d0)
                      ? (k1 - 1 + std::min(1.0, d0 / (d0 - d1))) * o.dt
                      : t_touch[a];
  }
  double max_y = 0;
  for (const auto& pose : poses)
    for (const auto& tr : pose) max_y = std::max(max_y, std::fabs(static_cast<double>(tr.getOrigin().y())));

  const std::vector<double> v = waveSpeeds(t_touch, pitch), vi = waveSpeeds(t_interp, pitch);
  int ntouch = 0;
  for (double t : t_touch) ntouch += std::isfinite(t);
  std::printf(
      "{\"engine\":\"bullet-%d.%02d-box\",\"precision\":\"%s\",\"s\":%s,\"n\":%d,\"tend\":%s,\"dt\":%s,"
      "\"steps\":%d,\"substeps\":%d,\"iters\":%d,\"omega\":%s,\"mu_dd\":%s,\"mu_df\":%s,\"restitution\":%s,"
      "\"margin\":%s,\"mass\":%s,\"pitch\":%s,\"cpu_s\":%s,\"wall_s\":%s,\"rtf_cpu\":%s,\"ntouch\":%d,"
      "\"max_abs_y_mm\":%s,\"t_touch\":%s,\"t_touch_interp\":%s,\"speeds\":%s,\"speeds_interp\":%s,"
      "\"v_inf\":%s,\"v_inf_interp\":%s}\n",
      btGetVersion() / 100, btGetVersion() % 100, sizeof(btScalar) == 8 ? "double" : "float", num(o.s).c_str(), n,
      num(o.tend).c_str(), num(o.dt).c_str(), steps, substeps, o.iters, num(o.omega).c_str(), num(o.mu_dd).c_str(),
      num(o.mu_df).c_str(), num(o.restitution).c_str(), num(box.getMargin()).c_str(), num(mass).c_str(),
      num(pitch).c_str(), num(cpu).c_str(), num(wall).c_str(), num(o.tend / cpu).c_str(), ntouch,
      num(1e3 * max_y).c_str(), array(t_touch).c_str(), array(t_interp).c_str(), array(v).c_str(),
      array(vi).c_str(), num(intrinsicSpeed(v, 15)).c_str(), num(intrinsicSpeed(vi, 15)).c_str());
  for (auto& b : bodies) world.removeRigidBody(b.get());
  world.removeRigidBody(&floor);
  return substeps == steps ? 0 : 1;
}
