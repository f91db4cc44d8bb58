// World: the DEM of a scene. Config and Scene go in, step() advances by dt, and the state,
// events, metrics and counters come out as plain data. No ROS, no globals, no threads:
// the same config and seed give a bit-identical trajectory.
//
// A step is a pipeline of stages (doc/architecture.md), each in its own file:
//   broad phase (broad_phase.h, contact_cache.h) -> narrow phase (narrow_phase.h) ->
//   wake-ups (sleep.h) -> forces (forces.h) -> contact state and events (contact_state.h)
//   -> wave metrics (metrics.h) -> integration (integrator.h) -> sleeping (sleep.h).
// The constant part of the scene is a Model (model.h); every per-step loop runs over the
// awake bodies and their contacts only, so a step's cost follows the wave, not the count.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "domino_sim/core/broad_phase.h"
#include "domino_sim/core/config.h"
#include "domino_sim/core/contact_cache.h"
#include "domino_sim/core/contact_state.h"
#include "domino_sim/core/events.h"
#include "domino_sim/core/integrator.h"
#include "domino_sim/core/metrics.h"
#include "domino_sim/core/model.h"
#include "domino_sim/core/scene.h"
#include "domino_sim/core/sleep.h"
#include "domino_sim/core/state.h"

namespace domino_sim {
namespace core {

enum class WorldStatus { kRunning, kError };

/// Switches of the engine itself, for tests and benchmarks; the defaults are what the tool,
/// the node and the scenes use.
struct WorldOptions {
  /// Bodies that start at rest alone share one settling trajectory (world_rest.cpp). Exact:
  /// false integrates each of them until it falls asleep and gives the same trajectory.
  bool shared_settling = true;
  /// validateConfig before building (false: bench/stability_map runs time steps beyond the
  /// limit the checks enforce, to measure where a run really goes unstable)
  bool check_config = true;
};

class World {
 public:
  /// Build from a config (validated; throws std::invalid_argument naming the key) and a
  /// scene. The default scene is dominoRow(cfg).
  explicit World(const SimConfig& cfg);
  World(const SimConfig& cfg, const Scene& scene, const WorldOptions& opt = WorldOptions());
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advance one step of dt. Returns false (and does nothing) once status() is kError.
  bool step();
  /// Advance n steps; stops early on error. Returns the steps taken.
  std::uint64_t step(std::uint64_t n);

  const SimConfig& config() const { return m_.cfg; }
  const Model& model() const { return m_; }
  const Scene& scene() const { return scene_; }
  const SimState& state() const { return st_; }
  double time() const { return st_.time; }
  const WaveMetrics& metrics() const { return metrics_; }
  const WorldStats& stats() const { return stats_; }
  WorldStatus status() const { return status_; }
  /// Why status() is kError, "" otherwise.
  const std::string& errorMessage() const { return error_; }
  std::size_t bodyCount() const { return st_.x.size(); }
  /// The bodies integrated in the next step, ascending (all others are at rest).
  const std::vector<int>& awakeBodies() const { return awake_.list(); }

  /// Events since the last clearEvents() (never dropped; the buffer grows if needed).
  const std::vector<ContactEvent>& events() const { return events_; }
  void clearEvents() { events_.clear(); }
  /// Whether domino-floor contacts produce events (domino-domino always do).
  void setFloorEvents(bool on) { floor_events_ = on; }

  /// Set body i (0-based) rotating about its leading bottom edge with omega (rad/s)
  /// towards +x, waking it. The scene's own push of domino 1 uses this with omega0.
  void push(std::size_t i, double omega);
  /// Push body p.body as p says (scene.h ScenePush; !forward with a zero dir: towards its own
  /// face normal, the way its row runs) with p.omega, or omega when that is 0, waking it.
  /// Throws
  /// std::invalid_argument for no such body or a direction that is not horizontal.
  void push(const ScenePush& p, double omega);
  /// Apply the scene's own pushes (Scene::pushes; none: body 0 forward) with omega where a
  /// push gives none: a scene built standing (omega0 = 0) set off as it would have started.
  void pushStart(double omega);
  /// Overwrite the state of body i (tests, tools); resets its integrator history.
  /// Throws std::invalid_argument for non-finite values.
  void setBodyState(std::size_t i, const Vec3& x, const Quat& q, const Vec3& v,
                    const Vec3& w_world);

  /// Contacts with overlap as of the last step (pairs and floor), into out (cleared first).
  void currentContacts(std::vector<ContactInfo>& out) const;
  /// The body pairs in the contact cache (their broad-phase boxes overlap), a < b, sorted.
  std::vector<std::pair<int, int>> cachedPairs() const;
  /// The broad phase (its boxes), for tests and tools.
  const BroadPhase& broadPhase() const { return broad_; }

