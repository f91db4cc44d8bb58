#include <dlfcn.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "domino_sim/core/superquadric.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::rotY;

// Counting interposers of libm's pow, cbrt, exp and log: the core is a shared library, so its
// calls resolve to these definitions of the executable, which forward to libm's.
namespace {
std::atomic<long> g_pow_calls{0}, g_cbrt_calls{0}, g_exp_calls{0}, g_log_calls{0};
template <class F>
F libm(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}
}  // namespace
extern "C" double pow(double x, double y) noexcept {
  static const auto f = libm<double (*)(double, double)>("pow");
  ++g_pow_calls;
  return f(x, y);
}
extern "C" double cbrt(double x) noexcept {
  static const auto f = libm<double (*)(double)>("cbrt");
  ++g_cbrt_calls;
  return f(x);
}
extern "C" double exp(double x) noexcept {
  static const auto f = libm<double (*)(double)>("exp");
  ++g_exp_calls;
  return f(x);
}
extern "C" double log(double x) noexcept {
  static const auto f = libm<double (*)(double)>("log");
  ++g_log_calls;
  return f(x);
}

namespace {

const Vec3 kDominoHalf(0.00385, 0.01095, 0.0216);

// pow()-based reference of the inside-outside function
double fRef(const Vec3& y, const Vec3& a, const Vec3& e) {
  double s = -1.0;
  for (int i = 0; i < 3; ++i) s += std::pow(std::abs(y[i] / a[i]), e[i]);
  return s;
}

// point on the surface along the ray from the centre in direction u (bisection on f)
Vec3 surfaceAlong(const Superquadric& s, const Vec3& u) {
  double lo = 0.0, hi = 1.0;
  while (s.f(hi * u) < 0.0) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (s.f(mid * u) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * u;
}

// volume and second moments by a midpoint grid over the bounding box (independent check)
void gridMoments(const Superquadric& s, int n, double* vol, Vec3* m2) {
  const Vec3 h = s.half();
  const Vec3 d = 2.0 * h / n;
  double v = 0.0;
  Vec3 m = Vec3::Zero();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 y(-h.x() + (i + 0.5) * d.x(), -h.y() + (j + 0.5) * d.y(),
                     -h.z() + (k + 0.5) * d.z());
        if (s.f(y) <= 0.0) {
          v += 1.0;
          m += y.cwiseProduct(y);
        }
      }
  const double cell = d.prod();
  *vol = v * cell;
  *m2 = m * cell;
}

}  // namespace

TEST(Superquadric, InsideOutsideMatchesPowReference) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const Vec3 e : {Vec3(2, 2, 2), Vec3(7, 7, 7), Vec3(20, 20, 20), Vec3(7.3, 7.3, 7.3),
                       Vec3(3, 7, 10), Vec3(2.5, 4, 13.7)}) {
    const Superquadric s(kDominoHalf, e);
    EXPECT_EQ(s.integerExponents(), e == e.array().round().matrix());
    for (int k = 0; k < 200; ++k) {
      const Vec3 y = Vec3(u(rng), u(rng), u(rng)).cwiseProduct(kDominoHalf);
      const double ref = fRef(y, kDominoHalf, e);
      EXPECT_NEAR(s.f(y), ref, 1e-12 * (1.0 + std::abs(ref)));
    }
  }
}

TEST(Superquadric, GradientAndHessianMatchFiniteDifferences) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (const Vec3 e : {Vec3(2, 2, 2), Vec3(7, 7, 7), Vec3(7.3, 7.3, 7.3), Vec3(3, 7, 10)}) {
    const Superquadric s(kDominoHalf, e);
    for (int k = 0; k < 50; ++k) {
      const Vec3 y = Vec3(u(rng), u(rng), u(rng)).cwiseProduct(kDominoHalf);
      const ShapeEval ev = s.eval(y);
      EXPECT_DOUBLE_EQ(ev.f, s.f(y));
      for (int i = 0; i < 3; ++i) {
        const double h = 1e-6 * kDominoHalf[i];
        Vec3 yp = y, ym = y;
        yp[i] += h;
        ym[i] -= h;
        const double g = (s.f(yp) - s.f(ym)) / (2 * h);
        EXPECT_NEAR(ev.grad[i], g, 1e-6 * (1.0 + std::abs(g)));
        const double hd = (s.eval(yp).grad[i] - s.eval(ym).grad[i]) / (2 * h);
        EXPECT_NEAR(ev.hdiag[i], hd, 1e-5 * (1.0 + std::abs(hd)));
      }
    }
  }
}

