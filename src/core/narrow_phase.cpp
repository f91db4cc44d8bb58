#include "domino_sim/core/narrow_phase.h"

namespace domino_sim {
namespace core {

void solvePair(const Model& m, int a, int b, const SimState& st, const BodyWork& bw,
               std::uint64_t eval, PairContact& c, WorldStats& stats) {
  c.solved = eval;
  ++stats.pair_tests;
  const Pose pa{st.x[a], bw.R[a]}, pb{st.x[b], bw.R[b]};
  const Superquadric& A = m.shapeOf(a);
  const Superquadric& B = m.shapeOf(b);
  if (!boxesOverlap(A.half(), pa, B.half(), pb, m.box_margin)) {
    c.near = false;
    c.hist.reset();
    return;
  }
  c.near = true;
  SolveInfo info;
  c.state.geom = pairContact(A, pa, B, pb, c.hist, &info);
  ++stats.pair_solves;
  stats.newton_iterations += info.iterations;
  if (info.cold) ++stats.cold_starts;
  if (info.fallback) ++stats.fallbacks;
}

}  // namespace core
}  // namespace domino_sim
