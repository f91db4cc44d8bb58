// Narrow phase: superquadric-floor and superquadric-superquadric contact geometry.
//
// Pair algorithm (see doc/contact.md for the reasoning, tolerances and failure modes):
//  1. the midway point x and multiplier mu solving
//       grad F_A(x) + mu^2 grad F_B(x) = 0,   F_A(x) = F_B(x)
//     (F = sum |y_i/a_i|^e_i - 1, the non-homogeneous form) by damped Newton with the
//     analytic Hessians, warm-started from the previous steps by linear extrapolation;
//     new pairs start from ellipsoids and raise the exponents to their values
//     (continuation), because a cold Newton start stalls at high exponents;
//  2. the contact normal u from the two gradients at x (A towards B);
//  3. the overlap from the closed-form support points along u:
//       depth = u . (s_A(u) - s_B(-u))   (> 0: overlap, < 0: separation along u);
//  4. the contact point: x moved along u onto the mid-plane of the two support points.
// The midway point is the minimizer of max(F_A, F_B), a convex function, so the solution
// is unique and also defined for separated bodies, which lets a pair be tracked (and its
// warm start kept) before the bodies touch.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "domino_sim/core/superquadric.h"

namespace domino_sim {
namespace core {

using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Position and orientation of a body; R is the rotation matrix of q (body to world).
struct Pose {
  Vec3 pos;
  Mat3 R;
};

/// Geometry of one contact. normal points from body A to body B (from the floor up for
/// floor contacts); depth > 0 is overlap (m), depth <= 0 means no contact.
struct ContactGeom {
  double depth = -1.0;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

/// Contact of a body with the floor z = 0 (the half-space z <= 0), from the closed-form
/// support point in direction -z.
ContactGeom floorContact(const Superquadric& s, const Pose& p);

/// Warm-start memory of one tracked pair (midway point and multiplier of the last two
/// solves). count = 0 means no history: the next solve is a cold start.
struct MidwayHistory {
  Vec3 x[2] = {Vec3::Zero(), Vec3::Zero()};  ///< world midway points, newest first (m)
  double mu[2] = {1.0, 1.0};
  int count = 0;
  Vec3 last_normal = Vec3::UnitX();  ///< last good normal, for the fallback
  void reset() { count = 0; }
};

/// Counters of the pair solver, for benchmarks and diagnostics.
struct SolveInfo {
  int iterations = 0;   ///< Newton iterations of the final stage
  bool converged = false;
  bool cold = false;    ///< cold start with continuation was used
  bool fallback = false;  ///< Newton failed; depth was taken along the last good normal
  int refine_iterations = 0;  ///< descent iterations from the midway normal (step 3)
  bool refined = false;       ///< the descended normal replaced the midway normal
  bool lanes = false;         ///< the normal, overlap and point came from SIMD lanes
                              ///< (pairContactBatch), not from the one-pair path
};

struct PairSolverOptions {
  int max_iterations = 40;
  /// stop when the Newton step is below this, in units of the smaller shape's smallest half
  /// length L (1e-6 L = 4 nm for a domino; the depth is then exact to ~1e-16 m, see
  /// doc/contact.md for the measured errors)
  double step_tol = 1e-6;
  /// accept the solution when the scaled residual norm is below this
  double residual_tol = 1e-9;
  /// exponents are raised from 2 in this many stages on a cold start
  int continuation_stages = 6;
  /// overlap along the line through the midway point (LIGGGHTS) instead of the support
  /// points; the contact point and normal are the same either way
  bool line_overlap = false;
  /// at most this many descent steps from the midway normal to the direction of least
  /// overlap (0: take the midway normal as it is); see step 3 above. Off by default for
  /// now: it brings every overlap within 0.4% of the penetration depth (the midway normal
  /// alone is off by up to 190% for deep or unequal pairs, doc/contact_fuzz.md), but today
  /// it costs ~2.8 us per warm [7 7 7] pair solve against 0.74 us (a paper-scene step 56 us
  /// against 15 us); to be made cheap (warm start from the last normal) before it is the default.
  int refine_iterations = 0;
  /// the descended normal replaces the midway normal only where it lowers the overlap by
  /// more than this fraction of it, gradually up to twice that (weight (gain/g - 1) in
  /// [0, 1], so that nothing jumps) (-). The midway normal's overlap is within 0.14% of the
  /// local minimum in every contact of the paper scene ([7 7 7] dominoes), and keeping it
  /// there keeps the paper scene bit for bit (test_golden); deep overlaps and unequal shapes
  /// are off by up to several times the overlap (test_contact_fuzz, doc/contact_fuzz.md).
  /// The overlap left is at most 2 g above the local minimum.
  double refine_min_gain = 2e-3;
  /// an overlap above this fraction of L (the smaller smallest half length) is deep: the
  /// descent also starts from the six face normals and keeps the least overlap (-)
  double deep_ratio = 0.1;
};

/// Contact between two superquadrics A and B. hist carries the warm start between calls
/// and is updated. Returns the geometry (normal from A to B).
/// Distance t >= 0 from x along the unit direction d (world) to the surface of s at pose p,
/// for x inside s (0 when x is outside).
double surfaceAlongRay(const Superquadric& s, const Pose& p, const Vec3& x, const Vec3& d);

ContactGeom pairContact(const Superquadric& A, const Pose& pa, const Superquadric& B,
                        const Pose& pb, MidwayHistory& hist, SolveInfo* info = nullptr,
                        const PairSolverOptions& opt = PairSolverOptions());

/// One pair of a batched solve (pairContactBatch): the inputs of pairContact, and its
/// results.
struct PairJob {
  const Superquadric* A = nullptr;
  Pose pa;
  const Superquadric* B = nullptr;
  Pose pb;
  MidwayHistory* hist = nullptr;  ///< warm start, updated as by pairContact
  SolveInfo info;                 ///< out
  ContactGeom geom;               ///< out
};

/// The instruction sets of the batched pair solver. Every one gives the same bits (the lanes
/// do the same IEEE operations in the same order, without fused multiply-adds); kAuto takes
/// the widest this CPU has.
enum class PairBatchIsa { kAuto, kBaseline, kAvx2, kAvx512 };
/// Whether this CPU (and build) can run isa.
bool pairBatchIsaSupported(PairBatchIsa isa);
/// "avx512", "avx2" or "baseline" (kAuto: the one it resolves to).
const char* pairBatchIsaName(PairBatchIsa isa = PairBatchIsa::kAuto);

/// pairContact for n pairs at once. The warm-started Newton solves of the pairs whose two
/// shapes have integer exponents run together in SIMD lanes, 8 pairs of the same exponents at
/// a time (jobs in order; the lanes do not mix, so a pair's result does not depend on the
/// others), and so does the geometry after them (normal, overlap, point) when both shapes have
/// equal exponents and opt asks for no refinement; cold starts and other shapes are solved
/// one by one. The result of a pair equals pairContact's to rounding (the lane kernel sums in
/// its own order; test_pair_batch).
void pairContactBatch(PairJob* jobs, int n, const PairSolverOptions& opt = PairSolverOptions(),
                      PairBatchIsa isa = PairBatchIsa::kAuto);

/// One body of a batched floor evaluation (floorContactBatch).
struct FloorJob {
  const Superquadric* s = nullptr;
  Pose p;
  ContactGeom geom;  ///< out
};

/// floorContact for n bodies at once: runs of consecutive jobs on one shape of equal integer
/// exponents are evaluated in SIMD lanes, 4 to 8 at a time (the others one by one). The result
/// is floorContact's, bit for bit (test_pair_batch).
void floorContactBatch(FloorJob* jobs, int n, PairBatchIsa isa = PairBatchIsa::kAuto);

/// Penetration along a given unit direction u (A towards B): u . (s_A(u) - s_B(-u)).
/// Its minimum over u is the penetration depth. Also returns the two support points.
double overlapAlong(const Superquadric& A, const Pose& pa, const Superquadric& B,
                    const Pose& pb, const Vec3& u, Vec3* sa = nullptr, Vec3* sb = nullptr);

/// Support point of a posed shape in world direction d.
Vec3 worldSupport(const Superquadric& s, const Pose& p, const Vec3& d);

/// Oriented-box overlap test (separating axes) of the bounding boxes of two posed shapes,
/// each box grown by margin (m). false means the shapes certainly do not touch.
bool boxesOverlap(const Vec3& half_a, const Pose& pa, const Vec3& half_b, const Pose& pb,
                  double margin);

}  // namespace core
}  // namespace domino_sim