TEST(Superquadric, SphereSupportAndNormal) {
  const double r = 0.01;
  const Superquadric s(Vec3::Constant(r), Vec3::Constant(2.0));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3 d(n(rng), n(rng), n(rng));
    const Vec3 p = s.support(d);
    EXPECT_LT((p - r * d.normalized()).norm(), 1e-15);
    EXPECT_LT((s.normal(p) - d.normalized()).norm(), 1e-12);
  }
}

TEST(Superquadric, SupportPointIsOnSurfaceAndMaximal) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const Vec3 e : {Vec3(2, 2, 2), Vec3(3, 3, 3), Vec3(7, 7, 7), Vec3(10, 10, 10),
                       Vec3(20, 20, 20), Vec3(7.3, 7.3, 7.3), Vec3(3, 7, 10)}) {
    const Superquadric s(kDominoHalf, e);
    // surface samples to compare against
    std::vector<Vec3> surf;
    for (int k = 0; k < 4000; ++k) surf.push_back(surfaceAlong(s, Vec3(n(rng), n(rng), n(rng))));
    for (int k = 0; k < 50; ++k) {
      const Vec3 d = Vec3(n(rng), n(rng), n(rng)).normalized();
      const Vec3 p = s.support(d);
      EXPECT_NEAR(s.f(p), 0.0, 1e-12) << "exponents " << e.transpose();
      // the normal at the support point is the direction itself
      EXPECT_LT((s.normal(p) - d).norm(), 1e-8) << "exponents " << e.transpose();
      double best = -1e9;
      for (const Vec3& q : surf) best = std::max(best, d.dot(q));
      EXPECT_GE(d.dot(p), best - 1e-15);
    }
  }
}

TEST(Superquadric, EllipsoidVolumeAndInertiaClosedForm) {
  const Vec3 h(0.01, 0.02, 0.03);
  const Superquadric s(h, Vec3::Constant(2.0));
  const double rho = 631.0;
  const double V = 4.0 / 3.0 * M_PI * h.prod();
  EXPECT_NEAR(s.volume(), V, 1e-14 * V);
  const MassProperties mp = superquadricMass(s, rho);
  const double m = rho * V;
  EXPECT_NEAR(mp.mass, m, 1e-14 * m);
  EXPECT_NEAR(mp.inertia.x(), m * (h.y() * h.y() + h.z() * h.z()) / 5.0, 1e-12 * m * 1e-4);
  EXPECT_NEAR(mp.inertia.y(), m * (h.x() * h.x() + h.z() * h.z()) / 5.0, 1e-12 * m * 1e-4);
  EXPECT_NEAR(mp.inertia.z(), m * (h.x() * h.x() + h.y() * h.y()) / 5.0, 1e-12 * m * 1e-4);
}

TEST(Superquadric, MassPropertiesMatchGridQuadrature) {
  for (const Vec3 e : {Vec3(3, 3, 3), Vec3(7, 7, 7), Vec3(3, 7, 10), Vec3(7.3, 7.3, 7.3)}) {
    const Superquadric s(kDominoHalf, e);
    double v;
    Vec3 m2;
    gridMoments(s, 150, &v, &m2);
    EXPECT_NEAR(s.volume(), v, 2e-3 * v) << e.transpose();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.secondMoments()[i], m2[i], 4e-3 * m2[i]) << e.transpose();
  }
}

