// Contact onset inside the step (issue 7, doc/onset.md): binary collisions whose answer is
// known (closed form) or converged (dt -> small), as a function of the time step and of the
// onset phase, with and without the onset correction (contact.onset_correction).
//
// Every case starts in free flight without gravity, so the motion before the contact is
// exact for every integrator (constant velocity; rotation about a principal axis). The
// exact onset time t0* along the free flight is found by bisection of the contact's overlap,
// and each run starts at the free-flight state T_pre + phase * dt before it: the onset then
// falls at t0 = T_pre + phase * dt, a fraction 1 - phase of a step before the first step
// that sees it (T_pre is a whole number of steps). After the contact ends the bodies fly
// apart freely; their velocities a few steps after the end are the outcome.
//
// Cases
//   floor_flat  a [7 7 7] domino lying flat falls onto the floor at v0: the 1-D oscillator
//               (closed form e = 0.5804 with the clip, eta = 0.194)
//   floor_edge  the domino tilted by 0.4 rad falls onto the floor at v0 and lands on an edge
//               (friction mu_df, tangential spring): it bounces and spins
//   pair_face   two dominoes face to face close at v0 (the 1-D oscillator with m/2)
//   pair_corner a domino tilted by 0.3 rad, spinning about y at w0 and moving at vx, strikes
//               with a corner of its top edge the face of a domino at rest turned by 0.25 rad
//               about z (friction mu_dd)
//   floor_edge_slip, pair_corner_slip  the same without friction (mu = 0): the normal law alone
// Outputs per run: restitution (1-D cases: separation over approach speed), impulses and
// velocities after the contact, and the contact duration (exact onset to the end of the
// overlap, interpolated linearly between steps). The reference of each case is AB3 at
// --ref-dt with no correction (its own convergence is checked at 2 x --ref-dt).
//
// Usage: onset_error [--cases floor_flat,floor_edge,floor_edge_slip,pair_face,pair_corner,pair_corner_slip]
//          [--integrators ab3,verlet,euler] [--corrections none,fraction,midpoint]
//          [--dts 1e-5,2e-5,5e-5,1e-4,2e-4] [--phases 16] [--ref-dt 1e-7] [--json FILE]
//          [key=value ...]   (domino_run's keys, applied to every case after its own settings;
//                             gravity, sleep and the scene's own mu = 0 of the _slip cases
//                             can be overridden this way too)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "domino_sim/core/contact.h"
#include "domino_sim/core/params.h"
#include "domino_sim/core/scene.h"
#include "domino_sim/core/world.h"

using namespace domino_sim::core;

namespace {

constexpr double kPre = 1e-3;  // free flight before the onset (s), a whole number of steps

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string t;
  while (std::getline(ss, t, ','))
    if (!t.empty()) out.push_back(t);
  return out;
}

struct Case {
  std::string name;
  SimConfig cfg;
  Scene scene;    // the state at free-flight time 0 (apart)
  bool pair;      // the contact of bodies 0 and 1 (else body 0 with the floor)
  double v0;      // speed scale of the outputs (m/s)
  double tilt;    // body 0's initial tilt about y (only for the description)
};

// The free-flight state at time s (bodies move at constant v and spin at constant w about a
// principal axis, which is exact).
Scene at(const Scene& sc, double s) {
  Scene out = sc;
  for (BodyInit& b : out.bodies) {
    b.x += s * b.v;
    const double wn = b.w.norm();
    if (wn > 0.0) b.q = Quat(Eigen::AngleAxisd(wn * s, b.w / wn)) * b.q;
  }
  return out;
}

double depthOf(const Case& c, const std::vector<Vec3>& x, const std::vector<Quat>& q, MidwayHistory& h) {
  const Superquadric& s = c.scene.shapes[0].shape;
  if (!c.pair) return floorContact(s, Pose{x[0], q[0].toRotationMatrix()}).depth;
  return pairContact(s, Pose{x[0], q[0].toRotationMatrix()}, s, Pose{x[1], q[1].toRotationMatrix()}, h).depth;
}

double depthAt(const Case& c, double s) {
  const Scene sc = at(c.scene, s);
  std::vector<Vec3> x;
  std::vector<Quat> q;
  for (const BodyInit& b : sc.bodies) x.push_back(b.x), q.push_back(b.q);
  MidwayHistory h;
  return depthOf(c, x, q, h);
}

