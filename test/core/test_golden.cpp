// The paper row, bit for bit, against recorded trajectories: a regression test of the core's
// numerics. Any change to the last bits of a step shows here.
//
// Every state (position, orientation, velocity, angular velocity of every domino) is hashed
// every 0.1 s over the whole wave (1.5 s), and so are the whole contact event stream and the
// wave measurements.
//
// History: from the pipeline's landing until 2026-12-16 the row was bit-identical to the
// pair-window version of the core (commit f9cb4bc, candidate pairs (i, i+1) and (i, i+2) only,
// the file golden_pair_window.txt). On 2026-12-16 two intended numerical changes came in: the
// batched pair solver (pairContactBatch, pair_batch), which sums in its own order, and the
// support points' roots from pow()/cbrt() to intRoot. Each changes last bits and, the wave
// being chaotic, every hash; test/data/golden_paper_row.txt was recorded anew after checking
// that the physics had not changed: v_inf (and for intRoot the contact-onset times) at s = 1.0,
// 1.8, 2.6 over seeds agree with the earlier version within the seed scatter (BENCHMARKS.md,
// "Batched pair solves"; doc/kernels.md). Recorded anew later on 2026-12-16 for the geometry after
// the solve in the lanes (normal, overlap, point; floorContact summing in the lanes' order)
// and the cold start's continuation through integer exponents, after the same check (v_inf
// over seeds 1-8 at s = 1.0 / 1.8 / 2.6: 1.0582 / 0.9955 / 0.9509 m/s against 1.0574 /
// 0.9972 / 0.9490 before, sd 0.003-0.005 per run).
// Re-record (DOMINO_SIM_GOLDEN_RECORD=<file>) only for an intended change of the numerics,
// with such a check. The hashes assume IEEE doubles and Debian 12's g++ and libm with the
// project's flags (-O3, no -march=native): a different compiler or libm may legitimately
// change last bits, and the test then says so. The batched solver gives the same bits with
// every instruction set it dispatches to (test_pair_batch), so the CPU does not.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "domino_sim/core/world.h"

#ifndef DOMINO_SIM_SOURCE_DIR
#error "DOMINO_SIM_SOURCE_DIR must be defined"
#endif

using namespace domino_sim::core;

namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void mix(const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void mix(double v) { mix(&v, sizeof v); }
  void mix(const Vec3& v) { mix(v.data(), 3 * sizeof(double)); }
};

std::uint64_t bodyHash(const World& w) {
  Fnv f;
  const SimState& s = w.state();
  for (std::size_t i = 0; i < w.bodyCount(); ++i) {
    f.mix(s.x[i]);
    f.mix(s.q[i].coeffs().data(), 4 * sizeof(double));
    f.mix(s.v[i]);
    f.mix(s.w[i]);
  }
  return f.h;
}

void mixEvent(Fnv& f, const ContactEvent& e) {
  f.mix(&e.body_a, sizeof e.body_a);
  f.mix(&e.body_b, sizeof e.body_b);
  const auto kind = static_cast<std::uint8_t>(e.kind);
  f.mix(&kind, 1);
  for (double v : {e.time, e.overlap, e.normal_force, e.tangential_force, e.normal_speed,
                   e.height, e.duration})
    f.mix(v);
  f.mix(e.point);
  f.mix(e.normal);
}

std::uint64_t vectorHash(const std::vector<double>& v) {
  Fnv f;
  f.mix(v.data(), v.size() * sizeof(double));
  return f.h;
}

struct Case {
  const char* name;
  double spacing;
  IntegratorType integrator;
  bool sleep;
};