TEST(Superquadric, MassAndInertiaTendToCuboid) {
  const double rho = 631.0;
  const MassProperties box = cuboidMass(kDominoHalf, rho);
  // the domino cuboid: 4.597 g
  EXPECT_NEAR(box.mass, rho * 0.0077 * 0.0219 * 0.0432, 1e-15);
  double prev_ratio = 0.0;
  for (double e : {2.0, 3.0, 4.0, 7.0, 10.0, 20.0, 40.0}) {
    const MassProperties mp = superquadricMass(Superquadric(kDominoHalf, Vec3::Constant(e)), rho);
    const double ratio = mp.mass / box.mass;
    EXPECT_GT(ratio, prev_ratio) << "mass must grow with blockiness";
    EXPECT_LT(ratio, 1.0);
    prev_ratio = ratio;
    for (int i = 0; i < 3; ++i) EXPECT_LT(mp.inertia[i], box.inertia[i]);
  }
  const MassProperties sharp = superquadricMass(Superquadric(kDominoHalf, Vec3::Constant(40)), rho);
  EXPECT_NEAR(sharp.mass / box.mass, 1.0, 0.03);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sharp.inertia[i] / box.inertia[i], 1.0, 0.06);
}

TEST(Superquadric, CuboidMassModelIgnoresExponents) {
  DominoSpec d;
  d.mass_model = MassModel::kCuboid;
  const MassProperties box = cuboidMass(kDominoHalf, d.density);
  for (double e : {2.0, 7.0, 10.0}) {
    d.squareness = {e, e, e};
    const MassProperties mp = dominoMass(d);
    EXPECT_DOUBLE_EQ(mp.mass, box.mass);
    EXPECT_TRUE(mp.inertia.isApprox(box.inertia, 1e-14));
  }
}

TEST(Superquadric, CriticalTiltFromSupportPointMatchesFormula) {
  // tilt at which the lowest point is directly below the centre, by bisection on the
  // support point, against atan((a/c)^(p/(p-2)))
  for (double p : {3.0, 4.0, 7.0, 10.0, 20.0}) {
    const Superquadric s(kDominoHalf, Vec3::Constant(p));
    auto lowX = [&](double tilt) {
      const Pose pose{Vec3::Zero(), rotY(tilt)};
      return worldSupport(s, pose, -Vec3::UnitZ()).x();
    };
    double lo = 1e-6, hi = 0.5;  // lowest point ahead of the centre (x > 0) below critical
    ASSERT_GT(lowX(lo), 0.0);
    ASSERT_LT(lowX(hi), 0.0);
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (lowX(mid) > 0.0 ? lo : hi) = mid;
    }
    const double formula = criticalTiltEqualExponents(kDominoHalf.x(), kDominoHalf.z(), p);
    EXPECT_NEAR(lo, formula, 1e-9) << "p = " << p;
  }
  EXPECT_NEAR(criticalTiltEqualExponents(kDominoHalf.x(), kDominoHalf.z(), 7) * 180 / M_PI, 5.11, 0.01);
  EXPECT_NEAR(std::atan(kDominoHalf.x() / kDominoHalf.z()) * 180 / M_PI, 10.11, 0.01);
}

