#include "domino_sim/core/metrics.h"

#include <algorithm>
#include <cmath>

namespace domino_sim {
namespace core {

bool recordFirstContact(WaveMetrics& m, int a, int b, double t, double dt, double depth,
                        const Vec3& point, double vn, bool have_last, double last_depth) {
  if (b != a + 1 || !std::isnan(m.contact_times[a])) return false;
  double tc = t;
  if (have_last && last_depth <= 0.0) tc = t - dt * depth / (depth - last_depth);
  m.contact_times[a] = tc;
  m.contact_heights[a] = point.z();
  m.contact_speeds[a] = -vn;
  m.front = std::max(m.front, b + 1);
  m.last_hit_time = std::isnan(m.last_hit_time) ? tc : std::max(m.last_hit_time, tc);
  return true;
}

const char* toString(WaveEnd e) {
  switch (e) {
    case WaveEnd::kRunning: return "running";
    case WaveEnd::kLastDomino: return "last_domino";
    case WaveEnd::kStopped: return "stopped";
  }
  return "?";
}

WaveEnd waveEnd(const WaveMetrics& m, int count, double t, double since, double max_speed,
                double quiet_time, double speed_limit) {
  if (!(max_speed <= speed_limit)) return WaveEnd::kRunning;
  if (m.front >= count) return WaveEnd::kLastDomino;
  const double last = std::isnan(m.last_hit_time) ? since : std::max(since, m.last_hit_time);
  return t - last >= quiet_time ? WaveEnd::kStopped : WaveEnd::kRunning;
}

std::vector<double> waveSpeeds(const std::vector<double>& t, double pitch) {
  std::vector<double> v(t.size(), kNoValue);
  // 0-based k is the 1-based pair i = k + 1; V_i uses t_(i-1) and t_(i+1)
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    const double dt = t[k + 1] - t[k - 1];
    if (std::isfinite(dt) && dt > 0.0) v[k] = 2.0 * pitch / dt;
  }
  return v;
}

double intrinsicSpeed(const std::vector<double>& speeds, int first) {
  const int n = static_cast<int>(speeds.size()) + 1;  // dominoes
  double sum = 0.0;
  int count = 0;
  for (int i = first; i <= n - 2; ++i) {
    const double v = speeds[i - 1];
    if (!std::isfinite(v)) return kNoValue;
    sum += v;
    ++count;
  }
  return count > 0 ? sum / count : kNoValue;
}

void TiltSeries::start(double t, const std::vector<float>& deg, const std::vector<int>& awake) {
  const std::size_t n = deg.size();
  t_.assign(1, t);
  initial_ = deg;
  track_of_.assign(n, -1);
  tracks_.clear();
  stored_ = n;
  mark_.assign(n, 0);
  noted_.clear();
  round_ = 1;
  for (const int i : awake) mark(i);
}

void TiltSeries::noteAwake(const std::vector<int>& awake) {
  for (const int i : awake) mark(i);
}

void TiltSeries::store(int i, std::uint32_t k, float deg) {
  if (track_of_[i] < 0) {
    track_of_[i] = static_cast<std::int32_t>(tracks_.size());
    tracks_.emplace_back();
  }
  Track& tr = tracks_[track_of_[i]];
  const std::size_t r = tr.runs.size();
  if (r >= 2 && tr.runs[r - 2] + tr.runs[r - 1] == k) {
    ++tr.runs[r - 1];
  } else {
    tr.runs.push_back(k);
    tr.runs.push_back(1);
  }
  tr.deg.push_back(deg);
}

std::vector<std::uint32_t> TiltSeries::samplesOf(std::size_t i) const {
  std::vector<std::uint32_t> out{0};
  if (track_of_[i] < 0) return out;
  const Track& tr = tracks_[track_of_[i]];
  for (std::size_t r = 0; r < tr.runs.size(); r += 2)
    for (std::uint32_t j = 0; j < tr.runs[r + 1]; ++j) out.push_back(tr.runs[r] + j);
  return out;
}

std::vector<float> TiltSeries::valuesOf(std::size_t i) const {
  std::vector<float> out{initial_[i]};
  if (track_of_[i] >= 0) {
    const Track& tr = tracks_[track_of_[i]];
    out.insert(out.end(), tr.deg.begin(), tr.deg.end());
  }
  return out;
}

std::vector<float> TiltSeries::row(std::size_t k) const {
  std::vector<float> out(initial_);
  for (std::size_t i = 0; i < initial_.size(); ++i) {
    if (track_of_[i] < 0) continue;
    const Track& tr = tracks_[track_of_[i]];
    // the last stored sample at or before k
    std::size_t offset = 0;
    for (std::size_t r = 0; r < tr.runs.size(); r += 2) {
      const std::uint32_t k0 = tr.runs[r], count = tr.runs[r + 1];
      if (k0 > k) break;
      const std::size_t j = std::min<std::size_t>(count - 1, k - k0);
      out[i] = tr.deg[offset + j];
      offset += count;
    }
  }
  return out;
}

}  // namespace core
}  // namespace domino_sim
