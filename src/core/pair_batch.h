// Internal to the narrow phase (contact.cpp, pair_batch.cpp): the midway Newton solve of up
// to kPairLanes pairs at once, in structure-of-arrays lanes (one pair per lane).
#pragma once

#include <Eigen/Core>

#include "domino_sim/core/contact.h"

namespace domino_sim {
namespace core {
namespace detail {

/// F, gradient and Hessian of a posed shape at world point o + L z, with respect to the
/// scaled coordinate z (so that all quantities are O(1) for L ~ the smallest half length).
struct ScaledEval {
  double f;
  Vec3 g;
  Mat3 H;
};

/// The midway system's residual at (z, mu) and the two evaluations it came from.
struct Residual {
  Eigen::Vector4d r;
  ScaledEval a, b;
};

constexpr int kPairLanes = 8;

/// The lanes of one batched solve. All lanes share the two shapes' exponents (integers);
/// the half lengths, poses, frames and warm starts are per lane. Lanes past the count given
/// to solve() copy lane 0 (so that they compute finite numbers) and are ignored.
struct alignas(64) PairLanes {
  static constexpr int W = kPairLanes;
  // shared: exponents of A and B (integer values), e_i and e_i (e_i - 1)
  int ka[3], kb[3];
  double ea[3], eb[3], ea1[3], eb1[3];
  // per lane
  double Ra[9][W], Rb[9][W];     ///< rotations, row-major (R(r, c) at [3 r + c])
  double pa[3][W], pb[3][W];     ///< centres (m)
  double ia[3][W], ib[3][W];     ///< inverse half lengths (1/m)
  double o[3][W], L[W];          ///< frame origin (m) and scale (m)
  double z[3][W], mu[W];         ///< in: warm start; out: solution
  // out
  int ok[W], iters[W];
  double fa[W], fb[W], ga[3][W], gb[3][W], Ha[6][W], Hb[6][W];  ///< residual at the solution
  //   (Hessians: upper triangle 00 01 02 11 12 22)

  // finish(): shapes of equal exponents (closed-form support points); their half lengths
  // and roots (superquadric.h: supportRootEm1, supportRootE)
  bool finishable = false;
  const IntRootK *ra1 = nullptr, *ra = nullptr, *rb1 = nullptr, *rb = nullptr;
  double ha[3][W], hb[3][W];
  // out of finish(): the midway normal, the overlap along it, the support points, the
  // contact point; fin: the lane's solve converged and its geometry is complete
  double nrm[3][W], depth[W], sa[3][W], sb[3][W], pt[3][W];
  int fin[W];

  void setShapes(const Superquadric& A, const Superquadric& B);
  void setLane(int l, const Superquadric& A, const Pose& a, const Superquadric& B,
               const Pose& b, const Vec3& origin, double scale, const Vec3& z0, double mu0);
  /// Damped Newton in every lane < n, as newton() in contact.cpp does for one pair.
  void solve(int n, int max_it, double step_tol, double res_tol, PairBatchIsa isa);
  /// After solve(), for finishable shapes: what pairContact computes from a converged
  /// solve with the default options (support overlap, no refinement), in every lane < n.
  void finish(int n, PairBatchIsa isa);
  /// Lane l's result: returns converged; z, mu and (res not null) the residual at the
  /// solution.
  bool getLane(int l, Vec3& z, double& mu, Residual* res, int* iterations) const;
};

/// The lanes of a batched floor evaluation: one shape of equal integer exponents, a pose
/// per lane; out the lowest point (floorContact).
struct alignas(64) FloorLanes {
  static constexpr int W = kPairLanes;
  const IntRootK *r1 = nullptr, *re = nullptr;  ///< (e-1)-th and e-th roots
  double h[3][W];                               ///< half lengths (m), the same in every lane
  double R[9][W], P[3][W];                      ///< rotations (row-major), centres
  double low[3][W];                             ///< out: the lowest point (m)
  int bad[W];                                   ///< out: an input the lane does not take
  void setShape(const Superquadric& s);
  void setLane(int l, const Pose& p);
  /// lanes < n (past n: copies of lane 0)
  void run(int n, PairBatchIsa isa);
};

}  // namespace detail
}  // namespace core
}  // namespace domino_sim