TEST(Superquadric, RejectsBadShapes) {
  EXPECT_THROW(Superquadric(Vec3(0.01, 0.01, 0.0), Vec3::Constant(2)), std::invalid_argument);
  EXPECT_THROW(Superquadric(Vec3::Constant(0.01), Vec3(2, 1.9, 2)), std::invalid_argument);
  EXPECT_THROW(Superquadric(Vec3::Constant(0.01), Vec3(2, NAN, 2)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// intRoot: w^(1/k) for integer k without libm

namespace {

double asDouble(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// w^(1/k) in long double (64-bit significand): powl, then two Newton steps in long double,
// good to ~k 2^-64 relative, i.e. ~0.002 ulp of a double at k = 64
long double refRoot(double w, int k) {
  long double y = powl(static_cast<long double>(w), 1.0L / k);
  for (int it = 0; it < 2; ++it) {
    long double p = 1.0L;
    for (int i = 0; i < k - 1; ++i) p *= y;
    y -= (p * y - static_cast<long double>(w)) / (k * p);
  }
  return y;
}

// the error of y against the reference, in ulps of the correctly rounded result
double ulpError(double y, long double ref) {
  const double cr = static_cast<double>(ref);
  const double ulp = std::nextafter(cr, INFINITY) - cr;
  return static_cast<double>((static_cast<long double>(y) - ref) / ulp);
}

// positive finite doubles with uniformly random bits: every binade, subnormals included
double randomPositive(std::mt19937_64& rng) {
  for (;;) {
    const std::uint64_t b = rng() & 0x7FFFFFFFFFFFFFFFull;
    if ((b >> 52) != 0x7FF && b != 0) return asDouble(b);
  }
}

}  // namespace

TEST(IntRoot, FaithfulForEveryKOverEveryBinade) {
  // 20,000 random w per k over all binades (subnormals included) plus 5,000 in [1e-8, 1) (the
  // support points' range): the error is the final rounding plus ~0.01 ulp by design, so
  // every result is within 1 ulp of the correctly rounded one and faithful (< 1 ulp from the
  // exact root); the bound 0.52 ulp leaves room for the reference's own error (~0.002 ulp).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> lg(-8.0, 0.0);
  double worst_all = 0.0;
  for (int k = 1; k <= 64; ++k) {
    double worst = 0.0, worst_w = 0.0;
    long rounded = 0, n = 0;
    for (int i = 0; i < 25000; ++i) {
      const double w = i < 20000 ? randomPositive(rng) : std::pow(10.0, lg(rng)) * (1.0 + 1e-3 * (i % 7));
      const long double ref = refRoot(w, k);
      const double cr = static_cast<double>(ref);
      for (const double y : {intRoot(w, k), detail::intRootTablePath(w, k)}) {
        const double e = std::abs(ulpError(y, ref));
        if (e > worst) worst = e, worst_w = w;
        rounded += y == cr;
        ++n;
        ASSERT_TRUE(y == cr || y == std::nextafter(cr, 0.0) || y == std::nextafter(cr, INFINITY))
            << "k = " << k << ", w = " << w << ": " << y << " is more than 1 ulp from " << cr;
      }
    }
    std::printf("k = %2d: max error %.4f ulp (w = %.17g), correctly rounded %.2f%%\n", k, worst,
                worst_w, 100.0 * rounded / n);
    EXPECT_LT(worst, 0.52) << "k = " << k << ", w = " << worst_w;
    worst_all = std::max(worst_all, worst);
  }
  std::printf("largest error over k = 1..64: %.4f ulp\n", worst_all);
}

TEST(IntRoot, ExactRootsAreExact) {
  for (int k = 1; k <= 64; ++k) {
    // powers of two, every q for which 2^(k q) is a double (subnormals too)
    for (int q = -1074 / k; q * k <= 1023; ++q) {
      const double w = std::ldexp(1.0, q * k), y = std::ldexp(1.0, q);
      ASSERT_EQ(intRoot(w, k), y) << "k = " << k << ", q = " << q;
      ASSERT_EQ(detail::intRootTablePath(w, k), y) << "k = " << k << ", q = " << q;
    }
    // i^k exact in a double (i^k < 2^53), times powers of two
    for (int i = 3; i < 200; i += 2) {
      double w = 1.0;
      bool exact = true;
      for (int n = 0; n < k && exact; ++n) exact = (w *= i) < 0x1p53;
      if (!exact) break;
      for (int q : {-300 / k, 0, 300 / k}) {
        ASSERT_EQ(intRoot(std::ldexp(w, q * k), k), std::ldexp(double(i), q)) << "k = " << k << ", i = " << i;
      }
    }
  }
}

TEST(IntRoot, SpecialValues) {
  const double inf = INFINITY, nan = NAN, tiny = asDouble(1);  // 2^-1074
  for (int k = 1; k <= 64; ++k) {
    for (auto f : {&intRoot, &detail::intRootTablePath}) {
      EXPECT_EQ(f(0.0, k), 0.0);
      EXPECT_TRUE(std::signbit(f(-0.0, k)) && f(-0.0, k) == 0.0) << "k = " << k;
      EXPECT_EQ(f(inf, k), inf);
      EXPECT_TRUE(std::isnan(f(nan, k)));
      for (double neg : {-1.0, -inf, -tiny}) {  // k = 1 is the identity, also for w < 0
        if (k == 1) EXPECT_EQ(f(neg, k), neg);
        else EXPECT_TRUE(std::isnan(f(neg, k))) << "k = " << k << ", w = " << neg;
      }
      // the extremes and the binade edges, against the reference
      for (double w : {tiny, 3 * tiny, DBL_MIN, std::nextafter(DBL_MIN, 0.0), DBL_MAX, 1.0,
                       std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0), 2.0, std::nextafter(2.0, 0.0)}) {
        const long double ref = refRoot(w, k);
        EXPECT_LT(std::abs(ulpError(f(w, k), ref)), 0.52) << "k = " << k << ", w = " << w;
      }
    }
  }
  EXPECT_THROW(intRoot(2.0, 0), std::invalid_argument);
  EXPECT_THROW(intRoot(2.0, 65), std::invalid_argument);
}

TEST(IntRoot, CellAndExponentBoundaries) {
  // both sides of every mantissa cell edge (top 6 bits) and of every residue r of E mod k
  for (int k : {3, 5, 6, 7, 9, 19, 20, 64}) {
    for (int E = -40; E <= 40; ++E)
      for (int j = 0; j <= 64; ++j) {
        const double edge = std::ldexp(1.0 + j / 64.0, E);
        for (double w : {std::nextafter(edge, 0.0), edge, std::nextafter(edge, INFINITY)}) {
          const long double ref = refRoot(w, k);
          ASSERT_LT(std::abs(ulpError(intRoot(w, k), ref)), 0.52) << "k = " << k << ", w = " << w;
        }
      }
  }
}

TEST(IntRoot, IntegerExponentsCallNoPowCbrtExpLog) {
  // support, eval and f of equal integer exponents: no libm call at all (the interposers
  // above count them); a non-integer exponent calls pow, which shows the counting works
  std::mt19937_64 rng(8);
  std::normal_distribution<double> n(0.0, 1.0);
  auto calls = [] { return g_pow_calls + g_cbrt_calls + g_exp_calls + g_log_calls; };
  std::vector<Vec3> dirs;  // drawn first: the normal distribution itself calls log
  for (int k = 0; k < 200; ++k) dirs.emplace_back(n(rng), n(rng), n(rng));
  for (int e = 2; e <= 20; ++e) {
    const Superquadric s(kDominoHalf, Vec3::Constant(e));
    const long before = calls();
    double sink = 0.0;
    for (const Vec3& d : dirs) {
      const Vec3 p = s.support(d);
      sink += s.f(p) + s.eval(0.5 * p).grad.sum() + s.normal(p).x();
    }
    EXPECT_EQ(calls(), before) << "e = " << e << " (" << sink << ")";
  }
  const Superquadric s(kDominoHalf, Vec3::Constant(7.3));
  const long before = g_pow_calls;
  s.support(Vec3(1, 2, 3));
  EXPECT_GT(g_pow_calls, before) << "the pow() counter does not count";
}

TEST(Superquadric, SupportMatchesLongDoubleClosedForm) {
  // the equal-exponent closed form t_i = w_i^(1/(e-1)) / (sum w_j^(e/(e-1)))^(1/e), in long
  // double with powl, against support(): a few ulps (roots, sum, division, scale)
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double e : {2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 13.0, 20.0, 40.0, 64.0, 7.3, 8.5}) {
    const Superquadric s(kDominoHalf, Vec3::Constant(e));
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      Vec3 d(n(rng), n(rng), n(rng));
      if (k % 10 == 0) d[k % 3] = 0.0;  // on a coordinate plane
      long double w[3], sum = 0.0L;
      for (int i = 0; i < 3; ++i) {
        w[i] = std::abs(static_cast<long double>(d[i])) * kDominoHalf[i];
        sum += powl(w[i], e / (e - 1.0L));
      }
      const long double S = powl(sum, 1.0L / e);
      const Vec3 p = s.support(d);
      for (int i = 0; i < 3; ++i) {
        const long double ref = (d[i] < 0 ? -1.0L : 1.0L) * kDominoHalf[i] * powl(w[i], 1.0L / (e - 1.0L)) / S;
        const double err = static_cast<double>(std::abs(p[i] - ref) / (DBL_EPSILON * kDominoHalf[i]));
        worst = std::max(worst, err);
      }
    }
    std::printf("e = %4.1f: support point max error %.2f eps times the half length\n", e, worst);
    EXPECT_LT(worst, 4.0) << "e = " << e;
  }
}
