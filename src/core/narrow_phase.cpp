#include "domino_sim/core/narrow_phase.h"

#include <cmath>

namespace domino_sim {
namespace core {

Vec3 wholeMetres(const Vec3& p) {
  return Vec3(std::trunc(p.x()), std::trunc(p.y()), std::trunc(p.z()));
}

bool preparePair(const Model& m, int a, int b, const SimState& st, const BodyWork& bw,
                 std::uint64_t eval, PairContact& c, WorldStats& stats, PairJob& job,
                 Vec3& shift) {
  c.solved = eval;
  ++stats.pair_tests;
  // The midway solve evaluates the shapes at o + L z - x: far from the origin the large
  // coordinates eat its last bits (731 m away, 1 solve in 10^4 fails; at 1.5 km a row blows
  // up). So a pair is solved in a frame moved by the whole metres of body a's position, in
  // which every coordinate is below a metre and a step (sum and difference of close numbers)
  // is exact. Within a metre of the origin the frame is the world's and nothing changes.
  shift = wholeMetres(st.x[a]);
  const bool moved = shift != Vec3::Zero();
  job.pa = Pose{moved ? Vec3(st.x[a] - shift) : st.x[a], bw.R[a]};
  job.pb = Pose{moved ? Vec3(st.x[b] - shift) : st.x[b], bw.R[b]};
  job.A = &m.shapeOf(a);
  job.B = &m.shapeOf(b);
  // a pair that overlapped at the last evaluation skips the box test: its boxes, grown by
  // the margin, still overlap unless the bodies moved apart by more than the margin within
  // one step, and then the solve finds them apart (no force either way, as without the test)
  const bool touched = c.near && c.state.active;
  if (!touched && !boxesOverlap(job.A->half(), job.pa, job.B->half(), job.pb, m.box_margin)) {
    c.near = false;
    c.hist.reset();
    return false;
  }
  c.near = true;
  if (moved)
    for (int k = 0; k < c.hist.count; ++k) c.hist.x[k] -= shift;
  job.hist = &c.hist;
  return true;
}

void finishPairSolve(const PairJob& job, const Vec3& shift, PairContact& c, WorldStats& stats) {
  c.state.geom = job.geom;
  if (shift != Vec3::Zero()) {
    for (int k = 0; k < c.hist.count; ++k) c.hist.x[k] += shift;
    c.state.geom.point += shift;
  }
  ++stats.pair_solves;
  stats.newton_iterations += job.info.iterations;
  if (job.info.cold) ++stats.cold_starts;
  if (job.info.fallback) ++stats.fallbacks;
}

PairSolverOptions pairOptions(const Model& m) {
  PairSolverOptions opt;
  opt.line_overlap = m.cfg.contact.overlap_model == OverlapModel::kLine;
  if (m.cfg.contact.overlap_model == OverlapModel::kLeast) opt.refine_iterations = 30;
  return opt;
}

void solvePair(const Model& m, int a, int b, const SimState& st, const BodyWork& bw,
               std::uint64_t eval, PairContact& c, WorldStats& stats) {
  PairJob job;
  Vec3 shift;
  if (!preparePair(m, a, b, st, bw, eval, c, stats, job, shift)) return;
  job.geom = pairContact(*job.A, job.pa, *job.B, job.pb, c.hist, &job.info, pairOptions(m));
  finishPairSolve(job, shift, c, stats);
}

}  // namespace core
}  // namespace domino_sim
