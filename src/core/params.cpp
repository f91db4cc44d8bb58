#include "domino_sim/core/params.h"

#include <cmath>
#include <cstdio>

#include "domino_sim/core/superquadric.h"

namespace domino_sim {
namespace core {

const char* toString(FrictionModel v) { return v == FrictionModel::kSpring ? "spring" : "dynamic"; }
const char* toString(TangentialCap v) {
  return v == TangentialCap::kPaper ? "paper" : v == TangentialCap::kLiggghts ? "liggghts" : "total";
}
const char* toString(OverlapModel v) {
  return v == OverlapModel::kSupport ? "support" : v == OverlapModel::kLine ? "line" : "least";
}
const char* toString(OnsetCorrection v) {
  return v == OnsetCorrection::kNone ? "none" : v == OnsetCorrection::kFraction ? "fraction" : "midpoint";
}
const char* toString(MassModel v) { return v == MassModel::kCuboid ? "cuboid" : "superquadric"; }
const char* toString(IntegratorType v) {
  switch (v) {
    case IntegratorType::kAB3: return "ab3";
    case IntegratorType::kVerlet: return "verlet";
    case IntegratorType::kEuler: return "euler";
  }
  return "?";
}

double restitutionFromEta(double eta) {
  return std::exp(-M_PI * eta / std::sqrt(1.0 - eta * eta));
}

double etaFromRestitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

namespace {

using B = ParamBounds;

ParamTable<SimConfig> buildTable() {
  ParamTable<SimConfig> t;
  // scene
  t.group("scene");
  t.integer("count", "-", 1, 100000, 30, "number of dominoes N",
            [](auto& c) -> auto& { return c.scene.count; });
  t.real("spacing_ratio", "-", B::openLo(0.0, 10.0), 1.8,
         "face-to-face gap over thickness, s = lambda / T (paper: 1.0, 1.8, 2.6)",
         [](auto& c) -> auto& { return c.scene.spacing_ratio; });
  {
    ParamInfo p;
    p.key = "squareness";
    p.type = ParamType::kVector;
    p.bounds = B::closed(2.0, 40.0);
    p.sizes = {1, 3};
    p.range = "one value or three (m,n,p), each in " + p.bounds.text();
    p.def = std::vector<double>{7.0, 7.0, 7.0};
    p.doc = "superquadric exponents [m, n, p] of |x/a|^m + |y/b|^n + |z/c|^p = 1 "
            "(x thickness, y width, z height); 2 = ellipsoid, large = cuboid";
    t.add(p,
          [](const SimConfig& c) {
            const auto& s = c.domino.squareness;
            return ParamValue(std::vector<double>{s[0], s[1], s[2]});
          },
          [](SimConfig& c, const ParamValue& v) {
            const auto& l = std::get<std::vector<double>>(v);
            c.domino.squareness = l.size() == 1 ? std::array<double, 3>{{l[0], l[0], l[0]}}
                                                : std::array<double, 3>{{l[0], l[1], l[2]}};
          });
  }
  // seed: a 32-bit ROS int (XmlRpc, dynamic_reconfigure int_t, the Restart service's uint32)
  t.integer("seed", "-", 0, 2147483647, 1, "seed of the random placement deviations",
            [](auto& c) -> auto& { return c.scene.seed; });
  t.real("position_noise", "m", B::closed(0.0, 0.01), 5e-4,
         "largest horizontal placement deviation of each domino (uniform in a disc)",
         [](auto& c) -> auto& { return c.scene.position_noise; });
  t.real("omega0", "rad/s", B::closed(0.0, 200.0), 10.0,
         "initial angular velocity of domino 1 about its leading bottom edge (0: standing)",
         [](auto& c) -> auto& { return c.scene.omega0; });
  t.text("layout", "a YAML or CSV layout file, or empty", "",
         "dominoes laid out by a file (doc/layouts.md: segments, arcs, spirals, forks, sizes, or a "
         "pose list) instead of the straight row of count dominoes; empty = the row",
         [](auto& c) -> auto& { return c.scene.layout; });
  // domino
  t.group("domino");
  t.real("thickness", "m", B::openLo(0.0, 1.0), 0.0077, "domino thickness T (along the row)",
         [](auto& c) -> auto& { return c.domino.thickness; });
  t.real("width", "m", B::openLo(0.0, 1.0), 0.0219, "domino width W (across the row)",
         [](auto& c) -> auto& { return c.domino.width; });
  t.real("height", "m", B::openLo(0.0, 1.0), 0.0432, "domino height H",
         [](auto& c) -> auto& { return c.domino.height; });
  t.real("density", "kg/m^3", B::openLo(0.0, 1e5), 631.0, "particle density rho",
         [](auto& c) -> auto& { return c.domino.density; });
  t.enumeration<MassModel>(
      "mass_model", {{"superquadric", MassModel::kSuperquadric}, {"cuboid", MassModel::kCuboid}},
      MassModel::kSuperquadric,
      "mass and inertia of the superquadric itself, or of the cuboid of the same size",
      [](auto& c) -> auto& { return c.domino.mass_model; });
  // contact law
  t.group("contact");
  t.real("kn", "N/m", B::openLo(0.0, 1e9), 1.0e4,
         "normal spring stiffness k_n of one particle (pairs use k_n/2)",
         [](auto& c) -> auto& { return c.contact.kn; });
  t.real("kt", "N/m", B::openLo(0.0, 1e9), 5.0e3,
         "tangential spring stiffness k_t of one particle (pairs use k_t/2)",
         [](auto& c) -> auto& { return c.contact.kt; });
  t.real("eta_n", "-", B::openHi(0.0, 1.0), 0.194, "normal damping factor eta_n (paper: 0.194, e_n = 0.54)",
         [](auto& c) -> auto& { return c.contact.eta_n; });
  t.real("eta_t", "-", B::openHi(0.0, 1.0), 0.194, "tangential damping factor eta_t",
         [](auto& c) -> auto& { return c.contact.eta_t; });
  {
    ParamInfo p;
    p.key = "restitution";
    p.type = ParamType::kDouble;
    p.bounds = B::openLo(0.0, 1.0);
    p.range = p.bounds.text();
    p.def = restitutionFromEta(std::get<double>(t.find("eta_n")->info.def));
    p.derived = true;
    p.doc = "coefficient of normal restitution; sets eta_n and eta_t to "
            "-ln e / sqrt(pi^2 + ln^2 e) (the undamped-clip relation the paper uses: "
            "0.54 -> 0.19); reading it gives e of eta_n";
    t.add(p, [](const SimConfig& c) { return ParamValue(restitutionFromEta(c.contact.eta_n)); },
          [](SimConfig& c, const ParamValue& v) {
            c.contact.eta_n = c.contact.eta_t = etaFromRestitution(std::get<double>(v));
          });
  }
  t.real("mu_dd", "-", B::closed(0.0, 10.0), 0.11, "domino-domino friction coefficient",
         [](auto& c) -> auto& { return c.contact.mu_dd; });
  t.real("mu_df", "-", B::closed(0.0, 10.0), 0.90, "domino-floor friction coefficient",
         [](auto& c) -> auto& { return c.contact.mu_df; });
  t.enumeration<FrictionModel>(
      "friction_model", {{"spring", FrictionModel::kSpring}, {"dynamic", FrictionModel::kDynamic}},
      FrictionModel::kSpring,
      "tangential force: Eq. (2) spring with history, or the simple dynamic model (no k_t term)",
      [](auto& c) -> auto& { return c.contact.friction_model; });
  t.enumeration<OverlapModel>(
      "overlap_model",
      {{"support", OverlapModel::kSupport}, {"line", OverlapModel::kLine}, {"least", OverlapModel::kLeast}},
      OverlapModel::kSupport,
      "pair overlap: support points along the midway normal (within 0.14% in the paper scene, "
      "not for deep overlaps or unequal shapes), the distance between the surfaces along the line "
      "through the midway point (LIGGGHTS; reads low on flat faces), or least: the penetration depth "
      "descended from the midway normal (within 0.2% everywhere, ~4x the cost; doc/contact_fuzz.md)",
      [](auto& c) -> auto& { return c.contact.overlap_model; });
  t.enumeration<TangentialCap>(
      "tangential_cap",
      {{"paper", TangentialCap::kPaper}, {"liggghts", TangentialCap::kLiggghts}, {"total", TangentialCap::kTotal}},
      TangentialCap::kPaper,
      "Coulomb cap of the tangential spring: Eq. (2), spring plus damping within mu k_n delta_n; "
      "LIGGGHTS' history model, the spring within mu |F_n| and damping only while sticking; or total, "
      "Eq. (2) against mu |F_n| (F_n with its damping)",
      [](auto& c) -> auto& { return c.contact.tangential_cap; });
  t.enumeration<OnsetCorrection>(
      "onset_correction",
      {{"none", OnsetCorrection::kNone}, {"fraction", OnsetCorrection::kFraction},
       {"midpoint", OnsetCorrection::kMidpoint}},
      OnsetCorrection::kNone,
      "normal dashpot at a contact's first step, tau = min(dt, overlap / approach speed) after its "
      "onset: none (Eq. 1 as it is), fraction (times tau/dt) or midpoint (times 1/2 + tau/dt); "
      "an experiment, doc/onset.md",
      [](auto& c) -> auto& { return c.contact.onset_correction; });
  t.boolean("no_attraction", true, "clip the normal force at zero as in Eq. (1) (false only for checks)",
            [](auto& c) -> auto& { return c.contact.no_attraction; });
  // numerics
  t.group("solver");
  t.real("dt", "s", B::openLo(0.0, 1e-3), 5e-5, "time step (paper: 5e-5; at most 1/10 of a collision)",
         [](auto& c) -> auto& { return c.solver.dt; });
  t.enumeration<IntegratorType>(
      "integrator",
      {{"ab3", IntegratorType::kAB3}, {"verlet", IntegratorType::kVerlet}, {"euler", IntegratorType::kEuler}},
      IntegratorType::kAB3,
      "time integration: third-order Adams-Bashforth (paper), velocity Verlet, symplectic Euler",
      [](auto& c) -> auto& { return c.solver.integrator; });
  t.real("gravity", "m/s^2", B::closed(0.0, 100.0), 9.81, "gravitational acceleration along -z",
         [](auto& c) -> auto& { return c.solver.gravity; });
  t.real("box_margin", "m", B::openLo(0.0, 0.01), 2e-4,
         "the narrow phase's bounding boxes grow by min(box_margin, box_margin_ratio x smallest half length)",
         [](auto& c) -> auto& { return c.solver.box_margin; });
  t.real("box_margin_ratio", "-", B::openLo(0.0, 1.0), 0.05,
         "cap of the box margin as a fraction of the smallest half length of the scene's shapes",
         [](auto& c) -> auto& { return c.solver.box_margin_ratio; });
  t.real("broadphase_margin", "m", B::closed(0.0, 0.1), 1e-3,
         "the broad phase's boxes are enlarged by this, refreshed after a body moved this far",
         [](auto& c) -> auto& { return c.solver.broadphase_margin; });
  t.boolean("pair_batch", true,
            "solve the contacts of a step together, up to 8 at a time in SIMD lanes: the pair solves with their geometry, and the floor contacts (false: one by one; pairs agree to rounding, floor contacts bit for bit)",
            [](auto& c) -> auto& { return c.solver.pair_batch; });
  t.boolean("sleep", true, "skip bodies that, with all they touch, have been still for sleep_time",
            [](auto& c) -> auto& { return c.solver.sleep; });
  t.real("sleep_speed", "m/s", B::openLo(0.0, 1.0), 2e-3,
         "a body is still when its speed and its spin times its radius are below this",
         [](auto& c) -> auto& { return c.solver.sleep_speed; });
  t.real("sleep_time", "s", B::openLo(0.0, 10.0), 0.05,
         "stillness (of a body and the bodies it touches) needed before it sleeps",
         [](auto& c) -> auto& { return c.solver.sleep_time; });
  t.real("still_drift", "m", B::openLo(0.0, 1e-3), 2e-6,
         "a body within this of where its still period began is still, even if it jitters faster",
         [](auto& c) -> auto& { return c.solver.still_drift; });
  t.real("still_angle", "rad", B::openLo(0.0, 0.1), 1e-4,
         "the same as still_drift for the body's orientation",
         [](auto& c) -> auto& { return c.solver.still_angle; });
  t.real("wake_overlap", "m", B::openLo(0.0, 1e-3), 2e-7,
         "a sleeper wakes when a contact with an awake body changes its overlap by more",
         [](auto& c) -> auto& { return c.solver.wake_overlap; });
  t.real("max_overlap_ratio", "-", B::openLo(0.0, 1.0), 0.5,
         "blow-up bound: a pair overlap over this times the smaller body's smallest half length, or a floor overlap over this times the body's smallest full length, stops the run",
         [](auto& c) -> auto& { return c.solver.max_overlap_ratio; });
  t.retire("pair_window",
           "pair_window is no longer needed: the broad phase finds every pair of dominoes whose "
           "bounding boxes overlap; ignored");
  // run control
  t.group("run");
  t.realOrWord(
      "t_end", "s", B::openLo(0.0, 1e6), 1.5, "auto",
      "simulated time of a batch run; auto: until the wave has ended (at most t_end_max)",
      [](const SimConfig& c) { return c.run.t_end_auto ? ParamValue(std::string("auto")) : ParamValue(c.run.t_end); },
      [](SimConfig& c, const ParamValue& v) {
        c.run.t_end_auto = std::holds_alternative<std::string>(v);
        if (!c.run.t_end_auto) c.run.t_end = std::get<double>(v);
      });
  t.real("t_end_max", "s", B::openLo(0.0, 1e6), 1e4, "the longest run of t_end=auto",
         [](auto& c) -> auto& { return c.run.t_end_max; });
  t.real("end_quiet_time", "s", B::openLo(0.0, 1000.0), 0.5,
         "the wave has ended once the last domino is hit, or no new one has been for this long, "
         "and nothing moves faster than end_speed",
         [](auto& c) -> auto& { return c.run.end_quiet_time; });
  t.real("end_speed", "m/s", B::openLo(0.0, 10.0), 0.01,
         "the wave has not ended while a body moves faster than this (speed, or spin times radius)",
         [](auto& c) -> auto& { return c.run.end_speed; });
  t.real("sample_dt", "s", B::closed(0.0, 10.0), 1e-3,
         "interval of the recorded tilt time series (0: none)",
         [](auto& c) -> auto& { return c.run.sample_dt; });
  t.integer("tilt_dense_max_count", "-", 0, 100000, 1000,
            "the batch JSON has the dense tilt matrix tilt.deg only up to this many dominoes",
            [](auto& c) -> auto& { return c.run.tilt_dense_max_count; });
  return t;
}

}  // namespace

const ParamTable<SimConfig>& simParamTable() {
  static const ParamTable<SimConfig> table = buildTable();
  return table;
}

const std::vector<ParamInfo>& paramTable() { return simParamTable().infos(); }

SimConfig::SimConfig() { simParamTable().applyDefaults(*this); }
DominoSpec::DominoSpec() : DominoSpec(SimConfig().domino) {}
ContactSpec::ContactSpec() : ContactSpec(SimConfig().contact) {}
SceneSpec::SceneSpec() : SceneSpec(SimConfig().scene) {}
SolverSpec::SolverSpec() : SolverSpec(SimConfig().solver) {}
RunSpec::RunSpec() : RunSpec(SimConfig().run) {}

std::string setParam(SimConfig& cfg, const std::string& key, const ParamValue& value,
                     std::vector<std::string>* warnings) {
  return simParamTable().set(cfg, key, value, warnings);
}

std::string setParamText(SimConfig& cfg, const std::string& key, const std::string& text,
                         std::vector<std::string>* warnings) {
  ParamText t;
  t.scalar = text;
  return simParamTable().setText(cfg, key, t, warnings);
}

std::optional<ParamValue> getParam(const SimConfig& cfg, const std::string& key) {
  return simParamTable().get(cfg, key);
}

std::string getParamText(const SimConfig& cfg, const std::string& key) {
  const auto v = getParam(cfg, key);
  return v ? formatValue(*v) : std::string();
}

std::string validateConfig(const SimConfig& cfg) {
  // every field against its own range (the struct may have been filled in code)
  const std::string err = simParamTable().validate(cfg);
  if (!err.empty()) return err;
  const auto num = formatNumber;
  // placement: the deviations must never make neighbours start overlapping
  const double gap = cfg.scene.spacing_ratio * cfg.domino.thickness;
  if (cfg.scene.count > 1 && gap <= 2.0 * cfg.scene.position_noise)
    return "spacing_ratio: " + num(cfg.scene.spacing_ratio) + " gives a gap of " + num(gap) +
           " m, not more than twice position_noise (" + num(cfg.scene.position_noise) +
           " m); allowed spacing_ratio > " + num(2.0 * cfg.scene.position_noise / cfg.domino.thickness) +
           " (or a smaller position_noise)";
  // time step: at least ~10 steps per binary collision of two dominoes
  const double tc = collisionTime(cfg);
  // (bench/stability_map, BENCHMARKS.md: over k_n = 1e3-1e6 N/m, AB3 goes unstable from
  // 0.126-0.158 t_c, Verlet from 0.158-0.2 t_c, Euler from 0.25 t_c; this limit keeps a safety
  // factor of at least 1.26)
  auto sig3 = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return std::string(buf);
  };
  if (cfg.solver.dt > tc / 10.0)
    return "dt: " + num(cfg.solver.dt) + " s is too coarse for the contact law: with kn = " +
           num(cfg.contact.kn) + " N/m a domino-domino collision lasts " + sig3(tc) +
           " s; allowed (0, " + sig3(tc / 10.0) +
           "] s (10 steps per collision; runs go unstable from about t_c/8), or a smaller kn";
  return "";
}

double collisionTime(const SimConfig& cfg) {
  const double m = dominoMass(cfg.domino).mass;
  const double k = 0.5 * cfg.contact.kn;
  const double eta = cfg.contact.eta_n;
  return M_PI / std::sqrt(k / (0.5 * m) * (1.0 - eta * eta));
}

std::string loadYamlString(const std::string& text, SimConfig& cfg, std::vector<std::string>* warnings) {
  return simParamTable().loadYaml(text, false, cfg, warnings);
}

std::string loadYamlFile(const std::string& path, SimConfig& cfg, std::vector<std::string>* warnings) {
  return simParamTable().loadYaml(path, true, cfg, warnings);
}

std::string applyKeyValues(const std::vector<std::string>& args, SimConfig& cfg,
                           std::vector<std::string>* warnings) {
  SimConfig c = cfg;
  for (const std::string& a : args) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) return "argument '" + a + "' is not key=value";
    const std::string err = setParamText(c, a.substr(0, eq), a.substr(eq + 1), warnings);
    if (!err.empty()) return err;
  }
  cfg = c;
  return "";
}

}  // namespace core
}  // namespace domino_sim