// the free-flight time of the onset
double onsetTime(const Case& c) {
  double lo = 0.0, hi = 1e-4;
  if (depthAt(c, lo) > 0.0) {
    std::fprintf(stderr, "%s: overlapping at the start\n", c.name.c_str());
    std::exit(1);
  }
  while (depthAt(c, hi) <= 0.0) {
    lo = hi;
    hi += 1e-4;
    if (hi > 0.2) {
      std::fprintf(stderr, "%s: no contact within 0.2 s\n", c.name.c_str());
      std::exit(1);
    }
  }
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double m = 0.5 * (lo + hi);
    (depthAt(c, m) > 0.0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

SimConfig baseConfig() {
  SimConfig cfg;
  cfg.solver.sleep = false;
  cfg.solver.gravity = 0.0;
  return cfg;
}

ShapeDef domino(const SimConfig& cfg) { return {dominoShape(cfg.domino), dominoMass(cfg.domino)}; }

std::vector<Case> makeCases() {
  std::vector<Case> cs;
  const SimConfig cfg = baseConfig();
  const ShapeDef d = domino(cfg);
  const double a = 0.5 * cfg.domino.thickness;
  {
    Case c{"floor_flat", cfg, Scene(), false, 0.5, M_PI / 2};
    c.scene.shapes = {d};
    BodyInit b;
    b.q = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));  // body x (thickness) vertical
    b.x = Vec3(0, 0, a + 5e-4);
    b.v = Vec3(0, 0, -c.v0);
    c.scene.bodies = {b};
    cs.push_back(c);
  }
  for (const bool slip : {false, true}) {
    Case c{slip ? "floor_edge_slip" : "floor_edge", cfg, Scene(), false, 0.5, 0.4};
    if (slip) c.cfg.contact.mu_df = 0.0;
    c.scene.shapes = {d};
    BodyInit b;
    b.q = Quat(Eigen::AngleAxisd(c.tilt, Vec3::UnitY()));
    const double low = worldSupport(d.shape, Pose{Vec3::Zero(), b.q.toRotationMatrix()}, -Vec3::UnitZ()).z();
    b.x = Vec3(0, 0, -low + 5e-4);
    b.v = Vec3(0, 0, -c.v0);
    c.scene.bodies = {b};
    cs.push_back(c);
  }
  {
    Case c{"pair_face", cfg, Scene(), true, 0.5, 0.0};
    c.scene.floor = false;
    c.scene.shapes = {d};
    BodyInit p, q;
    p.x = Vec3(-a - 2.5e-4, 0, 0);
    q.x = Vec3(a + 2.5e-4, 0, 0);
    p.v = Vec3(0.5 * c.v0, 0, 0);
    q.v = Vec3(-0.5 * c.v0, 0, 0);
    c.scene.bodies = {p, q};
    cs.push_back(c);
  }
  for (const bool slip : {false, true}) {
    // the striker's top edge moves at about vx + w0 * height/2 = 0.3 + 10 * 0.02 m/s; the
    // struck domino is turned by 0.25 rad about z so that a corner, not the whole edge, strikes
    // its face (an edge parallel to a face is a line contact whose single contact point is
    // ill-determined along the edge: the outcome then depends on where the solve puts it)
    Case c{slip ? "pair_corner_slip" : "pair_corner", cfg, Scene(), true, 0.5, 0.3};
    if (slip) c.cfg.contact.mu_dd = 0.0;
    c.scene.floor = false;
    c.scene.shapes = {d};
    BodyInit p, q;
    p.q = Quat(Eigen::AngleAxisd(c.tilt, Vec3::UnitY()));
    p.w = Vec3(0, 10.0, 0);
    p.v = Vec3(0.3, 0, 0);
    q.x = Vec3(0.019, 0.0, 0.0);
    q.q = Quat(Eigen::AngleAxisd(0.25, Vec3::UnitZ()));
    c.scene.bodies = {p, q};
    cs.push_back(c);
  }
  return cs;
}

struct Result {
  bool ok = false;
  std::string why;
  std::vector<double> out;  // the outputs, named by outputNames
  double duration = NAN;    // exact onset to the end of the overlap (s)
  double tau = NAN;         // time from the onset to the first step that sees it (s)
  bool recontact = false;
};

std::vector<std::string> outputNames(const Case& c) {
  if (c.name == "floor_flat" || c.name == "pair_face") return {"e"};
  if (c.name == "floor_edge") return {"Jz", "Jx", "wy"};
  if (c.name == "floor_edge_slip") return {"Jz", "wy"};
  return {"JBx", "JBz", "dwA"};  // pair_corner: impulse on the struck body, striker's spin change
}

