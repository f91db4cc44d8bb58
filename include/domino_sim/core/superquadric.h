// Superquadric shape |x/a|^m + |y/b|^n + |z/c|^p <= 1 in body coordinates:
// inside-outside function, derivatives, support point, volume and inertia in closed form.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "domino_sim/core/config.h"

namespace domino_sim {
namespace core {

using Vec3 = Eigen::Vector3d;

namespace detail {
/// The constants of w^(1/k) for one integer k (tables built once, see intRoot).
struct IntRootK;
/// The constants for k in [1, 64] (static storage, built on first use); throws otherwise.
const IntRootK* intRootK(int k);
/// The table path of intRoot for every k, also k = 2 (for tests and benchmarks).
double intRootTablePath(double w, int k);
}  // namespace detail

/// w^(1/k) for an integer k in [1, 64] without pow(), cbrt(), exp(), log(), frexp() or ldexp():
/// IEEE +, -, *, /, sqrt and bit manipulation only, so the result depends on nothing but the
/// arithmetic (no libm). k = 1: w; k = 2: sqrt(w) (correctly rounded); otherwise w = m 2^E is
/// split as E = k q + r (0 <= r < k) and 2^(r/k) m^(1/k) is the product T of two 26-bit table
/// values (exact) times (1 + G)^(1/k) for a small G known exactly from the tables' k-th-power
/// residuals, by its binomial series (details in superquadric.cpp); then the scale 2^q.
/// Error: the final rounding plus about 0.01 ulp (faithful; measured in test_superquadric,
/// IntRoot.*). The tables of one k (2 kB) are built on its first use (0.1-0.5 ms), in long double.
/// w = +-0 gives w, +inf gives +inf, subnormals are handled exactly, w < 0 and NaN give NaN.
double intRoot(double w, int k);

/// f, gradient and the diagonal of the (diagonal) Hessian at one body-frame point.
struct ShapeEval {
  double f;    ///< sum_i |y_i/a_i|^e_i - 1: < 0 inside, 0 on the surface, > 0 outside
  Vec3 grad;   ///< df/dy (1/m)
  Vec3 hdiag;  ///< d2f/dy_i^2 (1/m^2); off-diagonal terms are zero
};

class Superquadric {
 public:
  Superquadric() : Superquadric(Vec3(0.5, 0.5, 0.5), Vec3(2, 2, 2)) {}
  /// half: half lengths a, b, c (m), each > 0; exponents: m, n, p, each >= 2.
  Superquadric(const Vec3& half, const Vec3& exponents);

  const Vec3& half() const { return half_; }
  const Vec3& exponents() const { return exp_; }
  /// true when all three exponents are integers (the pow()-free fast path is used)
  bool integerExponents() const { return int_exp_[0] && int_exp_[1] && int_exp_[2]; }

  /// Inside-outside function f(y) = sum |y_i/a_i|^e_i - 1.
  double f(const Vec3& y) const;
  /// f, gradient and Hessian diagonal at y.
  ShapeEval eval(const Vec3& y) const;
  /// Outward unit surface normal direction at y (the normalized gradient).
  Vec3 normal(const Vec3& y) const;
  /// Support point: the surface point maximizing d . y, for any nonzero d (closed
  /// form for equal exponents: pow()-free and cbrt()-free for integer ones, see intRoot;
  /// a 1-D monotone root solve otherwise).
  Vec3 support(const Vec3& d) const;
  /// Equal integer exponents e: the constants of the (e-1)-th and e-th roots support() takes
  /// (the batched solves of contact.h use them per lane); nullptr otherwise.
  const detail::IntRootK* supportRootEm1() const { return root_em1_; }
  const detail::IntRootK* supportRootE() const { return root_e_; }
  /// Radius of a sphere about the centre that contains the shape (m).
  double boundingRadius() const { return half_.norm(); }

  /// Volume (m^3): 8abc G(1+1/m)G(1+1/n)G(1+1/p) / G(1+1/m+1/n+1/p).
  double volume() const;
  /// Second moments integral of (x^2, y^2, z^2) dV over the body (m^5).
  Vec3 secondMoments() const;

 private:
  /// |t|^(e-2), |t|^(e-1), |t|^e for t = |y_i|/a_i >= 0 on axis i.
  void powers(int i, double t, double* pm2, double* pm1, double* p) const;

  Vec3 half_;
  Vec3 exp_;
  Vec3 inv_half_;
  std::array<int, 3> int_exp_;  ///< integer exponent, or 0 when not an integer
  bool equal_exp_;
  /// equal integer exponents e: the constants of the (e-1)-th and e-th roots of support()
  const detail::IntRootK* root_em1_ = nullptr;
  const detail::IntRootK* root_e_ = nullptr;
};

/// Mass properties about the centre of mass, in body axes (principal).
struct MassProperties {
  double mass;       ///< kg
  Vec3 inertia;      ///< principal moments I_xx, I_yy, I_zz (kg m^2)
};

/// Mass and inertia of a superquadric body of uniform density.
MassProperties superquadricMass(const Superquadric& s, double density);
/// Mass and inertia of the cuboid 2a x 2b x 2c of the same density.
MassProperties cuboidMass(const Vec3& half, double density);
/// The domino's shape and mass from its spec (mass model applied).
Superquadric dominoShape(const DominoSpec& d);
MassProperties dominoMass(const DominoSpec& d);

/// Critical tilt angle (rad) of a body with equal exponents p resting on a floor:
/// atan((a/c)^(p/(p-2))), a the half thickness, c the half height (0 for p = 2).
double criticalTiltEqualExponents(double a, double c, double p);

}  // namespace core
}  // namespace domino_sim
