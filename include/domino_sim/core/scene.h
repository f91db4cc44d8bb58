// Scene: the shapes and initial states of the bodies. One builder (dominoRow) is shared by
// the batch tool, the node, the tests and the benchmarks.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "domino_sim/core/config.h"
#include "domino_sim/core/superquadric.h"

namespace domino_sim {
namespace core {

struct ShapeDef {
  Superquadric shape;
  MassProperties mass;
  /// k_n and k_t of this shape over the config's (1: the paper's domino; a layout's domino of
  /// size k: k, the same material)
  double stiffness_scale = 1.0;
};

struct BodyInit {
  int shape = 0;                                  ///< index into Scene::shapes
  Vec3 x = Vec3::Zero();                          ///< centre of mass, world (m)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< body to world
  Vec3 v = Vec3::Zero();                          ///< velocity (m/s)
  Vec3 w = Vec3::Zero();                          ///< angular velocity, world frame (rad/s)
};

struct Scene {
  std::vector<ShapeDef> shapes;
  std::vector<BodyInit> bodies;
  bool floor = true;   ///< the floor z = 0 is present
  double pitch = 0.0;  ///< row pitch lambda + T (m) when the scene is a row, else 0
};

/// The paper's row: N dominoes along +x, face-to-face gap spacing_ratio * T, random
/// horizontal deviations (uniform in a disc of radius position_noise) from the seed,
/// each resting at its static floor overlap, domino 1 pushed with omega0.
Scene dominoRow(const SimConfig& cfg);

/// Rotating domino `body` of a scene about its leading bottom edge (the line through
/// body point (a, 0, -c), parallel to body y) with angular speed omega (rad/s, > 0 towards +x):
/// returns (v, w_world).
std::pair<Vec3, Vec3> edgeRotationVelocity(const ShapeDef& s, const Vec3& x,
                                           const Eigen::Quaterniond& q, double omega);

/// The same about the bottom edge that faces the horizontal direction dir (world, need not be
/// unit): the edge of the face whose normal is closest to dir (a domino pushed along its row
/// tips over its front edge, one pushed sideways over its side edge), rotating towards dir.
std::pair<Vec3, Vec3> edgeRotationVelocityToward(const ShapeDef& s, const Vec3& x,
                                                 const Eigen::Quaterniond& q, double omega,
                                                 const Vec3& dir);

/// Static floor overlap of a body of mass m on one contact: m g / (k_n / 2) (m).
double staticFloorOverlap(const SimConfig& cfg, double mass);

/// Uniform doubles in [0, 1): the 53 high bits of std::mt19937_64, whose sequence the C++
/// standard fixes (unlike std::uniform_real_distribution), so runs repeat on every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace core
}  // namespace domino_sim
