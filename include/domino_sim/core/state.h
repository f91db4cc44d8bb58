// The mutable state of a World that its users read: body poses and velocities, counters,
// and the contacts of the last step. The stages' own state (contact cache, broad phase,
// integrator history, sleeping) is declared next to each stage.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "domino_sim/core/contact.h"

namespace domino_sim {
namespace core {

using Vec4 = Eigen::Vector4d;

/// Body state in flat arrays (one entry per body), read-only for users of World.
struct SimState {
  std::vector<Vec3> x;    ///< centre of mass, world (m)
  std::vector<Quat> q;    ///< orientation, body to world (unit)
  std::vector<Vec3> v;    ///< velocity, world (m/s)
  std::vector<Vec3> w;    ///< angular velocity, body frame (rad/s)
  std::vector<std::uint8_t> awake;  ///< 1 when the body is integrated
  double time = 0.0;      ///< simulated time (s)
  std::uint64_t steps = 0;
};

/// Per-body working arrays the stages share: each awake body's rotation matrix (refreshed
/// at the start of a step) and the force and torque summed on it by the forces stage.
struct BodyWork {
  std::vector<Mat3> R;    ///< rotation of q, body to world
  std::vector<Vec3> f;    ///< force on the body, world (N)
  std::vector<Vec3> tau;  ///< torque about the centre of mass, world (N m)
};

/// One contact with overlap at the last step (for drawing).
struct ContactInfo {
  std::uint32_t body_a;  ///< 0 = floor, i = domino i
  std::uint32_t body_b;
  ContactGeom geom;
};

/// Counters, cumulative since construction.
struct WorldStats {
  std::uint64_t pair_tests = 0;      ///< narrow-phase box tests
  std::uint64_t pair_solves = 0;     ///< midway-point solves
  std::uint64_t cold_starts = 0;     ///< solves that needed the continuation start
  std::uint64_t fallbacks = 0;       ///< solves that failed and used the last normal
  std::uint64_t newton_iterations = 0;
  std::uint64_t body_steps = 0;      ///< sum over steps of the bodies integrated
  std::uint64_t pairs_created = 0;   ///< contacts made by the broad phase
  std::uint64_t pairs_dropped = 0;   ///< contacts dropped by the broad phase
  std::uint64_t box_refreshes = 0;   ///< broad-phase boxes moved in the grid
  int awake = 0;                     ///< bodies integrated in the last step
  int contacts = 0;                  ///< contacts with overlap after the last step (pairs + floor)
  std::size_t cached_pairs = 0;      ///< contacts in the cache (overlapping broad-phase boxes)
};

}  // namespace core
}  // namespace domino_sim
