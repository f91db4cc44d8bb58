#include "domino_sim/core/superquadric.h"

#include "int_root.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace domino_sim {
namespace core {

namespace {

// t^k for k >= 0 by multiplication (no pow()); the small powers are unrolled.
inline double ipow(double t, int k) {
  switch (k) {
    case 0: return 1.0;
    case 1: return t;
    case 2: return t * t;
    case 3: return t * t * t;
    case 4: { const double t2 = t * t; return t2 * t2; }
    case 5: { const double t2 = t * t; return t2 * t2 * t; }
    case 6: { const double t3 = t * t * t; return t3 * t3; }
    case 8: { const double t2 = t * t, t4 = t2 * t2; return t4 * t4; }
    default: break;
  }
  double r = 1.0;
  while (k > 0) {
    if (k & 1) r *= t;
    t *= t;
    k >>= 1;
  }
  return r;
}

inline double sgn(double v) { return v < 0.0 ? -1.0 : 1.0; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// k-th roots for integer k without libm (see intRoot in the header)
//
// w = m 2^E, m in [1, 2), E = k q + r with 0 <= r < k, so w^(1/k) = 2^q (2^r m)^(1/k). With
// c_j = 1 + (j + 1/2)/64 the centre of the cell of m (its top 6 bits) and m = c_j (1 + g),
// |g| <= 1/129:  (2^r m)^(1/k) = T (1 + G)^(1/k),  T = P_r C_j,
// where P_r ~ 2^(r/k) and C_j ~ c_j^(1/k) are table values rounded to 26 significant bits, so
// that their product T is exact in a double, and (1 + rho) = 2^r / P_r^k, c_j / C_j^k are
// their k-th-power residuals, known to ~1e-18 (|rho| <= k 2^-26), so that x / T^k = 1 + G with
// 1 + G = (1 + g)(1 + rho_r)(1 + rho_j), |G| < 0.0078. (1 + G)^(1/k) - 1 = S(G) = sum_{n=1..7} C(1/k, n) G^n
// with a truncation error < 3e-19 for every k >= 2; G, S and T S carry absolute errors of
// order 1e-18 (they are small numbers), so the single rounding of y = T + T S dominates:
// the error is 0.5 ulp plus about 0.01 ulp (faithful, correctly rounded in most cases).
// The scale 2^q is exact because the result is a normal number for k >= 2.

namespace detail {

namespace {

// v ~ a^(1/k) for a in [1, 2^k), rounded to 26 significant bits, and rho = a / v^k - 1: in
// long double (80-bit x87, deterministic; +, -, *, / only): bisection on [1, 2] then Newton.
RootEntry tableEntry(long double a, int k) {
  auto pw = [k](long double y) {
    long double p = 1.0L;
    for (int i = 0; i < k; ++i) p *= y;
    return p;
  };
  long double lo = 1.0L, hi = 2.0L;
  for (int it = 0; it < 24; ++it) {
    const long double mid = 0.5L * (lo + hi);
    (pw(mid) < a ? lo : hi) = mid;
  }
  long double y = 0.5L * (lo + hi);
  for (int it = 0; it < 4; ++it) {
    const long double p = pw(y);
    y -= (p - a) / (k * p / y);
  }
  // round to 26 significant bits: y in [1, 2), so to a multiple of 2^-25
  const long double v = static_cast<long double>(static_cast<std::int64_t>(y * 0x1p25L + 0.5L)) * 0x1p-25L;
  return {static_cast<double>(v), static_cast<double>(a / pw(v) - 1.0L)};
}

void buildRoot(IntRootK* R, int k) {
  R->k = k;
  R->magic = ((std::uint64_t(1) << 32) + k - 1) / k;
  const long double a = 1.0L / k;
  long double c = 1.0L;
  for (int n = 1; n <= 7; ++n) {
    c *= (a - (n - 1)) / n;
    R->b[n - 1] = static_cast<double>(c);
  }
  for (int j = 0; j < kCells; ++j) R->cell[j] = tableEntry(kCell.c[j], k);
  long double two_r = 1.0L;
  for (int r = 0; r < k; ++r, two_r *= 2.0L) R->p2[r] = tableEntry(two_r, k);
}

// the table of one k is built on first use (thread-safe: a flag checked without the lock)
struct RootTables {
  IntRootK t[kMaxRoot + 1];
  std::atomic<bool> ready[kMaxRoot + 1];
  std::mutex build;
};
RootTables g_root_tables;  // constant-initialized (zeros, constexpr mutex): no init order issue
RootTables& rootTables() { return g_root_tables; }

[[noreturn]] __attribute__((noinline)) void badRoot(int k) {
  throw std::invalid_argument("intRoot: k = " + std::to_string(k) + " is outside [1, 64]");
}

__attribute__((noinline)) void buildRootOnce(int k) {
  RootTables& t = rootTables();
  std::lock_guard<std::mutex> lock(t.build);
  if (!t.ready[k].load(std::memory_order_relaxed)) {
    buildRoot(&t.t[k], k);
    t.ready[k].store(true, std::memory_order_release);
  }
}

// zero, subnormal, infinite, negative or NaN w
double rootSpecial(double w, const IntRootK& R) {
  if (std::isnan(w) || w < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (w == 0.0 || R.k == 1 || std::isinf(w)) return w;
  const std::uint64_t b = toBits(w * 0x1p64);  // subnormal: exact scaling to a normal number
  return rootCore(b & kMantMask, static_cast<int>(b >> 52) - 1023 - 64, R);
}

}  // namespace

inline double intRootFast(double w, const IntRootK& R) {
  const std::uint64_t b = toBits(w);
  if (rootNormal(b))  // positive and normal
    return rootCore(b & kMantMask, static_cast<int>(b >> 52) - 1023, R);
  return rootSpecial(w, R);
}

// k = 1 and the correctly rounded sqrt first. sqrt(sqrt(w)) for k = 4 would be faster (bench_step
// BM_SqrtSqrt against BM_Root/k:4) but is off by up to 0.83 ulp against 0.50 for the table path.
inline double intRootDispatch(double w, const IntRootK& R) {
  switch (R.k) {
    case 1: return w;
    case 2: return std::sqrt(w);
    default: return intRootFast(w, R);
  }
}

const IntRootK* intRootK(int k) {
  if (k < 1 || k > kMaxRoot) badRoot(k);
  RootTables& t = rootTables();
  if (!t.ready[k].load(std::memory_order_acquire)) buildRootOnce(k);
  return &t.t[k];
}

double intRootTablePath(double w, int k) {
  const IntRootK& R = *intRootK(k);
  return k == 1 ? w : intRootFast(w, R);
}

}  // namespace detail

double intRoot(double w, int k) { return detail::intRootDispatch(w, *detail::intRootK(k)); }

namespace {

// w^(1/k): the integer path when R is set, pow() for non-integer exponents
inline double root(double w, const detail::IntRootK* R, double k) {
  return R ? detail::intRootDispatch(w, *R) : std::pow(w, 1.0 / k);
}

}  // namespace

Superquadric::Superquadric(const Vec3& half, const Vec3& exponents)
    : half_(half), exp_(exponents) {
  for (int i = 0; i < 3; ++i) {
    if (!(half_[i] > 0.0) || !std::isfinite(half_[i]))
      throw std::invalid_argument("Superquadric: half lengths must be finite and > 0");
    if (!(exp_[i] >= 2.0) || !std::isfinite(exp_[i]))
      throw std::invalid_argument("Superquadric: exponents must be finite and >= 2");
    inv_half_[i] = 1.0 / half_[i];
    const double r = std::round(exp_[i]);
    int_exp_[i] = (r == exp_[i] && r <= 64.0) ? static_cast<int>(r) : 0;
  }
  equal_exp_ = exp_[0] == exp_[1] && exp_[1] == exp_[2];
  if (equal_exp_ && int_exp_[0]) {
    root_em1_ = detail::intRootK(int_exp_[0] - 1);
    root_e_ = detail::intRootK(int_exp_[0]);
  }
}

void Superquadric::powers(int i, double t, double* pm2, double* pm1, double* p) const {
  const int k = int_exp_[i];
  *pm2 = k ? ipow(t, k - 2) : std::pow(t, exp_[i] - 2.0);
  *pm1 = *pm2 * t;
  *p = *pm1 * t;
}

double Superquadric::f(const Vec3& y) const {
  double s = -1.0;
  for (int i = 0; i < 3; ++i) {
    double pm2, pm1, p;
    powers(i, std::abs(y[i]) * inv_half_[i], &pm2, &pm1, &p);
    s += p;
  }
  return s;
}

ShapeEval Superquadric::eval(const Vec3& y) const {
  ShapeEval e;
  e.f = -1.0;
  for (int i = 0; i < 3; ++i) {
    double pm2, pm1, p;
    powers(i, std::abs(y[i]) * inv_half_[i], &pm2, &pm1, &p);
    e.f += p;
    e.grad[i] = sgn(y[i]) * exp_[i] * pm1 * inv_half_[i];
    e.hdiag[i] = exp_[i] * (exp_[i] - 1.0) * pm2 * inv_half_[i] * inv_half_[i];
  }
  return e;
}

Vec3 Superquadric::normal(const Vec3& y) const { return eval(y).grad.normalized(); }

Vec3 Superquadric::support(const Vec3& d) const {
  // maximize sum w_i t_i with w_i = |d_i| a_i over sum t_i^e_i = 1, t_i >= 0
  Vec3 w(std::abs(d[0]) * half_[0], std::abs(d[1]) * half_[1], std::abs(d[2]) * half_[2]);
  Vec3 t;
  if (equal_exp_) {
    // t_i = w_i^(1/(e-1)) / (sum_j w_j^(e/(e-1)))^(1/e)
    const double e = exp_[0];
    double s = 0.0;
    for (int i = 0; i < 3; ++i) {
      t[i] = w[i] > 0.0 ? root(w[i], root_em1_, e - 1.0) : 0.0;
      s += w[i] * t[i];
    }
    t /= root(s, root_e_, e);
  } else {
    // KKT: t_i = (w_i / (lambda e_i))^(1/(e_i-1)); find s = ln lambda with
    // g(s) = sum_i exp(beta_i (ln(w_i/e_i) - s)) - 1 = 0, beta_i = e_i/(e_i-1).
    // g is convex and decreasing, so Newton from a point with g >= 0 converges monotonically.
    // No closed form in general, even for integer exponents: with L the lcm of the e_i - 1
    // and u = lambda^(-1/L), g = 0 is the polynomial equation sum_i A_i u^(L beta_i) = 1 of
    // degree L max beta_i, e.g. A u^18 + B u^10 = 1 for (2, 10, 10), not solvable in radicals
    // in general; only when it reduces to degree <= 4 (e.g. (2, 4, 4): a cubic in u^2) is
    // there one, and that needs cbrt and sqrt again. So this path keeps log/exp.
    double lw[3], beta[3];
    double s = -1e300;
    for (int i = 0; i < 3; ++i) {
      beta[i] = exp_[i] / (exp_[i] - 1.0);
      lw[i] = w[i] > 0.0 ? std::log(w[i] / exp_[i]) : -1e300;
      s = std::max(s, lw[i]);
    }
    for (int it = 0; it < 60; ++it) {
      double g = -1.0, dg = 0.0;
      for (int i = 0; i < 3; ++i) {
        if (w[i] <= 0.0) continue;
        const double term = std::exp(beta[i] * (lw[i] - s));
        g += term;
        dg -= beta[i] * term;
      }
      const double step = g / dg;
      s -= step;
      if (std::abs(step) < 1e-15 * (1.0 + std::abs(s))) break;
    }
    for (int i = 0; i < 3; ++i)
      t[i] = w[i] > 0.0 ? std::exp((lw[i] - s) / (exp_[i] - 1.0)) : 0.0;
  }
  return Vec3(sgn(d[0]) * half_[0] * t[0], sgn(d[1]) * half_[1] * t[1],
              sgn(d[2]) * half_[2] * t[2]);
}

double Superquadric::volume() const {
  const double m = exp_[0], n = exp_[1], p = exp_[2];
  return 8.0 * half_.prod() * std::tgamma(1.0 + 1.0 / m) * std::tgamma(1.0 + 1.0 / n) *
         std::tgamma(1.0 + 1.0 / p) / std::tgamma(1.0 + 1.0 / m + 1.0 / n + 1.0 / p);
}

Vec3 Superquadric::secondMoments() const {
  // Dirichlet integral over the positive octant of sum t_i^e_i <= 1:
  // int t_1^(k_1-1) t_2^(k_2-1) t_3^(k_3-1) = prod(G(k_i/e_i)/e_i) / G(1 + sum k_i/e_i)
  Vec3 out;
  for (int axis = 0; axis < 3; ++axis) {
    double num = 1.0, sum = 1.0;
    for (int i = 0; i < 3; ++i) {
      const double k = (i == axis) ? 3.0 : 1.0;
      num *= std::tgamma(k / exp_[i]) / exp_[i];
      sum += k / exp_[i];
    }
    out[axis] = 8.0 * half_.prod() * half_[axis] * half_[axis] * num / std::tgamma(sum);
  }
  return out;
}

MassProperties superquadricMass(const Superquadric& s, double density) {
  const Vec3 m2 = density * s.secondMoments();
  return {density * s.volume(), Vec3(m2[1] + m2[2], m2[0] + m2[2], m2[0] + m2[1])};
}

MassProperties cuboidMass(const Vec3& h, double density) {
  const double m = density * 8.0 * h.prod();
  return {m, Vec3(m * (h[1] * h[1] + h[2] * h[2]) / 3.0, m * (h[0] * h[0] + h[2] * h[2]) / 3.0,
                  m * (h[0] * h[0] + h[1] * h[1]) / 3.0)};
}

Superquadric dominoShape(const DominoSpec& d) {
  return Superquadric(Vec3(0.5 * d.thickness, 0.5 * d.width, 0.5 * d.height),
                      Vec3(d.squareness[0], d.squareness[1], d.squareness[2]));
}

MassProperties dominoMass(const DominoSpec& d) {
  const Superquadric s = dominoShape(d);
  return d.mass_model == MassModel::kCuboid ? cuboidMass(s.half(), d.density)
                                            : superquadricMass(s, d.density);
}

double criticalTiltEqualExponents(double a, double c, double p) {
  if (p <= 2.0) return 0.0;
  return std::atan(std::pow(a / c, p / (p - 2.0)));
}

}  // namespace core
}  // namespace domino_sim
