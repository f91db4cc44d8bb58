// Narrow phase: the geometry of the contacts the broad phase found, at the current poses.
// A pair is first tested with its oriented bounding boxes (a miss forgets the warm start,
// so a pair is solved from scratch when it comes near again); a near pair is solved by the
// midway-point method of contact.h. A floor contact is the closed-form lowest point.
#pragma once

#include "domino_sim/core/contact_cache.h"
#include "domino_sim/core/model.h"
#include "domino_sim/core/state.h"

namespace domino_sim {
namespace core {

/// Solve contact c of bodies a and b (a < b) at their current poses; `eval` marks it
/// solved in this evaluation. Fills c.near, c.hist and (when near) c.state.geom.
void solvePair(const Model& m, int a, int b, const SimState& st, const BodyWork& bw,
               std::uint64_t eval, PairContact& c, WorldStats& stats);

/// The two halves of solvePair around the contact solve, for solving many pairs at once
/// (pairContactBatch): preparePair runs the box test (false: not near, c updated, nothing to
/// solve) and fills job in the pair's frame (moved by shift); finishPairSolve takes job's
/// result back into c.
bool preparePair(const Model& m, int a, int b, const SimState& st, const BodyWork& bw,
                 std::uint64_t eval, PairContact& c, WorldStats& stats, PairJob& job,
                 Vec3& shift);
void finishPairSolve(const PairJob& job, const Vec3& shift, PairContact& c, WorldStats& stats);
/// The whole metres of p, towards zero ((0, 0, 0) within a metre of the origin): a pair is
/// solved in the frame moved by those of body a's position (preparePair).
Vec3 wholeMetres(const Vec3& p);
/// The pair solver's options for the model's contact settings.
PairSolverOptions pairOptions(const Model& m);

}  // namespace core
}  // namespace domino_sim
