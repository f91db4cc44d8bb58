// One batch run of a scene and its report (JSON and a text summary), shared by domino_run
// and the benchmarks.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "domino_sim/core/layout.h"
#include "domino_sim/core/world.h"

namespace domino_sim {
namespace tools {

struct RunResult {
  core::SimConfig cfg;
  double pitch = 0.0;
  core::WaveMetrics metrics;
  std::vector<double> speeds;
  double v_inf = core::kNoValue;
  std::uint64_t steps = 0;
  double sim_time = 0.0;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  bool ok = true;
  std::string error;
  core::WorldStats stats;
  std::uint64_t contact_events = 0;
  /// tilt of every domino every sample_dt, stored only while a domino moves
  core::TiltSeries tilt;
  /// the wave's end: first seen at end_time (NaN if never), and whether it had ended when
  /// the run stopped
  core::WaveEnd first_end = core::WaveEnd::kRunning;
  double end_time = core::kNoValue;
  core::WaveEnd end_at_stop = core::WaveEnd::kRunning;
  /// centre of mass of every domino at the start and at the end of the run (m), and its
  /// orientation at the end (w, x, y, z)
  std::vector<core::Vec3> x_start, x_end;
  std::vector<core::Quat> q_end;
  /// warnings for the user (the wave had not ended at t_end, ...)
  std::vector<std::string> warnings;
  /// a layout run (cfg.scene.layout): the layout, and per domino the time of its first
  /// contact with any other domino (s; NaN if never)
  bool has_layout = false;
  core::Layout layout;
  std::vector<double> first_hit;
};

/// Run cfg.run.t_end (or, with t_end=auto, until the wave has ended) of the row built
/// from cfg.
RunResult runRow(const core::SimConfig& cfg);

/// The report as JSON, without the tilt series (small whatever the count).
nlohmann::json toJson(const RunResult& r);
/// Write the whole report as one JSON object: toJson(r) plus "tilt", streamed so that a
/// long series needs no second copy in memory. Returns false if the stream failed.
bool writeJson(std::ostream& out, const RunResult& r);
std::string summary(const RunResult& r);

}  // namespace tools
}  // namespace domino_sim
