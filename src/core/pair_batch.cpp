// The midway Newton solve of up to 8 pairs at once (pair_batch.h). Each stage is a loop over
// the lanes whose body is scalar code for one lane (no branch on the lane's data: selects),
// which the compiler turns into vector instructions: one copy of the kernel per instruction
// set (baseline x86-64 SSE2, AVX2, AVX-512), chosen at run time, so that the default build
// stays portable (no -march=native). The file is built with -ffp-contract=off: no copy fuses a
// multiply and an add, so all copies and widths give the same bits (test_pair_batch checks it),
// and a trajectory does not depend on the machine's CPU.
//
// The algorithm is newton() of contact.cpp, lane by lane: the Schur-complement Newton step
// with the unrolled Cholesky factor, the step bounds, the backtracking line search and the
// same stopping rules; it multiplies by the reciprocals of the factor's diagonal where newton()
// divides, so the two agree to rounding, not bit for bit. Lanes that have stopped are carried
// along (masked) until all have.
//
// After the solve, finish() computes each lane's geometry (finishPair's normal, support points,
// overlap and contact point) in the same way, and the floor lanes (FloorLanes) floorContact's
// lowest point; both take the support points' roots from intRoot's tables (int_root.h), per
// lane, so those are Superquadric::support's bits.
#include "pair_batch.h"

#include <cmath>

#include "int_root.h"

