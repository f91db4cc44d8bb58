// SimConfig: every input of a domino_sim run, with its default, unit and range.
// Defaults are the paper's (Lu, Third & Mueller, Granular Matter 16, 2014, Table 1).
// The same keys are used in config/paper.yaml, on the domino_run command line and
// as ROS parameters; see params.h for the table that names and checks them.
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

enum class MassModel {
  kSuperquadric,  ///< mass and inertia of the superquadric body itself
  kCuboid,        ///< mass and inertia of the cuboid with the same half lengths (paper's blockiness study)
};

enum class IntegratorType {
  kAB3,     ///< third-order Adams-Bashforth for x, v, q and omega (the paper's scheme)
  kVerlet,  ///< velocity Verlet (kick-drift-kick), quaternion by exponential map
  kEuler,   ///< symplectic (semi-implicit) Euler, quaternion by exponential map
};

/// Shape and bulk material of one domino. Body axes: x along the row (thickness),
/// y across the row (width), z up (height).
struct DominoSpec {
  double thickness = 0.0077;  ///< T, full length along body x (m); (0, 1]
  double width = 0.0219;      ///< W, full length along body y (m); (0, 1]
  double height = 0.0432;     ///< H, full length along body z (m); (0, 1]
  /// [m, n, p]: exponents of |x/a|^m + |y/b|^n + |z/c|^p = 1; each in [2, 40]
  std::array<double, 3> squareness{{7.0, 7.0, 7.0}};
  double density = 631.0;  ///< rho (kg/m^3); (0, 1e5]
  MassModel mass_model = MassModel::kSuperquadric;
};

/// Contact law (paper Eqs. 1-2). Stiffnesses are per particle; a pair uses the series
/// value 1/k_ij = 1/k_i + 1/k_j, the floor has the particles' stiffnesses and infinite mass.
struct ContactSpec {
  double kn = 1.0e4;      ///< normal spring stiffness k_n of one particle (N/m); (0, 1e9]
  double kt = 5.0e3;      ///< tangential spring stiffness k_t of one particle (N/m); (0, 1e9]
  double eta_n = 0.194;   ///< normal damping factor eta_n (-); [0, 1)
  double eta_t = 0.194;   ///< tangential damping factor eta_t (-); [0, 1)
  double mu_dd = 0.11;    ///< domino-domino Coulomb friction coefficient (-); [0, 10]
  double mu_df = 0.90;    ///< domino-floor Coulomb friction coefficient (-); [0, 10]
  FrictionModel friction_model = FrictionModel::kSpring;
  /// Eq. (1) clips the normal force at zero (no attraction). false drops the max(0, .),
  /// for checks against the linear damped oscillator only.
  bool no_attraction = true;
};

/// The row of dominoes.
struct SceneSpec {
  int count = 30;               ///< N, number of dominoes; [1, 100000]
  double spacing_ratio = 1.8;   ///< s = lambda / T, face-to-face gap over thickness (-); (0, 10]
  double position_noise = 5e-4; ///< max horizontal placement deviation, uniform in a disc (m); [0, 0.01]
  std::uint64_t seed = 1;       ///< seed of the placement noise; [0, 2^63)
  /// initial angular velocity of domino 1 about its leading bottom edge, toward the row
  /// (rad/s); [0, 200]. 0 leaves domino 1 standing (nothing happens unless pushed).
  double omega0 = 10.0;
};

/// Numerics.
struct SolverSpec {
  double dt = 5e-5;  ///< time step (s); (0, 1e-3]
  IntegratorType integrator = IntegratorType::kAB3;
  double gravity = 9.81;  ///< magnitude of gravity along -z (m/s^2); [0, 100]
  /// candidate pairs are (i, i+1) ... (i, i+pair_window); [1, 8]
  int pair_window = 2;
  /// skip (sleep) bodies that, with every body they touch, have been still for sleep_time
  bool sleep = true;
  double sleep_speed = 2e-3;  ///< speed below which a body counts as still (m/s); (0, 1]
  double sleep_time = 0.05;   ///< stillness needed before a body sleeps (s); (0, 10]
  /// a sleeper wakes when the overlap of a contact with an awake body changes by more than
  /// this (m); (0, 1e-3]. 2e-7 m is 1 mN at the paper's series stiffness.
  double wake_overlap = 2e-7;
  /// numerical blow-up bound: an overlap deeper than this fraction of the smallest
  /// half length stops the run with an error; (0, 1]
  double max_overlap_ratio = 0.5;
  double box_margin = 2e-4;         ///< (m) narrow-phase box margin, at most box_margin_ratio L
  double box_margin_ratio = 0.05;   ///< (-)
  double broadphase_margin = 1e-3;  ///< (m) broad-phase boxes are this much larger
  double still_drift = 2e-6;        ///< (m) jitter in place counts as still
  double still_angle = 1e-4;        ///< (rad)
};

/// Run control for batch runs (domino_run) and recording.
struct RunSpec {
  double t_end = 1.5;       ///< simulated time of a batch run (s); (0, 1000]
  double sample_dt = 1e-3;  ///< interval of the tilt time series (s); 0 = no series; [0, 10]
  int tilt_dense_max_count = 1000;  ///< dense tilt matrix in the JSON up to this count
};

struct SimConfig {
  DominoSpec domino;
  ContactSpec contact;
  SceneSpec scene;
  SolverSpec solver;
  RunSpec run;
};

/// Name of an enum value as used in YAML / key=value ("spring", "ab3", ...).
const char* toString(FrictionModel v);
const char* toString(MassModel v);
const char* toString(IntegratorType v);

/// Restitution of the linear spring-dashpot without the zero clip,
/// e = exp(-pi eta / sqrt(1 - eta^2)) (how the paper relates e_n = 0.54 to eta = 0.194).
double restitutionFromEta(double eta);
/// Inverse of restitutionFromEta: eta = -ln e / sqrt(pi^2 + ln^2 e).
double etaFromRestitution(double e);

}  // namespace core
}  // namespace domino_sim