Result runCase(const Case& c, IntegratorType integ, OnsetCorrection corr, double dt, double phase, double s_star) {
  SimConfig cfg = c.cfg;
  cfg.solver.dt = dt;
  cfg.solver.integrator = integ;
  cfg.contact.onset_correction = corr;
  const double t0 = kPre + phase * dt;
  const Scene sc = at(c.scene, s_star - t0);
  Result r;
  WorldOptions opt;
  opt.check_config = false;  // dt up to 2e-4 s; the check's limit is 2.09e-4 s
  World w(cfg, sc, opt);
  w.setFloorEvents(true);
  MidwayHistory h;
  std::vector<Vec3> x(sc.bodies.size());
  std::vector<Quat> q(sc.bodies.size());
  auto depthNow = [&]() {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = w.state().x[i], q[i] = w.state().q[i];
    return depthOf(c, x, q, h);
  };
  double prev_d = depthNow(), prev_t = 0.0;
  int phase_of_contact = 0, tail = 0;
  const long max_steps = std::lround(0.05 / dt);
  for (long k = 0; k < max_steps; ++k) {
    if (!w.step()) {
      r.why = w.errorMessage();
      return r;
    }
    const double d = depthNow(), t = w.time();
    if (phase_of_contact == 0 && d > 0.0) {
      phase_of_contact = 1;
      r.tau = t - t0;
    } else if (phase_of_contact == 1 && d <= 0.0) {
      phase_of_contact = 2;
      r.duration = prev_t + (t - prev_t) * prev_d / (prev_d - d) - t0;
    } else if (phase_of_contact == 2) {
      if (d > 0.0) r.recontact = true;
      if (++tail >= 5) break;
    }
    prev_d = d;
    prev_t = t;
  }
  if (phase_of_contact != 2) {
    r.why = "the contact did not end";
    return r;
  }
  const SimState& st = w.state();
  const double m = w.mass(0).mass;
  const Vec3 wa = st.q[0].toRotationMatrix() * st.w[0];
  const double R = w.shape(0).boundingRadius();
  if (c.name == "floor_flat") {
    r.out = {st.v[0].z() / c.v0};
  } else if (c.name == "pair_face") {
    r.out = {(st.v[1].x() - st.v[0].x()) / c.v0};
  } else if (c.name == "floor_edge") {
    r.out = {m * (st.v[0].z() + c.v0) / (m * c.v0), st.v[0].x() / c.v0, wa.y() * R / c.v0};
  } else if (c.name == "floor_edge_slip") {
    r.out = {m * (st.v[0].z() + c.v0) / (m * c.v0), wa.y() * R / c.v0};
  } else {
    r.out = {st.v[1].x() / c.v0, st.v[1].z() / c.v0, (wa.y() - c.scene.bodies[0].w.y()) * R / c.v0};
  }
  r.ok = true;
  return r;
}

struct Stats {
  double mean = 0, sd = 0, lo = 0, hi = 0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  s.lo = *std::min_element(v.begin(), v.end());
  s.hi = *std::max_element(v.begin(), v.end());
  for (double x : v) s.mean += x / v.size();
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / (v.size() - 1)) : 0.0;
  return s;
}