namespace domino_sim {
namespace core {
namespace detail {

namespace {

constexpr int W = kPairLanes;

#define DS_INLINE __attribute__((always_inline)) inline
#define LANES for (int l = 0; l < V; ++l)  // the V lanes a kernel copy works on

// t^k for 0 <= k < 64 by binary powering in a fixed sequence of six squarings (no pow(), no
// branch on the lane's data: the lanes' loop vectorizes; k is the same in every lane)
DS_INLINE double ipow64(double t, int k) {
  double r = 1.0, b = t;
  for (int bit = 0; bit < 6; ++bit) {
    r = ((k >> bit) & 1) ? r * b : r;
    b *= b;
  }
  return r;
}

// f, scaled gradient and Hessian (upper triangle) of the posed shape (R, P, inv, exponents
// k, e, e (e - 1)) at o + L z, for lane l: written as scalar code, called inside one loop
// over the lanes, so that the whole evaluation is one vectorized loop body (its
// intermediates stay in registers)
DS_INLINE void evalOne(const double (*R)[W], const double (*P)[W], const double (*inv)[W],
                       const int* k, const double* e, const double* e1, const PairLanes& B,
                       int l, double z0, double z1, double z2, double& f, double* g, double* H) {
  const double L = B.L[l];
  const double d0 = B.o[0][l] + L * z0 - P[0][l], d1 = B.o[1][l] + L * z1 - P[1][l],
               d2 = B.o[2][l] + L * z2 - P[2][l];
  double gr[3], hd[3];
  f = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double y = R[i][l] * d0 + R[3 + i][l] * d1 + R[6 + i][l] * d2;
    const double iv = inv[i][l];
    const double t = std::abs(y) * iv;
    const double pm2 = ipow64(t, k[i] - 2);
    const double pm1 = pm2 * t;
    f += pm1 * t;
    gr[i] = (y < 0.0 ? -1.0 : 1.0) * e[i] * pm1 * iv;
    hd[i] = e1[i] * pm2 * iv * iv;
  }
  for (int r = 0; r < 3; ++r)
    g[r] = L * (R[3 * r][l] * gr[0] + R[3 * r + 1][l] * gr[1] + R[3 * r + 2][l] * gr[2]);
  const double LL = L * L;
  static constexpr int kR[6] = {0, 0, 0, 1, 1, 2}, kC[6] = {0, 1, 2, 1, 2, 2};
  for (int m = 0; m < 6; ++m) {
    const int r = kR[m], c = kC[m];
    H[m] = LL * (R[3 * r][l] * hd[0] * R[3 * c][l] + R[3 * r + 1][l] * hd[1] * R[3 * c + 1][l] +
                 R[3 * r + 2][l] * hd[2] * R[3 * c + 2][l]);
  }
}

struct Res {
  double r[4][W];
  double phi[W];
  double fa[W], fb[W], ga[3][W], gb[3][W], Ha[6][W], Hb[6][W];
};

template <int V>
DS_INLINE void residualLanes(const PairLanes& B, const double (*z)[W], const double* mu,
                             Res& out) {
  LANES {
    double fa, fb, ga[3], gb[3], Ha[6], Hb[6];
    const double z0 = z[0][l], z1 = z[1][l], z2 = z[2][l];
    evalOne(B.Ra, B.pa, B.ia, B.ka, B.ea, B.ea1, B, l, z0, z1, z2, fa, ga, Ha);
    evalOne(B.Rb, B.pb, B.ib, B.kb, B.eb, B.eb1, B, l, z0, z1, z2, fb, gb, Hb);
    const double m2 = mu[l] * mu[l];
    const double r0 = ga[0] + m2 * gb[0], r1 = ga[1] + m2 * gb[1], r2 = ga[2] + m2 * gb[2];
    const double r3 = fa - fb;
    out.r[0][l] = r0, out.r[1][l] = r1, out.r[2][l] = r2, out.r[3][l] = r3;
    out.phi[l] = r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3;
    out.fa[l] = fa, out.fb[l] = fb;
    for (int i = 0; i < 3; ++i) out.ga[i][l] = ga[i], out.gb[i][l] = gb[i];
    for (int i = 0; i < 6; ++i) out.Ha[i][l] = Ha[i], out.Hb[i][l] = Hb[i];
  }
}

// finite (not inf, not NaN), in a form the vectorizer takes
DS_INLINE bool finite(double x) { return x - x == 0.0; }

// to[l] = from[l] where take[l] != 0 (a blend of whole residuals), one loop over the lanes
template <int V>
DS_INLINE void blend(const Res& from, Res& to, const double* take) {
  LANES {
    const bool t = take[l] != 0.0;
    for (int i = 0; i < 4; ++i) to.r[i][l] = t ? from.r[i][l] : to.r[i][l];
    to.phi[l] = t ? from.phi[l] : to.phi[l];
    to.fa[l] = t ? from.fa[l] : to.fa[l];
    to.fb[l] = t ? from.fb[l] : to.fb[l];
    for (int i = 0; i < 3; ++i) {
      to.ga[i][l] = t ? from.ga[i][l] : to.ga[i][l];
      to.gb[i][l] = t ? from.gb[i][l] : to.gb[i][l];
    }
    for (int i = 0; i < 6; ++i) {
      to.Ha[i][l] = t ? from.Ha[i][l] : to.Ha[i][l];
      to.Hb[i][l] = t ? from.Hb[i][l] : to.Hb[i][l];
    }
  }
}

// Lane masks are doubles (1 or 0), the width of the data, so that every loop vectorizes.
template <int V>
DS_INLINE void newtonLanes(PairLanes& B, int n, int max_it, double step_tol, double res_tol) {
  Res cur, trial;
  residualLanes<V>(B, B.z, B.mu, cur);
  double act[W], ok[W], iters[W];
  LANES act[l] = l < n ? 1.0 : 0.0, ok[l] = 0.0, iters[l] = 0.0;
  for (int it = 0; it < max_it; ++it) {
    double any = 0.0;
    LANES any += act[l];
    if (any == 0.0) break;
    LANES iters[l] = act[l] != 0.0 ? it + 1 : iters[l];
    // M = H_A + mu^2 H_B, regularized; its Cholesky factor; the Schur complement step p
    // (3 + 1), bounded by alpha. A failure (M not positive definite, a singular
    // complement, a step not finite) stops the lane, not converged.
    double p[4][W], alpha[W], pn[W], fail[W];
    LANES {
      const double mu = B.mu[l], m2 = mu * mu;
      double M00 = cur.Ha[0][l] + m2 * cur.Hb[0][l], M10 = cur.Ha[1][l] + m2 * cur.Hb[1][l],
             M20 = cur.Ha[2][l] + m2 * cur.Hb[2][l], M11 = cur.Ha[3][l] + m2 * cur.Hb[3][l],
             M21 = cur.Ha[4][l] + m2 * cur.Hb[4][l], M22 = cur.Ha[5][l] + m2 * cur.Hb[5][l];
      const double reg = 1e-10 * (1.0 + (M00 + M11 + M22));
      M00 += reg, M11 += reg, M22 += reg;
      // (three divisions, the reciprocals of the diagonal, instead of twelve)
      const bool bad0 = !(M00 > 0.0);
      const double i00 = 1.0 / std::sqrt(bad0 ? 1.0 : M00);
      const double l10 = M10 * i00, l20 = M20 * i00;
      const double d1 = M11 - l10 * l10;
      const bool bad1 = !(d1 > 0.0);
      const double i11 = 1.0 / std::sqrt(bad1 ? 1.0 : d1);
      const double l21 = (M21 - l20 * l10) * i11;
      const double d2 = M22 - l20 * l20 - l21 * l21;
      const bool bad2 = !(d2 > 0.0);
      const double i22 = 1.0 / std::sqrt(bad2 ? 1.0 : d2);
      // L y = r, then L^T x = y, for r = the residual's first three and for b = 2 mu g_B
      const double r0 = cur.r[0][l], r1 = cur.r[1][l], r2 = cur.r[2][l];
      const double ya0 = r0 * i00, ya1 = (r1 - l10 * ya0) * i11,
                   ya2 = (r2 - l20 * ya0 - l21 * ya1) * i22;
      const double u12 = ya2 * i22, u11 = (ya1 - l21 * u12) * i11,
                   u10 = (ya0 - l10 * u11 - l20 * u12) * i00;
      const double b0 = 2.0 * mu * cur.gb[0][l], b1 = 2.0 * mu * cur.gb[1][l],
                   b2 = 2.0 * mu * cur.gb[2][l];
      const double yb0 = b0 * i00, yb1 = (b1 - l10 * yb0) * i11,
                   yb2 = (b2 - l20 * yb0 - l21 * yb1) * i22;
      const double u22 = yb2 * i22, u21 = (yb1 - l21 * u22) * i11,
                   u20 = (yb0 - l10 * u21 - l20 * u22) * i00;
      const double c0 = cur.ga[0][l] - cur.gb[0][l], c1 = cur.ga[1][l] - cur.gb[1][l],
                   c2 = cur.ga[2][l] - cur.gb[2][l];
      const double cu2 = c0 * u20 + c1 * u21 + c2 * u22;
      const bool small = !(std::abs(cu2) > 1e-300);
      const double p3 = (cur.r[3][l] - (c0 * u10 + c1 * u11 + c2 * u12)) / (small ? 1.0 : cu2);
      const double p0 = -(u10 + u20 * p3), p1 = -(u11 + u21 * p3), p2 = -(u12 + u22 * p3);
      p[0][l] = p0, p[1][l] = p1, p[2][l] = p2, p[3][l] = p3;
      const bool bad = bad0 | bad1 | bad2 | small |
                       !(finite(p0) & finite(p1) & finite(p2) & finite(p3));
      fail[l] = bad ? 1.0 : 0.0;
      // keep mu positive and steps bounded (z is in units of the smallest half length)
      const double n3 = std::sqrt(p0 * p0 + p1 * p1 + p2 * p2);
      pn[l] = n3;
      double a = n3 > 2.0 ? 2.0 / n3 : 1.0;
      a = mu + a * p3 < 0.1 * mu ? 0.9 * mu / std::abs(p3) : a;
      alpha[l] = a;
    }
    LANES act[l] = fail[l] != 0.0 ? 0.0 : act[l];
    // backtracking on the squared residual, every searching lane at its own alpha;
    // the trial of the first pass is taken as it is (usually every lane accepts it); a lane
    // that accepts a later, shorter step has it blended into acc
    Res& acc = trial;  // the accepted trials
    Res later;         // a later pass's trial
    double searching[W], accepted[W];
    LANES searching[l] = act[l], accepted[l] = 0.0;
    for (int ls = 0; ls < 30; ++ls) {
      double zt[3][W], mt[W];
      for (int i = 0; i < 3; ++i) LANES zt[i][l] = B.z[i][l] + alpha[l] * p[i][l];
      LANES mt[l] = B.mu[l] + alpha[l] * p[3][l];
      Res& t = ls == 0 ? trial : later;
      residualLanes<V>(B, zt, mt, t);
      double now[W], more = 0.0;
      LANES {
        const bool good = (searching[l] != 0.0) & finite(t.phi[l]) &
                          (t.phi[l] <= (1.0 - 1e-4 * alpha[l]) * cur.phi[l]);
        now[l] = good ? 1.0 : 0.0;
        accepted[l] = good ? 1.0 : accepted[l];
        searching[l] = good ? 0.0 : searching[l];
        alpha[l] = searching[l] != 0.0 ? 0.5 * alpha[l] : alpha[l];
        more += searching[l];
      }
      if (ls > 0) blend<V>(later, acc, now);
      if (more == 0.0) break;
    }
    double take[W];
    LANES {
      const bool a = act[l] != 0.0, got = accepted[l] != 0.0, ag = a & got;
      const double step = alpha[l] * pn[l];
      // no decrease possible: converged only if already at the residual floor
      const double floor_ok = std::sqrt(cur.phi[l]) < res_tol ? 1.0 : 0.0;
      take[l] = ag ? 1.0 : 0.0;
      B.z[0][l] = ag ? B.z[0][l] + alpha[l] * p[0][l] : B.z[0][l];
      B.z[1][l] = ag ? B.z[1][l] + alpha[l] * p[1][l] : B.z[1][l];
      B.z[2][l] = ag ? B.z[2][l] + alpha[l] * p[2][l] : B.z[2][l];
      B.mu[l] = ag ? B.mu[l] + alpha[l] * p[3][l] : B.mu[l];
      const bool conv = ((step < step_tol) & (std::sqrt(acc.phi[l]) < res_tol)) | (acc.phi[l] < 1e-30);
      const double ok_got = conv ? 1.0 : ok[l];
      const double ok_a = got ? ok_got : floor_ok;
      ok[l] = a ? ok_a : ok[l];
      act[l] = ag & !conv ? 1.0 : 0.0;
    }
    blend<V>(acc, cur, take);
  }
  LANES ok[l] = act[l] != 0.0 ? (std::sqrt(cur.phi[l]) < res_tol ? 1.0 : 0.0) : ok[l];
  LANES {
    B.ok[l] = ok[l] != 0.0;
    B.iters[l] = static_cast<int>(iters[l]);
    B.fa[l] = cur.fa[l];
    B.fb[l] = cur.fb[l];
    for (int i = 0; i < 3; ++i) B.ga[i][l] = cur.ga[i][l], B.gb[i][l] = cur.gb[i][l];
    for (int i = 0; i < 6; ++i) B.Ha[i][l] = cur.Ha[i][l], B.Hb[i][l] = cur.Hb[i][l];
  }
}

// The kernel for n lanes at the narrowest width that holds them (1, 2, 4 or 8): a lone pair
// costs one pair's work. A lane's operations are the same at every width, so are its bits.
DS_INLINE void solveWidth(PairLanes& B, int n, int max_it, double st, double rt) {
  if (n <= 1) newtonLanes<1>(B, n, max_it, st, rt);
  else if (n == 2) newtonLanes<2>(B, n, max_it, st, rt);
  else if (n <= 4) newtonLanes<4>(B, n, max_it, st, rt);
  else newtonLanes<8>(B, n, max_it, st, rt);
}

void solveBaseline(PairLanes& B, int n, int max_it, double st, double rt) {
  solveWidth(B, n, max_it, st, rt);
}
#if defined(__x86_64__) && defined(__GNUC__)
#define DS_HAVE_X86_VARIANTS 1
__attribute__((target("avx2"))) void solveAvx2(PairLanes& B, int n, int max_it, double st,
                                               double rt) {
  solveWidth(B, n, max_it, st, rt);
}
__attribute__((target("avx512f"))) void solveAvx512(PairLanes& B, int n, int max_it, double st,
                                                    double rt) {
  solveWidth(B, n, max_it, st, rt);
}
#endif

// ---------------------------------------------------------------------------------------
// finish(): the normal, the overlap, the support points and the contact point of every lane,
// as finishPair (contact.cpp) computes them from a converged solve (before any refinement)

// w^(1/k) for w >= 0 as intRoot gives it (k = 1, sqrt for k = 2, else the table core: the same
// bits); a w that is neither zero nor a positive normal number sets bad. Without a branch (the
// three are computed and one is taken), so that the lanes' loop vectorizes.
DS_INLINE double laneRoot(double w, const IntRootK& R, double& bad) {
  const std::uint64_t b = toBits(w);
  bad = (R.k > 2) & !rootNormal(b) & (w != 0.0) ? 1.0 : bad;
  const double table = rootCore(b & kMantMask, static_cast<std::int64_t>(b >> 52) - 1023, R);
  const double root2 = std::sqrt(w);
  return R.k == 1 ? w : R.k == 2 ? root2 : table;
}

// the world support point s of a posed shape of equal integer exponents (rotation R, centre P,
// half lengths h, roots R1 = (e-1)-th, Re = e-th) in world direction u: Superquadric::support,
// operation for operation, in the body frame
DS_INLINE void supportOne(const double (*R)[W], const double (*P)[W], const double (*h)[W],
                          const IntRootK& R1, const IntRootK& Re, int l, double u0, double u1,
                          double u2, double* s, double& bad) {
  double d[3], t[3], sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    d[i] = R[i][l] * u0 + R[3 + i][l] * u1 + R[6 + i][l] * u2;
    const double w = std::abs(d[i]) * h[i][l];
    const double r = laneRoot(w, R1, bad);
    t[i] = w > 0.0 ? r : 0.0;
    sum += w * t[i];
  }
  const double rs = laneRoot(sum, Re, bad);
  double y[3];
  for (int i = 0; i < 3; ++i) y[i] = (d[i] < 0.0 ? -1.0 : 1.0) * h[i][l] * (t[i] / rs);
  for (int r = 0; r < 3; ++r)
    s[r] = P[r][l] + (R[3 * r][l] * y[0] + R[3 * r + 1][l] * y[1] + R[3 * r + 2][l] * y[2]);
}

// K^2 of the level set's curvature K = P H P / |g| (P = I - n n^T, n = g / |g|), from the
// scaled gradient g and Hessian H (upper triangle), upper triangle out
DS_INLINE void curvatureSquared(const double* g, const double* H, double* K2) {
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const double ig = 1.0 / gn;
  const double n[3] = {g[0] * ig, g[1] * ig, g[2] * ig};
  const double H00 = H[0], H01 = H[1], H02 = H[2], H11 = H[3], H12 = H[4], H22 = H[5];
  const double h[3] = {H00 * n[0] + H01 * n[1] + H02 * n[2], H01 * n[0] + H11 * n[1] + H12 * n[2],
                       H02 * n[0] + H12 * n[1] + H22 * n[2]};
  const double c = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
  // P H P = H - n h^T - h n^T + c n n^T, divided by |g| (written out: no arrays indexed in a
  // loop, which would keep the lanes' loop from vectorizing)
  const double n0 = n[0], n1 = n[1], n2 = n[2], h0 = h[0], h1 = h[1], h2 = h[2];
  const double K00 = (H00 - n0 * h0 - h0 * n0 + c * n0 * n0) * ig;
  const double K01 = (H01 - n0 * h1 - h0 * n1 + c * n0 * n1) * ig;
  const double K02 = (H02 - n0 * h2 - h0 * n2 + c * n0 * n2) * ig;
  const double K11 = (H11 - n1 * h1 - h1 * n1 + c * n1 * n1) * ig;
  const double K12 = (H12 - n1 * h2 - h1 * n2 + c * n1 * n2) * ig;
  const double K22 = (H22 - n2 * h2 - h2 * n2 + c * n2 * n2) * ig;
  // K^2 (K symmetric)
  K2[0] = K00 * K00 + K01 * K01 + K02 * K02;
  K2[1] = K00 * K01 + K01 * K11 + K02 * K12;
  K2[2] = K00 * K02 + K01 * K12 + K02 * K22;
  K2[3] = K01 * K01 + K11 * K11 + K12 * K12;
  K2[4] = K01 * K02 + K11 * K12 + K12 * K22;
  K2[5] = K02 * K02 + K12 * K12 + K22 * K22;
}

template <int V>
DS_INLINE void finishLanes(PairLanes& B) {
  const IntRootK &A1 = *B.ra1, &Ae = *B.ra, &B1 = *B.rb1, &Be = *B.rb;
  // (results into locals first, as in floorLanes; in stages, each one loop over the lanes,
  // small enough for the vectorizer)
  double nrm[3][W], dep[W], sA[3][W], sB[3][W], pt[3][W], good[W], badA[W], badB[W];
  // the midway normal: from A's level set normal to B's
  LANES {
    const double ga0 = B.ga[0][l], ga1 = B.ga[1][l], ga2 = B.ga[2][l];
    const double gb0 = B.gb[0][l], gb1 = B.gb[1][l], gb2 = B.gb[2][l];
    const double ia = 1.0 / std::sqrt(ga0 * ga0 + ga1 * ga1 + ga2 * ga2);
    const double ib = 1.0 / std::sqrt(gb0 * gb0 + gb1 * gb1 + gb2 * gb2);
    const double u0 = ga0 * ia - gb0 * ib, u1 = ga1 * ia - gb1 * ib, u2 = ga2 * ia - gb2 * ib;
    const double iu = 1.0 / std::sqrt(u0 * u0 + u1 * u1 + u2 * u2);
    nrm[0][l] = u0 * iu, nrm[1][l] = u1 * iu, nrm[2][l] = u2 * iu;
  }
  // the overlap along it: s_A(u), s_B(-u)
  LANES {
    double bad = 0.0, s[3];
    supportOne(B.Ra, B.pa, B.ha, A1, Ae, l, nrm[0][l], nrm[1][l], nrm[2][l], s, bad);
    sA[0][l] = s[0], sA[1][l] = s[1], sA[2][l] = s[2], badA[l] = bad;
  }
  LANES {
    double bad = 0.0, s[3];
    supportOne(B.Rb, B.pb, B.hb, B1, Be, l, -nrm[0][l], -nrm[1][l], -nrm[2][l], s, bad);
    sB[0][l] = s[0], sB[1][l] = s[1], sB[2][l] = s[2], badB[l] = bad;
  }
  LANES {
    const double u[3] = {nrm[0][l], nrm[1][l], nrm[2][l]};
    const double sa[3] = {sA[0][l], sA[1][l], sA[2][l]}, sb[3] = {sB[0][l], sB[1][l], sB[2][l]};
    const double ga[3] = {B.ga[0][l], B.ga[1][l], B.ga[2][l]};
    const double gb[3] = {B.gb[0][l], B.gb[1][l], B.gb[2][l]};
    const double depth = u[0] * (sa[0] - sb[0]) + u[1] * (sa[1] - sb[1]) + u[2] * (sa[2] - sb[2]);
    // the contact point (finishPair): argmin sum_X |K_X (p - s_X)|^2 + k0^2 |p - x|^2 in units
    // of L (the factor L^2 of every weight cancels), then onto the plane midway between the
    // support planes
    const double L = B.L[l];
    const double x[3] = {B.o[0][l] + L * B.z[0][l], B.o[1][l] + L * B.z[1][l],
                         B.o[2][l] + L * B.z[2][l]};
    double Wa[6], Wb[6], Ha[6], Hb[6];
    for (int m = 0; m < 6; ++m) Ha[m] = B.Ha[m][l], Hb[m] = B.Hb[m][l];
    curvatureSquared(ga, Ha, Wa);
    curvatureSquared(gb, Hb, Wb);
    constexpr double w0 = 1e-4;  // radius 100 L
    const double M00 = Wa[0] + Wb[0] + w0, M10 = Wa[1] + Wb[1], M20 = Wa[2] + Wb[2],
                 M11 = Wa[3] + Wb[3] + w0, M21 = Wa[4] + Wb[4], M22 = Wa[5] + Wb[5] + w0;
    // right-hand side Wa sa + Wb sb + w0 x
    const double r0 = (Wa[0] * sa[0] + Wa[1] * sa[1] + Wa[2] * sa[2]) +
                      (Wb[0] * sb[0] + Wb[1] * sb[1] + Wb[2] * sb[2]) + w0 * x[0];
    const double r1 = (Wa[1] * sa[0] + Wa[3] * sa[1] + Wa[4] * sa[2]) +
                      (Wb[1] * sb[0] + Wb[3] * sb[1] + Wb[4] * sb[2]) + w0 * x[1];
    const double r2 = (Wa[2] * sa[0] + Wa[4] * sa[1] + Wa[5] * sa[2]) +
                      (Wb[2] * sb[0] + Wb[4] * sb[1] + Wb[5] * sb[2]) + w0 * x[2];
    // Cholesky (unrolled); not positive definite: the midway point
    const bool bad0 = !(M00 > 0.0);
    const double l00 = std::sqrt(bad0 ? 1.0 : M00);
    const double l10 = M10 / l00, l20 = M20 / l00;
    const double d1 = M11 - l10 * l10;
    const bool bad1 = !(d1 > 0.0);
    const double l11 = std::sqrt(bad1 ? 1.0 : d1);
    const double l21 = (M21 - l20 * l10) / l11;
    const double d2 = M22 - l20 * l20 - l21 * l21;
    const bool bad2 = !(d2 > 0.0);
    const double l22 = std::sqrt(bad2 ? 1.0 : d2);
    const double y0 = r0 / l00, y1 = (r1 - l10 * y0) / l11, y2 = (r2 - l20 * y0 - l21 * y1) / l22;
    const double c2 = y2 / l22, c1 = (y1 - l21 * c2) / l11, c0 = (y0 - l10 * c1 - l20 * c2) / l00;
    const bool pd = !(bad0 | bad1 | bad2);
    const double base[3] = {pd ? c0 : x[0], pd ? c1 : x[1], pd ? c2 : x[2]};
    const double plane =
        0.5 * (u[0] * (sa[0] + sb[0]) + u[1] * (sa[1] + sb[1]) + u[2] * (sa[2] + sb[2]));
    const double off = plane - (u[0] * base[0] + u[1] * base[1] + u[2] * base[2]);
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = base[i] + u[i] * off;
    for (int i = 0; i < 3; ++i) pt[i][l] = p[i];
    dep[l] = depth;
    good[l] = (badA[l] == 0.0) & (badB[l] == 0.0) & finite(depth) & finite(p[0]) &
                      finite(p[1]) & finite(p[2]) & finite(u[0]) & finite(u[1]) & finite(u[2])
                  ? 1.0
                  : 0.0;
  }
  LANES {
    for (int i = 0; i < 3; ++i) {
      B.nrm[i][l] = nrm[i][l], B.sa[i][l] = sA[i][l], B.sb[i][l] = sB[i][l], B.pt[i][l] = pt[i][l];
    }
    B.depth[l] = dep[l];
    B.fin[l] = (B.ok[l] != 0) & (good[l] != 0.0) ? 1 : 0;
  }
}

// the lowest point of every lane: the support point in -z (floorContact's direction
// (-R(2, 0), -R(2, 1), -R(2, 2)) comes out of supportOne's R^T u exactly, but for the sign of a
// zero component, which neither |d| nor d < 0 sees)
template <int V>
DS_INLINE void floorLanes(FloorLanes& F) {
  const IntRootK &R1 = *F.r1, &Re = *F.re;
  // (results into locals first: a store into F could alias the tables' gathers for the
  // vectorizer, which would then not vectorize the loop)
  double low[3][W], bads[W];
  LANES {
    double bad = 0.0, s[3];
    supportOne(F.R, F.P, F.h, R1, Re, l, 0.0, 0.0, -1.0, s, bad);
    low[0][l] = s[0], low[1][l] = s[1], low[2][l] = s[2], bads[l] = bad;
  }
  LANES {
    for (int r = 0; r < 3; ++r) F.low[r][l] = low[r][l];
    F.bad[l] = bads[l] != 0.0 ? 1 : 0;
  }
}

DS_INLINE void floorWidth(FloorLanes& F, int n) {
  if (n <= 1) floorLanes<1>(F);
  else if (n == 2) floorLanes<2>(F);
  else if (n <= 4) floorLanes<4>(F);
  else floorLanes<8>(F);
}

void floorBaseline(FloorLanes& F, int n) { floorWidth(F, n); }
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void floorAvx2(FloorLanes& F, int n) { floorWidth(F, n); }
__attribute__((target("avx512f"))) void floorAvx512(FloorLanes& F, int n) { floorWidth(F, n); }
#endif

DS_INLINE void finishWidth(PairLanes& B, int n) {
  if (n <= 1) finishLanes<1>(B);
  else if (n == 2) finishLanes<2>(B);
  else if (n <= 4) finishLanes<4>(B);
  else finishLanes<8>(B);
}

void finishBaseline(PairLanes& B, int n) { finishWidth(B, n); }
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void finishAvx2(PairLanes& B, int n) { finishWidth(B, n); }
__attribute__((target("avx512f"))) void finishAvx512(PairLanes& B, int n) { finishWidth(B, n); }
#endif

PairBatchIsa resolve(PairBatchIsa isa) {
  if (isa != PairBatchIsa::kAuto) return pairBatchIsaSupported(isa) ? isa : PairBatchIsa::kBaseline;
  static const PairBatchIsa best = pairBatchIsaSupported(PairBatchIsa::kAvx512) ? PairBatchIsa::kAvx512
                                   : pairBatchIsaSupported(PairBatchIsa::kAvx2)
                                       ? PairBatchIsa::kAvx2
                                       : PairBatchIsa::kBaseline;
  return best;
}

}  // namespace

void PairLanes::setShapes(const Superquadric& A, const Superquadric& B) {
  for (int i = 0; i < 3; ++i) {
    ea[i] = A.exponents()[i];
    eb[i] = B.exponents()[i];
    ka[i] = static_cast<int>(ea[i]);
    kb[i] = static_cast<int>(eb[i]);
    ea1[i] = ea[i] * (ea[i] - 1.0);
    eb1[i] = eb[i] * (eb[i] - 1.0);
  }
  ra1 = A.supportRootEm1(), ra = A.supportRootE();
  rb1 = B.supportRootEm1(), rb = B.supportRootE();
  finishable = ra1 && ra && rb1 && rb;
}

void PairLanes::setLane(int l, const Superquadric& A, const Pose& a, const Superquadric& B,
                        const Pose& b, const Vec3& origin, double scale, const Vec3& z0,
                        double mu0) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Ra[3 * r + c][l] = a.R(r, c), Rb[3 * r + c][l] = b.R(r, c);
  for (int i = 0; i < 3; ++i) {
    pa[i][l] = a.pos[i];
    pb[i][l] = b.pos[i];
    ia[i][l] = 1.0 / A.half()[i];
    ib[i][l] = 1.0 / B.half()[i];
    ha[i][l] = A.half()[i];
    hb[i][l] = B.half()[i];
    o[i][l] = origin[i];
    z[i][l] = z0[i];
  }
  L[l] = scale;
  mu[l] = mu0;
}

