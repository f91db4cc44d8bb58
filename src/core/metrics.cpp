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
  return true;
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
  k_.assign(n, {});
  deg_.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    k_[i].push_back(0);
    deg_[i].push_back(deg[i]);
  }
  stored_ = n;
  mark_.assign(n, 0);
  noted_.clear();
  round_ = 1;
  for (const int i : awake) mark(i);
}

void TiltSeries::noteAwake(const std::vector<int>& awake) {
  for (const int i : awake) mark(i);
}

std::vector<float> TiltSeries::row(std::size_t k) const {
  std::vector<float> out(k_.size());
  for (std::size_t i = 0; i < k_.size(); ++i) {
    const auto& ks = k_[i];
    // the last stored sample at or before k
    const auto it = std::upper_bound(ks.begin(), ks.end(), static_cast<std::uint32_t>(k));
    out[i] = deg_[i][static_cast<std::size_t>(it - ks.begin()) - 1];
  }
  return out;
}

}  // namespace core
}  // namespace domino_sim
