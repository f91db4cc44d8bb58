// The largest rise of the energy after the wave, per seed (doc/accuracy.md, "Hard cases"):
// the bodies' energy KE + PE and the model's, KE + PE + the contact springs'
// (World::elasticEnergy), each against its lowest value before it, every step from --from to
// --to seconds of the paper row (the measure of test_hard_cases' sixty-second run).
//
//   energy_rise [--seeds 1-8] [--from 2] [--to 60] [key=value ...]   (domino_run's keys)
//
// Prints a markdown table: per seed the largest rise of each, the time it peaks and the time of
// the low it rose from, and the last time a body was awake. ~1 s of CPU a seed at the defaults.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "domino_sim/core/params.h"
#include "domino_sim/core/world.h"

using namespace domino_sim::core;

namespace {

/// The largest rise of a series over its running minimum, and when.
struct Rise {
  double low = 0.0, low_t = 0.0;
  double rise = 0.0, peak_t = 0.0, from_t = 0.0;
  bool started = false;
  void add(double e, double t) {
    if (!started) {
      low = e;
      low_t = t;
      started = true;
    }
    if (e - low > rise) {
      rise = e - low;
      peak_t = t;
      from_t = low_t;
    }
    if (e < low) {
      low = e;
      low_t = t;
    }
  }
};

std::vector<std::uint64_t> seedList(const std::string& s) {
  std::vector<std::uint64_t> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    const std::size_t comma = s.find(',', pos);
    const std::string item = s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const std::size_t dash = item.find('-');
    const std::uint64_t a = std::strtoull(item.c_str(), nullptr, 10);
    const std::uint64_t b = dash == std::string::npos ? a : std::strtoull(item.c_str() + dash + 1, nullptr, 10);
    for (std::uint64_t k = a; k <= b; ++k) out.push_back(k);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string seeds = "1-8";
  double from = 2.0, to = 60.0;
  SimConfig base;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    if (a[0] != '-' && eq != std::string::npos) {
      const std::string err = setParamText(base, a.substr(0, eq), a.substr(eq + 1));
      if (!err.empty()) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 2;
      }
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", a.c_str());
      return 2;
    }
    const char* v = argv[++i];
    if (a == "--seeds") seeds = v;
    else if (a == "--from") from = std::atof(v);
    else if (a == "--to") to = std::atof(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("| seed | KE+PE rise (J) | at (s) | from (s) | KE+PE+elastic rise (J) | at (s) | from (s) | last awake (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const std::uint64_t seed : seedList(seeds)) {
    SimConfig cfg = base;
    cfg.scene.seed = seed;
    World w(cfg);
    while (w.time() < from - 0.5 * cfg.solver.dt)
      if (!w.step()) break;
    Rise bodies, total;
    double last_awake = -1.0;  // no body awake after --from
    auto sample = [&] {
      const double e = w.kineticEnergy() + w.potentialEnergy();
      bodies.add(e, w.time());
      total.add(e + w.elasticEnergy(), w.time());
      if (!w.awakeBodies().empty()) last_awake = w.time();
    };
    sample();
    while (w.status() == WorldStatus::kRunning && w.time() < to - 1e-12 && w.step()) sample();
    if (w.status() != WorldStatus::kRunning) {
      std::printf("| %llu | error: %s |\n", static_cast<unsigned long long>(seed), w.errorMessage().c_str());
      continue;
    }
    char awake[32] = "none";
    if (last_awake >= 0.0) std::snprintf(awake, sizeof awake, "%.3f", last_awake);
    auto when = [](const Rise& r) {
      char buf[48] = "- | -";
      if (r.rise > 0.0) std::snprintf(buf, sizeof buf, "%.4f | %.4f", r.peak_t, r.from_t);
      return std::string(buf);
    };
    std::printf("| %llu | %.3g | %s | %.3g | %s | %s |\n", static_cast<unsigned long long>(seed),
                bodies.rise, when(bodies).c_str(), total.rise, when(total).c_str(), awake);
    std::fflush(stdout);
  }
  return 0;
}