void PairLanes::solve(int n, int max_it, double step_tol, double res_tol, PairBatchIsa isa) {
  // the unused lanes repeat lane 0
  for (int l = n; l < W; ++l) {
    for (int i = 0; i < 9; ++i) Ra[i][l] = Ra[i][0], Rb[i][l] = Rb[i][0];
    for (int i = 0; i < 3; ++i) {
      pa[i][l] = pa[i][0], pb[i][l] = pb[i][0], ia[i][l] = ia[i][0], ib[i][l] = ib[i][0];
      ha[i][l] = ha[i][0], hb[i][l] = hb[i][0];
      o[i][l] = o[i][0], z[i][l] = z[i][0];
    }
    L[l] = L[0], mu[l] = mu[0];
  }
  switch (resolve(isa)) {
#ifdef DS_HAVE_X86_VARIANTS
    case PairBatchIsa::kAvx512: solveAvx512(*this, n, max_it, step_tol, res_tol); return;
    case PairBatchIsa::kAvx2: solveAvx2(*this, n, max_it, step_tol, res_tol); return;
#endif
    default: solveBaseline(*this, n, max_it, step_tol, res_tol); return;
  }
}

void PairLanes::finish(int n, PairBatchIsa isa) {
  if (!finishable) {
    for (int l = 0; l < W; ++l) fin[l] = 0;
    return;
  }
  switch (resolve(isa)) {
#ifdef DS_HAVE_X86_VARIANTS
    case PairBatchIsa::kAvx512: finishAvx512(*this, n); return;
    case PairBatchIsa::kAvx2: finishAvx2(*this, n); return;
#endif
    default: finishBaseline(*this, n); return;
  }
}