  /// Tilt of body i: angle between its z axis and the vertical (rad).
  double tilt(std::size_t i) const;
  double kineticEnergy() const;
  /// The largest speed, or spin times bounding radius, of any body (m/s); 0 when all rest.
  double maxSpeed() const;
  /// Gravitational potential energy sum m g z (J).
  double potentialEnergy() const;
  /// Elastic energy stored in the contact springs of Eqs. (1)-(2) (J): 1/2 k_n delta^2 of
  /// the normal spring and 1/2 k_t |delta_t|^2 of the tangential one (FrictionModel::kSpring)
  /// at every pair and floor contact with overlap, with the series stiffnesses the force law
  /// uses (Model::lawOf, floorLawOf). Overlaps are those of the current poses (contacts with
  /// an awake body are measured anew, a pair by a warm-started solve of its own; those
  /// between resting bodies as last evaluated), the tangential springs as the last step left
  /// them. Costs a pair solve per near pair of an awake body: a read-out, not for every step
  /// of a production run. kineticEnergy() + potentialEnergy() + elasticEnergy() is the
  /// model's mechanical energy: KE + PE alone rises whenever a contact unloads. It falls
  /// without input but for the scheme's own gains (doc/accuracy.md, "Hard cases"): a contact
  /// first seen with overlap d0 holds 1/2 k_n d0^2 that no force paid for; a sliding contact's
  /// spring is set to carry the Coulomb cap, dashpot share included; the integrator's error.
  double elasticEnergy() const;
  /// Mass properties of body i.
  const MassProperties& mass(std::size_t i) const { return m_.shapes[m_.shape[i]].mass; }
  const Superquadric& shape(std::size_t i) const { return m_.shapeOf(static_cast<int>(i)); }

 private:
  enum class Pass { kStep, kPredict };
  /// Bodies that start at rest alone and follow one representative (world_rest.cpp).
  struct RestGroup {
    std::unique_ptr<World> ghost;  ///< the representative, alone on the floor
    Vec3 x0;                       ///< its start pose: the group ends when it moves
    Quat q0;
    std::vector<int> members;
  };
  /// What the Heun prediction changed, to undo it.
  struct Undo {
    std::vector<std::pair<int, PairContact>> pairs;
    std::vector<std::pair<int, ContactState>> floor;
    std::vector<int> metric_pairs;  ///< contact_times entries set by the prediction
    std::vector<int> woken;         ///< bodies the prediction woke
    int front = 0;
    double last_hit_time = 0.0;
    std::size_t events = 0;
    int active = 0;
    WorldStats stats;
  };

  struct GhostTag {};
  World(const SimConfig& cfg, const Scene& scene, GhostTag);
  void init(const Scene& scene, bool rest_groups);
  void fail(const std::string& msg);

  // the stages of a step, in order
  void updatePoses();
  void updatePairs(bool drop);
  bool collide(Pass pass);
  void savePrevious();
  bool integrate();
  bool heunStart();
  bool checkFinite();

  // helpers of collide()
  void gatherContacts(int body);
  void solveTouched(std::size_t from);
  void wakeBody(int body, Pass pass);
  void restoreState();

  // bodies that start at rest alone and share one settling trajectory (world_rest.cpp)
  void formRestGroups(const Scene& scene);
  void materialize(int body);
  void advanceRestGroups();

  Model m_;
  Scene scene_;
  SimState st_;
  BodyWork bw_;
  History hist_;
  SleepState sleep_;
  AwakeSet awake_;
  BroadPhase broad_;
  ContactCache pairs_;
  std::vector<ContactState> floor_;  ///< one floor contact per body
  WaveMetrics metrics_;
  WorldStats stats_;
  WorldStatus status_ = WorldStatus::kRunning;
  std::string error_;
  std::vector<ContactEvent> events_;
  bool floor_events_ = true;
  int active_ = 0;                   ///< contacts with overlap (pairs + floor)
  std::uint64_t eval_id_ = 0;        ///< counts collide() calls

  // scratch of one step
  std::vector<int> touched_;         ///< contacts with an awake body, sorted by body pair
  std::vector<int> drop_;            ///< contacts whose broad-phase boxes separated
  std::vector<PairJob> jobs_;        ///< the near pairs' solves (pairContactBatch)
  std::vector<int> job_contact_;     ///< their contacts
  std::vector<Vec3> job_shift_;      ///< and frames (preparePair)
  std::vector<int> floor_ids_;       ///< the bodies whose floor contacts a step evaluates
  std::vector<FloorJob> floor_jobs_; ///< and their evaluations (floorContactBatch)
  PairSolverOptions pair_opt_;
  std::vector<BodyPose> prev_;       ///< start-of-step state of the awake bodies
  std::vector<int> fresh_;           ///< Heun: bodies without a history, and their slopes
  std::vector<Derivs> d0_;
  std::vector<std::size_t> fresh_prev_;
  Undo undo_;
  bool predicting_ = false;

  std::vector<std::unique_ptr<RestGroup>> rest_;
  std::vector<std::int32_t> rest_of_;  ///< per body: its rest group, or -1
};

}  // namespace core
}  // namespace domino_sim