const Case kCases[] = {
    {"s1.0_ab3_sleep", 1.0, IntegratorType::kAB3, true},
    {"s1.8_ab3_sleep", 1.8, IntegratorType::kAB3, true},
    {"s2.6_ab3_sleep", 2.6, IntegratorType::kAB3, true},
    {"s1.8_ab3_nosleep", 1.8, IntegratorType::kAB3, false},
    {"s1.0_verlet_sleep", 1.0, IntegratorType::kVerlet, true},
    {"s1.8_verlet_sleep", 1.8, IntegratorType::kVerlet, true},
    {"s1.8_euler_sleep", 1.8, IntegratorType::kEuler, true},
    {"s2.6_euler_sleep", 2.6, IntegratorType::kEuler, true},
};

// "name key hash" lines: the state every 0.1 s, then events and metrics at the end
std::vector<std::string> record(const Case& c) {
  SimConfig cfg;  // the paper's row: 30 dominoes, [7 7 7], dt 5e-5 s, seed 1
  cfg.scene.spacing_ratio = c.spacing;
  cfg.solver.integrator = c.integrator;
  cfg.solver.sleep = c.sleep;
  World w(cfg);
  Fnv events;
  std::vector<std::string> out;
  char buf[128];
  const int steps_per_sample = 2000;  // 0.1 s
  for (int k = 1; k <= 15; ++k) {
    for (int j = 0; j < steps_per_sample; ++j) {
      if (!w.step()) return {std::string(c.name) + " error " + w.errorMessage()};
      for (const ContactEvent& e : w.events()) mixEvent(events, e);
      w.clearEvents();
    }
    std::snprintf(buf, sizeof buf, "%s state_t%.1f %016llx", c.name, 0.1 * k,
                  static_cast<unsigned long long>(bodyHash(w)));
    out.push_back(buf);
  }
  std::snprintf(buf, sizeof buf, "%s events %016llx", c.name,
                static_cast<unsigned long long>(events.h));
  out.push_back(buf);
  const WaveMetrics& m = w.metrics();
  for (const auto& kv : {std::make_pair("contact_times", &m.contact_times),
                         std::make_pair("contact_heights", &m.contact_heights),
                         std::make_pair("contact_speeds", &m.contact_speeds)}) {
    std::snprintf(buf, sizeof buf, "%s %s %016llx", c.name, kv.first,
                  static_cast<unsigned long long>(vectorHash(*kv.second)));
    out.push_back(buf);
  }
  std::snprintf(buf, sizeof buf, "%s front %d", c.name, m.front);
  out.push_back(buf);
  return out;
}

std::string goldenPath() {
  return std::string(DOMINO_SIM_SOURCE_DIR) + "/test/data/golden_paper_row.txt";
}

}  // namespace

TEST(Golden, PaperRowBitIdenticalToTheRecordedTrajectories) {
  if (const char* rec = std::getenv("DOMINO_SIM_GOLDEN_RECORD")) {
    std::ofstream out(rec);
    out << "# state hashes of the paper row, recorded by test/core/test_golden.cpp\n";
    for (const Case& c : kCases)
      for (const std::string& line : record(c)) out << line << "\n";
    GTEST_SKIP() << "recorded to " << rec;
  }
  std::ifstream in(goldenPath());
  ASSERT_TRUE(in) << goldenPath() << " is missing";
  std::map<std::string, std::string> golden;  // "name key" -> value
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string name, key, value;
    ls >> name >> key >> value;
    golden[name + " " + key] = value;
  }
  for (const Case& c : kCases) {
    int mismatches = 0;
    for (const std::string& got : record(c)) {
      std::istringstream ls(got);
      std::string name, key, value;
      ls >> name >> key >> value;
      const auto it = golden.find(name + " " + key);
      ASSERT_NE(it, golden.end()) << "no golden value for '" << name << " " << key << "'";
      if (it->second != value) ++mismatches;
      EXPECT_EQ(it->second, value)
          << name << " " << key << ": the trajectory differs from the recorded one "
          << "(if the compiler, libm or flags changed, re-record with DOMINO_SIM_GOLDEN_RECORD)";
      if (mismatches > 2) break;  // the first differences say where; the rest is noise
    }
  }
}
