#include "domino_sim/core/contact.h"

#include "pair_batch.h"

#include <algorithm>
#include <cmath>

namespace domino_sim {
namespace core {

using detail::Residual;
using detail::ScaledEval;

namespace {

using Vec4 = Eigen::Vector4d;

inline ScaledEval evalScaled(const Superquadric& s, const Pose& p, const Vec3& o, double L,
                             const Vec3& z) {
  const Vec3 y = p.R.transpose() * (o + L * z - p.pos);
  const ShapeEval e = s.eval(y);
  ScaledEval out;
  out.f = e.f;
  out.g = L * (p.R * e.grad);
  out.H = (L * L) * (p.R * e.hdiag.asDiagonal() * p.R.transpose());
  return out;
}

// Cholesky factor of a symmetric positive definite 3x3 matrix, unrolled.
struct Chol3 {
  double l00, l10, l11, l20, l21, l22;
  bool factor(const Mat3& M) {
    if (!(M(0, 0) > 0.0)) return false;
    l00 = std::sqrt(M(0, 0));
    l10 = M(1, 0) / l00;
    l20 = M(2, 0) / l00;
    const double d1 = M(1, 1) - l10 * l10;
    if (!(d1 > 0.0)) return false;
    l11 = std::sqrt(d1);
    l21 = (M(2, 1) - l20 * l10) / l11;
    const double d2 = M(2, 2) - l20 * l20 - l21 * l21;
    if (!(d2 > 0.0)) return false;
    l22 = std::sqrt(d2);
    return true;
  }
  Vec3 solve(const Vec3& r) const {
    // L y = r, then L^T x = y
    const double y0 = r[0] / l00;
    const double y1 = (r[1] - l10 * y0) / l11;
    const double y2 = (r[2] - l20 * y0 - l21 * y1) / l22;
    const double x2 = y2 / l22;
    const double x1 = (y1 - l21 * x2) / l11;
    const double x0 = (y0 - l10 * x1 - l20 * x2) / l00;
    return Vec3(x0, x1, x2);
  }
};

inline Residual residual(const Superquadric& A, const Pose& pa, const Superquadric& B,
                         const Pose& pb, const Vec3& o, double L, const Vec3& z, double mu) {
  Residual res;
  res.a = evalScaled(A, pa, o, L, z);
  res.b = evalScaled(B, pb, o, L, z);
  res.r.head<3>() = res.a.g + mu * mu * res.b.g;
  res.r[3] = res.a.f - res.b.f;
  return res;
}

// Damped Newton on the midway system from (z, mu). Returns true when converged.
// *at (when given) receives the residual at the final (z, mu), bit for bit what residual()
// gives there (the accepted trial point is z + alpha p, computed as z is updated).
bool newton(const Superquadric& A, const Pose& pa, const Superquadric& B, const Pose& pb,
            const Vec3& o, double L, Vec3& z, double& mu, int max_it, double step_tol,
            double res_tol, int* iters, Residual* at = nullptr) {
  Residual cur = residual(A, pa, B, pb, o, L, z, mu);
  struct Keep {
    Residual* out;
    const Residual& cur;
    ~Keep() {
      if (out) *out = cur;
    }
  } keep{at, cur};
  double phi = cur.r.squaredNorm();
  for (int it = 0; it < max_it; ++it) {
    if (iters) *iters = it + 1;
    // Newton step of the bordered system [M b; c^T 0] p = -r by its Schur complement,
    // M = H_A + mu^2 H_B (positive semi-definite), b = 2 mu g_B, c = g_A - g_B. M is
    // regularized a little: two flat faces leave it singular along the faces, where the
    // residual is flat too. Then c^T M^-1 b = -2 mu (1 + mu^2) g_B^T M^-1 g_B != 0 at and
    // near the solution.
    Mat3 M = cur.a.H + mu * mu * cur.b.H;
    M.diagonal().array() += 1e-10 * (1.0 + M.trace());
    Chol3 llt;
    if (!llt.factor(M)) return false;
    const Vec3 b = 2.0 * mu * cur.b.g;
    const Vec3 c = cur.a.g - cur.b.g;
    const Vec3 u1 = llt.solve(cur.r.head<3>());
    const Vec3 u2 = llt.solve(b);
    const double cu2 = c.dot(u2);
    if (!(std::abs(cu2) > 1e-300)) return false;
    Vec4 p;
    p[3] = (cur.r[3] - c.dot(u1)) / cu2;
    p.head<3>() = -(u1 + u2 * p[3]);
    if (!p.allFinite()) return false;
    // keep mu positive and steps bounded (z is in units of the smallest half length)
    double alpha = 1.0;
    const double pn = p.head<3>().norm();
    if (pn > 2.0) alpha = 2.0 / pn;
    if (mu + alpha * p[3] < 0.1 * mu) alpha = 0.9 * mu / std::abs(p[3]);
    // backtracking on the squared residual
    Residual trial;
    double phi_t = 0.0;
    bool accepted = false;
    for (int ls = 0; ls < 30; ++ls) {
      trial = residual(A, pa, B, pb, o, L, z + alpha * p.head<3>(), mu + alpha * p[3]);
      phi_t = trial.r.squaredNorm();
      if (std::isfinite(phi_t) && phi_t <= (1.0 - 1e-4 * alpha) * phi) {
        accepted = true;
        break;
      }
      alpha *= 0.5;
    }
    const double step = alpha * pn;
    if (!accepted) {
      // no decrease possible: converged only if already at the residual floor
      return std::sqrt(phi) < res_tol;
    }
    z += alpha * p.head<3>();
    mu += alpha * p[3];
    cur = trial;
    phi = phi_t;
    if ((step < step_tol && std::sqrt(phi) < res_tol) || phi < 1e-30) return true;
  }
  return std::sqrt(phi) < res_tol;
}

// Curvature tensor of the level set through a point, P H P / |g| with P = I - n n^T, from
// the scaled gradient g and Hessian H there (in units of 1/L).
inline Mat3 levelCurvature(const ScaledEval& e) {
  const double gn = e.g.norm();
  const Vec3 n = e.g / gn;
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  return P * e.H * P / gn;
}

// Penetration depth from a starting normal: a local minimum of the overlap along u,
//   D(u) = u . (s_A(u) - s_B(-u)) = h_A(u) + h_B(-u)   over unit u,
// whose minimum is the penetration depth (the minimum translation) and, for separated
// bodies, minus the distance. D's gradient on the sphere is the tangential part of
// s_A(u) - s_B(-u), so a quasi-Newton (BFGS) descent in the tangent plane with an Armijo
// backtracking line search needs no more than the support points. The midway normal starts
// it close to the minimum (exactly on it for spheres); the descent only ever lowers D, so
// the depth stays an upper bound of the true one and moves towards it.
// u, D, sa, sb: in the start, out the improved normal, overlap and support points.
// L scales the first step (radians = |gradient| / L). Returns the iterations taken.
int descendOverlap(const Superquadric& A, const Pose& pa, const Superquadric& B,
                   const Pose& pb, double L, int max_it, Vec3& u, double& D, Vec3& sa,
                   Vec3& sb) {
  auto tangent = [](const Vec3& v, const Vec3& n) { return Vec3(v - n.dot(v) * n); };
  Vec3 g = tangent(sa - sb, u);
  Mat3 Hi = Mat3::Identity() / L;  // inverse Hessian estimate (rad^2 / m)
  bool scaled = false;
  int it = 0;
  for (; it < max_it; ++it) {
    Vec3 p = tangent(-(Hi * g), u);
    double slope = g.dot(p);
    if (!(slope < 0.0)) {  // not a descent direction: restart from steepest descent
      Hi = Mat3::Identity() / L;
      scaled = false;
      p = -g / L;
      slope = g.dot(p);
      if (!(slope < 0.0)) break;  // zero gradient: at a minimum
    }
    const double pn = p.norm();
    if (pn > 0.25) p *= 0.25 / pn, slope *= 0.25 / pn;
    double alpha = 1.0, Dt = D;
    Vec3 ut, at, bt;
    bool accepted = false;
    for (int ls = 0; ls < 30; ++ls) {
      ut = (u + alpha * p).normalized();
      Dt = overlapAlong(A, pa, B, pb, ut, &at, &bt);
      if (Dt <= D + 1e-4 * alpha * slope) {
        accepted = true;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted || !(Dt < D)) break;
    const Vec3 gt = tangent(at - bt, ut);
    const Vec3 sv = tangent(ut - u, ut), yv = gt - tangent(g, ut);
    const double sy = sv.dot(yv);
    const double moved = (ut - u).norm();
    const double gain = D - Dt;
    u = ut, D = Dt, sa = at, sb = bt, g = gt;
    const Mat3 P = Mat3::Identity() - u * u.transpose();
    if (sy > 1e-300) {
      if (!scaled) {  // first curvature pair: Hi = (s.y / y.y) on the tangent plane
        Hi = (sy / yv.squaredNorm()) * P;
        scaled = true;
      }
      const double rho = 1.0 / sy;
      const Mat3 V = Mat3::Identity() - rho * yv * sv.transpose();
      Hi = V.transpose() * Hi * V + rho * sv * sv.transpose();
    }
    Hi = P * Hi * P;
    // converged: the direction moves by less than 1e-13 rad, or D drops by less than 1e-10
    // of itself in a step (the 1% bound of the depth needs far less; the midway normal
    // is kept unless the gain is 0.2%)
    if (moved < 1e-13 || gain <= 1e-10 * std::abs(D)) {
      ++it;
      break;
    }
  }
  return it;
}

// descendOverlap in an order of the two bodies that does not depend on which one is A
// (the one with the lexicographically smaller centre goes first; D_BA(u) = D_AB(-u)), so
// that (A, B) and (B, A) take the same steps and agree to the last bits of their start.
int descendOverlapSymmetric(const Superquadric& A, const Pose& pa, const Superquadric& B,
                            const Pose& pb, double L, int max_it, Vec3& u, double& D,
                            Vec3& sa, Vec3& sb) {
  const bool swap = std::lexicographical_compare(pb.pos.data(), pb.pos.data() + 3,
                                                 pa.pos.data(), pa.pos.data() + 3);
  if (!swap) return descendOverlap(A, pa, B, pb, L, max_it, u, D, sa, sb);
  Vec3 v = -u;
  const int it = descendOverlap(B, pb, A, pa, L, max_it, v, D, sb, sa);
  u = -v;
  return it;
}

}  // namespace

Vec3 worldSupport(const Superquadric& s, const Pose& p, const Vec3& d) {
  return p.pos + p.R * s.support(p.R.transpose() * d);
}

double overlapAlong(const Superquadric& A, const Pose& pa, const Superquadric& B,
                    const Pose& pb, const Vec3& u, Vec3* sa, Vec3* sb) {
  const Vec3 a = worldSupport(A, pa, u);
  const Vec3 b = worldSupport(B, pb, -u);
  if (sa) *sa = a;
  if (sb) *sb = b;
  return u.dot(a - b);
}

double surfaceAlongRay(const Superquadric& s, const Pose& p, const Vec3& x, const Vec3& d) {
  // g(t) = f(y0 + t e) in body coordinates: convex in t, g(0) < 0 when x is inside; the root
  // is bracketed by [0, 2 |half|] (outside the bounding sphere). Newton from the far end
  // (convexity: it approaches the root monotonically from above), bisection as a guard.
  const Vec3 y0 = p.R.transpose() * (x - p.pos);
  const Vec3 e = p.R.transpose() * d;
  double lo = 0.0, hi = 2.0 * s.half().norm() + y0.norm();
  if (s.f(y0) >= 0.0) return 0.0;  // x outside this body: no overlap along the ray
  double t = hi;
  for (int k = 0; k < 100; ++k) {
    const ShapeEval ev = s.eval(y0 + t * e);
    if (ev.f > 0.0) hi = t; else lo = t;
    if (std::abs(ev.f) < 1e-15 || hi - lo < 1e-15 * (1.0 + hi)) break;
    const double g = ev.grad.dot(e);
    double tn = g > 0.0 ? t - ev.f / g : 0.5 * (lo + hi);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    if (std::abs(tn - t) < 1e-16 * (1.0 + std::abs(t))) { t = tn; break; }
    t = tn;
  }
  return t;
}

ContactGeom floorContact(const Superquadric& s, const Pose& p) {
  // lowest point: the support point in direction -z (R y summed in the order of the lanes of
  // floorContactBatch, so that the two agree bit for bit)
  const Vec3 y = s.support(Vec3(-p.R(2, 0), -p.R(2, 1), -p.R(2, 2)));
  Vec3 low;
  for (int r = 0; r < 3; ++r)
    low[r] = p.pos[r] + (p.R(r, 0) * y[0] + p.R(r, 1) * y[1] + p.R(r, 2) * y[2]);
  ContactGeom c;
  c.depth = -low.z();
  c.normal = Vec3::UnitZ();
  // midway between the body's deepest point and the floor surface
  c.point = Vec3(low.x(), low.y(), 0.5 * low.z());
  return c;
}

namespace {

// The frame of a pair solve and its unknowns (pairContact's step 1): z and mu hold the warm
// start, then the warm Newton solve's result.
struct PairStart {
  double L;  ///< the smaller shape's smallest half length (m)
  Vec3 o;    ///< the centres' midpoint (m)
  Vec3 z;    ///< midway point, in units of L about o
  double mu;
  bool warm;  ///< the pair has a history: Newton starts from it
};

PairStart startPair(const Superquadric& A, const Pose& pa, const Superquadric& B,
                    const Pose& pb, const MidwayHistory& hist) {
  PairStart st;
  st.L = std::min(A.half().minCoeff(), B.half().minCoeff());
  st.o = 0.5 * (pa.pos + pb.pos);
  st.warm = hist.count > 0;
  st.z = Vec3::Zero();
  st.mu = 1.0;
  if (st.warm) {
    // warm start, linearly extrapolated from the last two solutions
    Vec3 x0 = hist.x[0];
    st.mu = hist.mu[0];
    if (hist.count > 1) {
      x0 = 2.0 * hist.x[0] - hist.x[1];
      const double m2 = 2.0 * hist.mu[0] - hist.mu[1];
      if (m2 > 0.5 * hist.mu[0]) st.mu = m2;
    }
    st.z = (x0 - st.o) / st.L;
  }
  return st;
}

// A converged solve's midway point x and mu become the newest warm start.
inline void pushSolution(MidwayHistory& hist, const Vec3& x, double mu, const Vec3& normal) {
  hist.x[1] = hist.x[0];
  hist.mu[1] = hist.mu[0];
  hist.x[0] = x;
  hist.mu[0] = mu;
  hist.count = std::min(hist.count + 1, 2);
  hist.last_normal = normal;
}

// The geometry the lanes of pairContactBatch computed after a converged solve: the midway
// normal, the overlap and the support points along it, the contact point.
struct LaneGeom {
  Vec3 normal;
  double depth;
  Vec3 sa, sb, point;
};

// The rest of pairContact once the warm Newton solve has run (ok: it converged at (st.z,
// st.mu) with residual r): a cold start when it did not, then the normal, the overlap, the
// point; with lane (a converged lane's geometry) only the refinement the options ask for.
ContactGeom finishPair(const Superquadric& A, const Pose& pa, const Superquadric& B,
                       const Pose& pb, MidwayHistory& hist, SolveInfo& si,
                       const PairSolverOptions& opt, PairStart st, bool ok, Residual& r,
                       const LaneGeom* lane = nullptr) {
  const double L = st.L;
  const Vec3& o = st.o;
  Vec3& z = st.z;
  double& mu = st.mu;
  if (!ok) {
    // cold start: ellipsoids from the centres' midpoint, then raise the exponents
    si.cold = true;
    z = Vec3::Zero();
    mu = 1.0;
    // (integer exponents: every stage has integer exponents too, rounded, so that no stage
    // calls pow(); at most max(e) - 2 stages then, each raising the largest exponent by >= 1)
    const Vec3 ea = A.exponents(), eb = B.exponents();
    const bool integer = A.integerExponents() && B.integerExponents();
    int K = std::max(1, opt.continuation_stages);
    if (integer)
      K = std::max(1, std::min(K, static_cast<int>(std::max(ea.maxCoeff(), eb.maxCoeff())) - 2));
    auto stage = [integer](const Vec3& e, double t) {
      Vec3 s = Vec3::Constant(2.0) + t * (e - Vec3::Constant(2.0));
      return integer ? Vec3(s.array().round()) : s;
    };
    ok = true;
    for (int k = 0; k <= K && ok; ++k) {
      const double t = static_cast<double>(k) / K;
      const bool last = k == K;
      const Superquadric As = last ? A : Superquadric(A.half(), stage(ea, t));
      const Superquadric Bs = last ? B : Superquadric(B.half(), stage(eb, t));
      ok = newton(As, pa, Bs, pb, o, L, z, mu, opt.max_iterations, last ? opt.step_tol : 1e-8,
                  last ? opt.residual_tol : 1e-6, &si.iterations, last ? &r : nullptr);
    }
  }

  ContactGeom c;
  Vec3 sa, sb;
  if (lane) {
    // (a converged lane: its normal, overlap, support points, and below its point unless a
    // refinement replaces the normal)
    c.normal = lane->normal;
    c.depth = lane->depth;
    sa = lane->sa;
    sb = lane->sb;
    si.converged = true;
    si.lanes = true;
  } else if (ok) {
    // r: the residual at the solution, from the last Newton solve
    const Vec3 na = r.a.g.normalized(), nb = r.b.g.normalized();
    c.normal = (na - nb).normalized();
    si.converged = true;
  } else {
    // fallback: the last good normal (or the line of centres); depth along any direction
    // is an upper bound of the true depth, so the contact is not lost.
    si.fallback = true;
    c.normal = hist.count > 0 ? hist.last_normal : (pb.pos - pa.pos).normalized();
  }
  if (!lane) c.depth = overlapAlong(A, pa, B, pb, c.normal, &sa, &sb);
  if (opt.refine_iterations > 0 && (c.depth > 0.0 || !ok)) {
    // descend from the midway normal to the nearest local minimum of the overlap along u
    // (overlapping pairs only: apart, the overlap only lowers, and a gap enters no force)
    Vec3 u = c.normal, ua = sa, ub = sb;
    double D = c.depth;
    si.refine_iterations =
        descendOverlapSymmetric(A, pa, B, pb, L, opt.refine_iterations, u, D, ua, ub);
    if (D > opt.deep_ratio * L) {
      // deep: the overlap along u can have other local minima (corners, edges); descend
      // from the six face normals (turned towards B) as well and keep the least
      const Vec3 ctr = pb.pos - pa.pos;
      for (const Mat3* R : {&pa.R, &pb.R})
        for (int i = 0; i < 3; ++i) {
          Vec3 v = ctr.dot(R->col(i)) < 0.0 ? Vec3(-R->col(i)) : Vec3(R->col(i));
          Vec3 va, vb;
          double Dv = overlapAlong(A, pa, B, pb, v, &va, &vb);
          si.refine_iterations +=
              descendOverlapSymmetric(A, pa, B, pb, L, opt.refine_iterations, v, Dv, va, vb);
          if (Dv < D) u = v, D = Dv, ua = va, ub = vb;
        }
    }
    // the descended geometry takes over gradually: weight 0 while the gain is below
    // refine_min_gain of the overlap, 1 from twice that, linear between (so that the
    // overlap, normal and point stay continuous in the pose); a fallback normal (Newton
    // failed) is no estimate at all and is replaced outright
    const double gain = ok ? (c.depth - D) / (opt.refine_min_gain * std::abs(c.depth)) : 2.0;
    if (gain >= 2.0) {
      c.normal = u, c.depth = D, sa = ua, sb = ub;
      si.refined = true;
    } else if (gain > 1.0) {
      const double w = gain - 1.0;
      c.normal = ((1.0 - w) * c.normal + w * u).normalized();
      c.depth = overlapAlong(A, pa, B, pb, c.normal, &sa, &sb);
      si.refined = true;
    }
  }
  const Vec3 x = o + L * z;
  if (opt.line_overlap && ok && x.allFinite()) {
    // LIGGGHTS' measure: along the line through the midway point x in direction u, from
    // where it leaves B (towards A) to where it leaves A (towards B)
    c.depth = surfaceAlongRay(A, pa, x, c.normal) + surfaceAlongRay(B, pb, x, -c.normal);
  }
  if (lane && !si.refined) {
    c.point = lane->point;
    pushSolution(hist, x, mu, c.normal);
  } else if (ok && x.allFinite()) {
    // contact point. A force applied on the line through s_A(u) and s_B(-u) is the gradient
    // of k delta^2 / 2 (conservative), and an edge's support point is well defined across
    // the edge; but along a straight edge or over a flat face the support point jumps with
    // the last bits of u, and the midway point is the better centre of the contact. So each
    // body's support point fixes the point along the directions in which that body's level
    // set through x is curved (weight K^2), and the midway point fixes the rest:
    //   p = argmin sum_X |K_X (p - s_X)|^2 + k0^2 |p - x|^2,  k0 = 0.01 / L.
    const Mat3 Ka = levelCurvature(r.a), Kb = levelCurvature(r.b);
    const Mat3 Wa = Ka * Ka / (L * L), Wb = Kb * Kb / (L * L);  // sa, sb, x are in metres
    const double w0 = 1e-4 / (L * L);  // radius 100 L
    Mat3 W = Wa + Wb;
    W.diagonal().array() += w0;
    Chol3 chol;
    const Vec3 base = chol.factor(W) ? chol.solve(Wa * sa + Wb * sb + w0 * x) : x;
    const double plane = 0.5 * c.normal.dot(sa + sb);
    c.point = base + c.normal * (plane - c.normal.dot(base));
    pushSolution(hist, x, mu, c.normal);
  } else {
    c.point = 0.5 * (sa + sb);
    hist.count = 0;
  }
  return c;
}

}  // namespace

ContactGeom pairContact(const Superquadric& A, const Pose& pa, const Superquadric& B,
                        const Pose& pb, MidwayHistory& hist, SolveInfo* info,
                        const PairSolverOptions& opt) {
  SolveInfo local;
  SolveInfo& si = info ? *info : local;
  si = SolveInfo();
  PairStart st = startPair(A, pa, B, pb, hist);
  bool ok = false;
  Residual r;  // at the solution (set by the Newton solve that converged)
  if (st.warm)
    ok = newton(A, pa, B, pb, st.o, st.L, st.z, st.mu, opt.max_iterations, opt.step_tol,
                opt.residual_tol, &si.iterations, &r);
  return finishPair(A, pa, B, pb, hist, si, opt, st, ok, r);
}

void pairContactBatch(PairJob* jobs, int n, const PairSolverOptions& opt, PairBatchIsa isa) {
  // every warm pair whose shapes have integer exponents goes through the lane kernel, in
  // groups of pairs with the same exponents (a pair's result does not depend on the others
  // in its group: the lanes do not mix); the others are solved one by one. Blocks of 32
  // pairs keep the scratch on the stack (no allocation in a step).
  constexpr int W = detail::kPairLanes, kBlock = 32;
  for (int base = 0; base < n; base += kBlock) {
    PairJob* J = jobs + base;
    const int nb = std::min(kBlock, n - base);
    PairStart starts[kBlock];
    bool done[kBlock], ok[kBlock], has_lane[kBlock];
    LaneGeom lane_geom[kBlock];
    Residual rs[kBlock];
    for (int i = 0; i < nb; ++i) {
      J[i].info = SolveInfo();
      starts[i] = startPair(*J[i].A, J[i].pa, *J[i].B, J[i].pb, *J[i].hist);
      done[i] = false;
      ok[i] = false;
      has_lane[i] = false;
    }
    detail::PairLanes lanes;
    for (int i = 0; i < nb; ++i) {
      if (done[i] || !starts[i].warm || !J[i].A->integerExponents() ||
          !J[i].B->integerExponents())
        continue;
      // a group: i and the next warm pairs with the same exponents
      int idx[W];
      int m = 0;
      for (int k = i; k < nb && m < W; ++k) {
        if (done[k] || !starts[k].warm || J[k].A->exponents() != J[i].A->exponents() ||
            J[k].B->exponents() != J[i].B->exponents())
          continue;
        idx[m++] = k;
        done[k] = true;
      }
      lanes.setShapes(*J[i].A, *J[i].B);
      for (int l = 0; l < m; ++l) {
        const int k = idx[l];
        lanes.setLane(l, *J[k].A, J[k].pa, *J[k].B, J[k].pb, starts[k].o, starts[k].L,
                      starts[k].z, starts[k].mu);
      }
      lanes.solve(m, opt.max_iterations, opt.step_tol, opt.residual_tol, isa);
      // the geometry in the lanes too, where the shapes' support points have the closed form
      // (equal exponents): finishPair then only refines it, if the options ask for that
      lanes.finish(m, isa);
      for (int l = 0; l < m; ++l) {
        const int k = idx[l];
        // (finishPair reads the residual only without the lane's geometry, or to place the
        // point after a refinement)
        const bool residual = !lanes.fin[l] || opt.refine_iterations > 0;
        ok[k] = lanes.getLane(l, starts[k].z, starts[k].mu, residual ? &rs[k] : nullptr,
                              &J[k].info.iterations);
        if (lanes.fin[l]) {
          LaneGeom& g = lane_geom[k];
          g.normal = Vec3(lanes.nrm[0][l], lanes.nrm[1][l], lanes.nrm[2][l]);
          g.depth = lanes.depth[l];
          g.sa = Vec3(lanes.sa[0][l], lanes.sa[1][l], lanes.sa[2][l]);
          g.sb = Vec3(lanes.sb[0][l], lanes.sb[1][l], lanes.sb[2][l]);
          g.point = Vec3(lanes.pt[0][l], lanes.pt[1][l], lanes.pt[2][l]);
          has_lane[k] = true;
        }
      }
    }
    for (int i = 0; i < nb; ++i) {
      PairJob& j = J[i];
      if (!done[i] && starts[i].warm)
        ok[i] = newton(*j.A, j.pa, *j.B, j.pb, starts[i].o, starts[i].L, starts[i].z,
                       starts[i].mu, opt.max_iterations, opt.step_tol, opt.residual_tol,
                       &j.info.iterations, &rs[i]);
      j.geom = finishPair(*j.A, j.pa, *j.B, j.pb, *j.hist, j.info, opt, starts[i], ok[i], rs[i],
                          has_lane[i] ? &lane_geom[i] : nullptr);
    }
  }
}

void floorContactBatch(FloorJob* jobs, int n, PairBatchIsa isa) {
  constexpr int W = detail::kPairLanes;
  detail::FloorLanes lanes;
  int i = 0;
  while (i < n) {
    const Superquadric* s = jobs[i].s;
    if (!s->supportRootEm1()) {
      jobs[i].geom = floorContact(*s, jobs[i].p);
      ++i;
      continue;
    }
    int m = 0;
    while (i + m < n && m < W && jobs[i + m].s == s) ++m;
    if (m < 4) {
      // fewer lanes than pay for their set-up (bench_step BM_FloorContactBatch): one by one,
      // which gives the same bits
      for (int l = 0; l < m; ++l) jobs[i + l].geom = floorContact(*s, jobs[i + l].p);
      i += m;
      continue;
    }
    lanes.setShape(*s);
    for (int l = 0; l < m; ++l) lanes.setLane(l, jobs[i + l].p);
    lanes.run(m, isa);
    for (int l = 0; l < m; ++l) {
      FloorJob& j = jobs[i + l];
      if (lanes.bad[l]) {
        j.geom = floorContact(*s, j.p);
        continue;
      }
      j.geom.depth = -lanes.low[2][l];
      j.geom.normal = Vec3::UnitZ();
      j.geom.point = Vec3(lanes.low[0][l], lanes.low[1][l], 0.5 * lanes.low[2][l]);
    }
    i += m;
  }
}

bool boxesOverlap(const Vec3& half_a, const Pose& pa, const Vec3& half_b, const Pose& pb,
                  double margin) {
  // separating axis test of two oriented boxes (15 axes)
  const Vec3 ea = half_a.array() + margin;
  const Vec3 eb = half_b.array() + margin;
  const Mat3 R = pa.R.transpose() * pb.R;
  const Vec3 t = pa.R.transpose() * (pb.pos - pa.pos);
  const Mat3 AR = R.cwiseAbs().array() + 1e-12;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ea[i] + eb.dot(AR.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > ea.dot(AR.col(j)) + eb[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * AR(i2, j) + ea[i2] * AR(i1, j);
      const double rb = eb[j1] * AR(i, j2) + eb[j2] * AR(i, j1);
      const double d = std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j));
      if (d > ra + rb) return false;
    }
  }
  return true;
}

}  // namespace core
}  // namespace domino_sim