// A name as domino_run's keys take it (the parameter table parses and checks it).
SimConfig withKey(const char* key, const std::string& value) {
  SimConfig c;
  const std::string err = setParamText(c, key, value);
  if (!err.empty()) {
    std::fprintf(stderr, "%s\n", err.c_str());
    std::exit(2);
  }
  return c;
}
IntegratorType integratorOf(const std::string& s) { return withKey("integrator", s).solver.integrator; }
OnsetCorrection correctionOf(const std::string& s) {
  return withKey("onset_correction", s).contact.onset_correction;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> case_names = {"floor_flat", "floor_edge", "floor_edge_slip", "pair_face",
                                         "pair_corner", "pair_corner_slip"};
  std::vector<std::string> integs = {"ab3", "verlet", "euler"};
  std::vector<std::string> corrs = {"none", "fraction", "midpoint"};
  std::vector<double> dts = {1e-5, 2e-5, 5e-5, 1e-4, 2e-4};
  int phases = 16;
  double ref_dt = 1e-7;
  std::string json;
  std::vector<std::string> extra;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a[0] != '-' && a.find('=') != std::string::npos) {
      extra.push_back(a);  // key=value for every case (domino_run's keys)
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", a.c_str());
      return 2;
    }
    const char* v = argv[++i];
    if (a == "--cases") case_names = split(v);
    else if (a == "--integrators") integs = split(v);
    else if (a == "--corrections") corrs = split(v);
    else if (a == "--dts") {
      dts.clear();
      for (const auto& s : split(v)) dts.push_back(std::atof(s.c_str()));
    } else if (a == "--phases") phases = std::atoi(v);
    else if (a == "--ref-dt") ref_dt = std::atof(v);
    else if (a == "--json") json = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  FILE* js = json.empty() ? nullptr : std::fopen(json.c_str(), "w");
  if (js) std::fprintf(js, "{\"runs\": [\n");
  bool first_json = true;

  for (Case c : makeCases()) {
    if (std::find(case_names.begin(), case_names.end(), c.name) == case_names.end()) continue;
    const std::string err = applyKeyValues(extra, c.cfg);
    if (!err.empty()) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 2;
    }
    const double s_star = onsetTime(c);
    const std::vector<std::string> names = outputNames(c);
    // reference and its convergence check
    const Result ref = runCase(c, IntegratorType::kAB3, OnsetCorrection::kNone, ref_dt, 0.5, s_star);
    const Result ref2 = runCase(c, IntegratorType::kAB3, OnsetCorrection::kNone, 2 * ref_dt, 0.25, s_star);
    if (!ref.ok || !ref2.ok) {
      std::fprintf(stderr, "%s: reference failed: %s %s\n", c.name.c_str(), ref.why.c_str(), ref2.why.c_str());
      return 1;
    }
    std::printf("\n### %s\n\nreference (AB3, dt = %g s): ", c.name.c_str(), ref_dt);
    for (std::size_t k = 0; k < names.size(); ++k) std::printf("%s = %.6f, ", names[k].c_str(), ref.out[k]);
    std::printf("duration = %.4f ms%s; at 2 x dt: ", 1e3 * ref.duration, ref.recontact ? " (RECONTACT)" : "");
    for (std::size_t k = 0; k < names.size(); ++k)
      std::printf("%s %+.1e, ", names[k].c_str(), ref2.out[k] / ref.out[k] - 1);
    std::printf("duration %+.1e (relative)\n", ref2.duration / ref.duration - 1);
    if (c.name == "floor_flat" || c.name == "pair_face") {
      // the onset's impulse error c v0 (dt/2 - tau) changes the approach speed, so the
      // restitution by 2 eta omega (dt/2 - tau) relative: sd over a uniform phase
      const double m = c.scene.shapes[0].mass.mass, m_eff = c.pair ? 0.5 * m : m;
      const double omega = std::sqrt(0.5 * c.cfg.contact.kn / m_eff);
      std::printf("onset-phase scatter predicted: omega = sqrt(k/m_eff) = %.1f rad/s (m = %.5g kg), "
                  "sd of e over a uniform phase 2 eta omega dt / sqrt 12 = %.3f%% per 1e-5 s\n",
                  omega, m, 100 * 2 * c.cfg.contact.eta_n * omega * 1e-5 / std::sqrt(12.0));
    }
    std::printf("\n");

    std::printf("| integrator | correction | dt (s) |");
    for (const auto& n : names) std::printf(" %s error: mean over phases | sd | min..max |", n.c_str());
    std::printf(" duration error: mean | sd |\n|---|---|---|");
    for (std::size_t k = 0; k < names.size(); ++k) std::printf("---|---|---|");
    std::printf("---|---|\n");
    for (const auto& in : integs)
      for (const auto& co : corrs)
        for (double dt : dts) {
          std::vector<std::vector<double>> err(names.size());
          std::vector<double> derr;
          int failed = 0;
          for (int p = 0; p < phases; ++p) {
            const double ph = (p + 0.5) / phases;
            const Result r = runCase(c, integratorOf(in), correctionOf(co), dt, ph, s_star);
            if (!r.ok) {
              ++failed;
              continue;
            }
            for (std::size_t k = 0; k < names.size(); ++k) err[k].push_back(r.out[k] / ref.out[k] - 1);
            derr.push_back(r.duration / ref.duration - 1);
            if (js) {
              std::fprintf(js, "%s{\"case\": \"%s\", \"integrator\": \"%s\", \"correction\": \"%s\", \"dt\": %g, "
                               "\"phase\": %g, \"tau_over_dt\": %.6f, \"duration_err\": %.6e, \"recontact\": %s",
                           first_json ? "" : ",\n", c.name.c_str(), in.c_str(), co.c_str(), dt, ph, r.tau / dt,
                           derr.back(), r.recontact ? "true" : "false");
              for (std::size_t k = 0; k < names.size(); ++k)
                std::fprintf(js, ", \"%s\": %.9f, \"%s_err\": %.6e", names[k].c_str(), r.out[k], names[k].c_str(),
                             err[k].back());
              std::fprintf(js, "}");
              first_json = false;
            }
          }
          std::printf("| %s | %s | %g |", in.c_str(), co.c_str(), dt);
          if (failed) {
            std::printf(" %d of %d runs failed |\n", failed, phases);
            continue;
          }
          for (std::size_t k = 0; k < names.size(); ++k) {
            const Stats s = stats(err[k]);
            std::printf(" %+.3f%% | %.3f%% | %+.2f..%+.2f%% |", 100 * s.mean, 100 * s.sd, 100 * s.lo, 100 * s.hi);
          }
          const Stats s = stats(derr);
          std::printf(" %+.3f%% | %.3f%% |\n", 100 * s.mean, 100 * s.sd);
          std::fflush(stdout);
        }
  }
  if (js) {
    std::fprintf(js, "\n]}\n");
    std::fclose(js);
  }
  return 0;
}
