// SimConfig: every input of a domino_sim run, each field with its meaning and unit.
// Key names, ranges and defaults (the paper's: Lu, Third & Mueller, Granular Matter 16, 2014,
// Table 1) are written once, in the parameter table (params.h, src/core/params.cpp); the
// same keys are used in config/paper.yaml, on the domino_run command line (--list) and as
// ROS parameters.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace domino_sim {
namespace core {

enum class FrictionModel {
  kSpring,   ///< Eq. (2): tangential spring with history, Coulomb-capped ("spring")
  kDynamic,  ///< the paper's "simple dynamic friction": k_t*delta_t term off ("dynamic")
};

/// How the overlap of two superquadrics is measured along the midway normal u (doc/contact.md).
enum class OverlapModel {
  kSupport,  ///< u . (s_A(u) - s_B(-u)) from the closed-form support points ("support")
  kLine,     ///< the distance between the two surfaces along the line through the midway
             ///< point in direction u, as LIGGGHTS does ("line"); reads low on flat faces
  kLeast,    ///< the penetration depth: the least support overlap over directions, descended
             ///< from the midway normal ("least"; doc/contact_fuzz.md; ~4x the step's cost)
};

/// Coulomb cap of the tangential spring (Eq. 2).
enum class TangentialCap {
  kPaper,     ///< |k_t delta_t + damping| <= mu k_n delta_n, the paper's Eq. (2) ("paper")
  kLiggghts,  ///< LIGGGHTS' tangential history: the spring alone is held to mu |F_n| (F_n with
              ///< its damping, clipped at 0); damping only while sticking, none when sliding
  kTotal,     ///< as kPaper (spring plus damping capped) but against mu |F_n| with its damping:
              ///< the half of kLiggghts that changes the limit ("total")
};

/// The normal dashpot at the first evaluation of a new contact (doc/onset.md). The contact
/// began between two steps, tau = min(dt, delta / v_n) before it is first seen (delta the
/// overlap, v_n the approach speed), and the dashpot force 2 eta_n sqrt(m k) v_n that jumps
/// from zero at the onset is weighted for that one evaluation.
enum class OnsetCorrection {
  kNone,      ///< Eq. (1) as it is: the full dashpot from the first step in contact ("none")
  kFraction,  ///< dashpot times tau/dt, the fraction of the last step spent in contact ("fraction")
  kMidpoint,  ///< dashpot times 1/2 + tau/dt: the sum dt * sum_j F(t_j) of every explicit
              ///< scheme then has the dashpot's impulse from the onset on, to first order ("midpoint")
};

enum class MassModel {
  kSuperquadric,  ///< mass and inertia of the superquadric body itself
  kCuboid,        ///< mass and inertia of the cuboid with the same half lengths (paper's blockiness study)
};

enum class IntegratorType {
  kAB3,     ///< third-order Adams-Bashforth for x, v, q and omega (the paper's scheme)
  kVerlet,  ///< velocity Verlet (kick-drift-kick), quaternion by exponential map
  kEuler,   ///< symplectic (semi-implicit) Euler, quaternion by exponential map
};

/// Build a spec with every field zero; SimConfig() then fills in the table's defaults.
struct Unset {};

/// Shape and bulk material of one domino. Body axes: x along the row (thickness),
/// y across the row (width), z up (height).
struct DominoSpec {
  DominoSpec();  ///< the table's defaults (as SimConfig().domino)
  explicit DominoSpec(Unset) {}
  double thickness{};  ///< T, full length along body x (m)
  double width{};      ///< W, full length along body y (m)
  double height{};     ///< H, full length along body z (m)
  /// [m, n, p]: exponents of |x/a|^m + |y/b|^n + |z/c|^p = 1 (-)
  std::array<double, 3> squareness{};
  double density{};  ///< rho (kg/m^3)
  MassModel mass_model{};
};

/// Contact law (paper Eqs. 1-2). Stiffnesses are per particle; a pair uses the series
/// value 1/k_ij = 1/k_i + 1/k_j, the floor has the particles' stiffnesses and infinite mass.
struct ContactSpec {
  ContactSpec();  ///< the table's defaults (as SimConfig().contact)
  explicit ContactSpec(Unset) {}
  double kn{};     ///< normal spring stiffness k_n of one particle (N/m)
  double kt{};     ///< tangential spring stiffness k_t of one particle (N/m)
  double eta_n{};  ///< normal damping factor eta_n (-)
  double eta_t{};  ///< tangential damping factor eta_t (-)
  double mu_dd{};  ///< domino-domino Coulomb friction coefficient (-)
  double mu_df{};  ///< domino-floor Coulomb friction coefficient (-)
  FrictionModel friction_model{};
  OverlapModel overlap_model{};  ///< pair overlap measure (the floor's is exact either way)
  TangentialCap tangential_cap{};
  OnsetCorrection onset_correction{};  ///< the dashpot at a contact's first step (default none)
  /// Eq. (1) clips the normal force at zero (no attraction). false drops the max(0, .),
  /// for checks against the linear damped oscillator only.
  bool no_attraction{};
};

/// The row of dominoes.
struct SceneSpec {
  SceneSpec();  ///< the table's defaults (as SimConfig().scene)
  explicit SceneSpec(Unset) {}
  int count{};               ///< N, number of dominoes
  double spacing_ratio{};    ///< s = lambda / T, face-to-face gap over thickness (-)
  double position_noise{};   ///< max horizontal placement deviation, uniform in a disc (m)
  std::uint64_t seed{};      ///< seed of the placement noise (fits a 32-bit ROS int)
  /// initial angular velocity of domino 1 about its leading bottom edge, toward the row
  /// (rad/s). 0 leaves domino 1 standing (nothing happens unless pushed).
  double omega0{};
  /// a layout file (YAML or CSV, doc/layouts.md) instead of the straight row of count
  /// dominoes; "" = the row
  std::string layout;
};

/// Numerics.
struct SolverSpec {
  SolverSpec();  ///< the table's defaults (as SimConfig().solver)
  explicit SolverSpec(Unset) {}
  double dt{};  ///< time step (s)
  IntegratorType integrator{};
  double gravity{};  ///< magnitude of gravity along -z (m/s^2)
  /// the narrow phase's bounding boxes are grown by min(box_margin, box_margin_ratio x the
  /// smallest half length of the scene's shapes) (m)
  double box_margin{};
  double box_margin_ratio{};  ///< see box_margin (-)
  /// the broad phase's boxes are enlarged by this, so that they need refreshing only after a
  /// body has moved this far (m)
  double broadphase_margin{};
  /// solve the pair contacts of a step together, 8 at a time in SIMD lanes (false: one by
  /// one; the two agree to rounding, not bit for bit)
  bool pair_batch{};
  /// skip (sleep) bodies that, with every body they touch, have been still for sleep_time
  bool sleep{};
  double sleep_speed{};  ///< speed (and spin times radius) below which a body counts as still (m/s)
  double sleep_time{};   ///< stillness needed before a body sleeps (s)
  /// a body within this distance of where its still period began counts as still even if it
  /// jitters faster than sleep_speed (m)
  double still_drift{};
  double still_angle{};  ///< the same for its orientation (rad)
  /// a sleeper wakes when the overlap of a contact with an awake body changes by more than
  /// this (m). 2e-7 m is 1 mN at the paper's series stiffness.
  double wake_overlap{};
  /// numerical blow-up bound: an overlap deeper than this fraction of the smallest
  /// half length stops the run with an error (-)
  double max_overlap_ratio{};
};

/// Run control for batch runs (domino_run) and recording.
struct RunSpec {
  RunSpec();  ///< the table's defaults (as SimConfig().run)
  explicit RunSpec(Unset) {}
  double t_end{};      ///< simulated time of a batch run (s)
  /// t_end=auto: run until the wave has ended (wave end: metrics.h), at most t_end_max
  bool t_end_auto{};
  double t_end_max{};  ///< the cap of t_end=auto (s)
  /// the wave has ended once the last domino is hit, or no new one has been for end_quiet_time
  /// (s), and no body moves faster than end_speed (m/s; speed, or spin times radius)
  double end_quiet_time{};
  double end_speed{};
  double sample_dt{};  ///< interval of the tilt time series (s); 0 = no series
  /// the batch tool's JSON has the dense tilt matrix tilt.deg only up to this many dominoes (-)
  int tilt_dense_max_count{};
};

/// Every input of a run. SimConfig() gives every field the table's default (params.h).
struct SimConfig {
  SimConfig();
  DominoSpec domino{Unset{}};
  ContactSpec contact{Unset{}};
  SceneSpec scene{Unset{}};
  SolverSpec solver{Unset{}};
  RunSpec run{Unset{}};
};

/// Name of an enum value as used in YAML / key=value ("spring", "ab3", ...).
const char* toString(FrictionModel v);
const char* toString(MassModel v);
const char* toString(OverlapModel v);
const char* toString(TangentialCap v);
const char* toString(OnsetCorrection v);
const char* toString(IntegratorType v);

/// Restitution of the linear spring-dashpot without the zero clip,
/// e = exp(-pi eta / sqrt(1 - eta^2)) (how the paper relates e_n = 0.54 to eta = 0.194).
double restitutionFromEta(double eta);
/// Inverse of restitutionFromEta: eta = -ln e / sqrt(pi^2 + ln^2 e).
double etaFromRestitution(double e);

}  // namespace core
}  // namespace domino_sim