void FloorLanes::setShape(const Superquadric& s) {
  r1 = s.supportRootEm1();
  re = s.supportRootE();
  for (int i = 0; i < 3; ++i)
    for (int l = 0; l < W; ++l) h[i][l] = s.half()[i];
}

void FloorLanes::setLane(int l, const Pose& p) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R[3 * r + c][l] = p.R(r, c);
    P[r][l] = p.pos[r];
  }
}

void FloorLanes::run(int n, PairBatchIsa isa) {
  for (int l = n; l < W; ++l) {
    for (int i = 0; i < 9; ++i) R[i][l] = R[i][0];
    for (int i = 0; i < 3; ++i) P[i][l] = P[i][0];
  }
  switch (resolve(isa)) {
#ifdef DS_HAVE_X86_VARIANTS
    case PairBatchIsa::kAvx512: floorAvx512(*this, n); return;
    case PairBatchIsa::kAvx2: floorAvx2(*this, n); return;
#endif
    default: floorBaseline(*this, n); return;
  }
}

bool PairLanes::getLane(int l, Vec3& zl, double& mul, Residual* res, int* iterations) const {
  zl = Vec3(z[0][l], z[1][l], z[2][l]);
  mul = mu[l];
  if (iterations) *iterations = iters[l];
  if (!res) return ok[l] != 0;
  Residual& r = *res;
  r.a.f = fa[l];
  r.b.f = fb[l];
  static constexpr int kR[6] = {0, 0, 0, 1, 1, 2}, kC[6] = {0, 1, 2, 1, 2, 2};
  for (int i = 0; i < 3; ++i) r.a.g[i] = ga[i][l], r.b.g[i] = gb[i][l];
  for (int m = 0; m < 6; ++m) {
    r.a.H(kR[m], kC[m]) = r.a.H(kC[m], kR[m]) = Ha[m][l];
    r.b.H(kR[m], kC[m]) = r.b.H(kC[m], kR[m]) = Hb[m][l];
  }
  for (int i = 0; i < 3; ++i) r.r[i] = ga[i][l] + mul * mul * gb[i][l];
  r.r[3] = fa[l] - fb[l];
  return ok[l] != 0;
}

}  // namespace detail

bool pairBatchIsaSupported(PairBatchIsa isa) {
  switch (isa) {
    case PairBatchIsa::kAuto:
    case PairBatchIsa::kBaseline: return true;
#ifdef DS_HAVE_X86_VARIANTS
    case PairBatchIsa::kAvx2: return __builtin_cpu_supports("avx2");
    case PairBatchIsa::kAvx512: return __builtin_cpu_supports("avx512f");
#endif
    default: return false;
  }
}

const char* pairBatchIsaName(PairBatchIsa isa) {
  switch (detail::resolve(isa)) {
    case PairBatchIsa::kAvx512: return "avx512";
    case PairBatchIsa::kAvx2: return "avx2";
    default: return "baseline";
  }
}

}  // namespace core
}  // namespace domino_sim
