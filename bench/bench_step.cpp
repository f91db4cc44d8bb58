// Google Benchmark targets for the DEM core. Results and the command that produced them
// are recorded in BENCHMARKS.md. Run: build/devel/lib/domino_sim/bench_step (or the path
// the build prints) with --benchmark_repetitions=5 on a quiet machine; compare ratios.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "domino_sim/core/contact.h"
#include "domino_sim/core/params.h"
#include "domino_sim/core/superquadric.h"
#include "domino_sim/core/world.h"

using namespace domino_sim::core;

namespace {

SimConfig paperConfig() {
  SimConfig c;  // defaults are the paper's scene
  return c;
}

// One step of the paper scene (30 dominoes, s = 1.8, [7 7 7], dt = 5e-5 s), averaged over a
// whole wave: the world is stepped from t = 0 to t_end and rebuilt, so every phase (all
// standing, the front moving, the row at rest) is in the mean.
// Steps a world of cfg from t = 0 to t_end, rebuilding it (untimed) whenever it gets there,
// so that the mean covers every phase of the wave.
void stepThroughWaves(benchmark::State& state, const SimConfig& cfg, double t_end) {
  const auto steps = static_cast<std::uint64_t>(std::llround(t_end / cfg.solver.dt));
  auto world = std::make_unique<World>(cfg);
  for (auto _ : state) {
    if (world->state().steps >= steps) {
      state.PauseTiming();
      world = std::make_unique<World>(cfg);
      state.ResumeTiming();
    }
    world->step();
    world->clearEvents();
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      cfg.solver.dt * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["awake"] = world->stats().awake;
}

// one step of the paper scene with these settings, averaged over whole waves
void paperSceneStep(benchmark::State& state, bool sleep, bool pair_batch, std::int64_t integrator) {
  SimConfig cfg = paperConfig();
  cfg.solver.sleep = sleep;
  cfg.solver.pair_batch = pair_batch;
  cfg.solver.integrator = static_cast<IntegratorType>(integrator);
  stepThroughWaves(state, cfg, cfg.run.t_end);
}

void BM_PaperSceneStep(benchmark::State& state) {
  paperSceneStep(state, state.range(0) != 0, true, state.range(1));
}
BENCHMARK(BM_PaperSceneStep)
    ->ArgsProduct({{0, 1}, {static_cast<int>(IntegratorType::kAB3),
                            static_cast<int>(IntegratorType::kVerlet),
                            static_cast<int>(IntegratorType::kEuler)}})
    ->ArgNames({"sleep", "integrator"})
    ->Unit(benchmark::kMicrosecond);

// The same, sleeping on, AB3, with the pair solves batched (the default) and one by one.
void BM_PaperSceneStepBatch(benchmark::State& state) {
  paperSceneStep(state, true, state.range(0) != 0, state.range(1));
}
BENCHMARK(BM_PaperSceneStepBatch)
    ->ArgsProduct({{0, 1}, {static_cast<int>(IntegratorType::kAB3),
                            static_cast<int>(IntegratorType::kVerlet)}})
    ->ArgNames({"batch", "integrator"})
    ->Unit(benchmark::kMicrosecond);

// One step of a row of N dominoes (s = 1.8, [7 7 7]), averaged over the first second, in
// which the wave runs through ~45 dominoes whatever N is: a step costs what its awake
// bodies cost, so the time per step should not grow with N (building the world is not
// timed). sleep:0 integrates every body every step, for comparison.
void BM_RowStep(benchmark::State& state) {
  SimConfig cfg = paperConfig();
  cfg.scene.count = static_cast<int>(state.range(0));
  cfg.solver.sleep = state.range(1) != 0;
  stepThroughWaves(state, cfg, 1.0);
}
BENCHMARK(BM_RowStep)
    ->ArgsProduct({{30, 3000, 100000}, {1}})
    ->Args({3000, 0})
    ->ArgNames({"count", "sleep"})
    ->Unit(benchmark::kMicrosecond);

// A whole paper-scene wave (1.5 s simulated), the number the real-time factor comes from.
void BM_PaperSceneWave(benchmark::State& state) {
  SimConfig cfg = paperConfig();
  cfg.solver.sleep = state.range(0) != 0;
  const auto steps = static_cast<std::uint64_t>(std::llround(cfg.run.t_end / cfg.solver.dt));
  for (auto _ : state) {
    World world(cfg);
    for (std::uint64_t k = 0; k < steps; ++k) {
      world.step();
      world.clearEvents();
    }
    benchmark::DoNotOptimize(world.state().x.data());
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(cfg.run.t_end * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperSceneWave)->Arg(0)->Arg(1)->ArgName("sleep")->Unit(benchmark::kMillisecond);

// The kernels for equal exponents [e e e] of the paper's domino (half lengths 3.85 x 10.95 x
// 21.6 mm), e = exp_x10 / 10: the integers 2, 4, 7, 10, 20 and the non-integers 7.3, 8.5
// (issue 7). Integer exponents take the pow()-free paths, non-integers pow().
void kernelExponents(benchmark::internal::Benchmark* b) {
  for (int e : {20, 40, 70, 100, 200, 73, 85}) b->Arg(e);
  b->ArgName("exp_x10");
}

Superquadric kernelShape(const benchmark::State& state) {
  const double e = static_cast<double>(state.range(0)) / 10.0;
  return Superquadric(Vec3(0.00385, 0.01095, 0.0216), Vec3(e, e, e));
}

// The touching pose of the pair kernels: a tilted by 0.35 rad (20 deg) about y leans on b,
// upright; b is placed so that a's top front edge (its support point along +x) overlaps b's
// back face by 0.2 mm, the depth of a typical contact of the wave.
void touchingPair(const Superquadric& s, Pose* a, Pose* b) {
  *a = Pose{Vec3(0.0, 0.0, 0.0216), Eigen::AngleAxisd(0.35, Vec3::UnitY()).toRotationMatrix()};
  *b = Pose{Vec3(0.0, 0.0, 0.0216), Mat3::Identity()};
  b->pos.x() = worldSupport(s, *a, Vec3::UnitX()).x() + s.half().x() - 2e-4;
}

// Two dominoes in edge-on-face contact, the pair moving a little each call (warm start).
void BM_PairContactWarm(benchmark::State& state) {
  const Superquadric s = kernelShape(state);
  Pose a, b;
  touchingPair(s, &a, &b);
  MidwayHistory hist;
  double phase = 0.0;
  for (auto _ : state) {
    phase += 1e-3;
    Pose bb = b;
    bb.pos.x() += 1e-5 * std::sin(phase);
    const ContactGeom g = pairContact(s, a, s, bb, hist);
    benchmark::DoNotOptimize(g.depth);
  }
}
BENCHMARK(BM_PairContactWarm)->Apply(kernelExponents);

// n pairs of the same touching pose (each its own warm start, its own small motion) solved
// together by pairContactBatch with instruction set isa (0 auto, 1 baseline SSE2, 2 AVX2,
// 3 AVX-512; an unsupported one falls back to the baseline), or (isa -1) one by one with
// pairContact: the time per pair is the reported time / n. [7 7 7].
void BM_PairContactBatch(benchmark::State& state) {
  const Superquadric s(Vec3(0.00385, 0.01095, 0.0216), Vec3(7, 7, 7));
  Pose a, b;
  touchingPair(s, &a, &b);
  const int n = static_cast<int>(state.range(0));
  const int isa = static_cast<int>(state.range(1));
  std::vector<MidwayHistory> hist(n);
  std::vector<PairJob> jobs(n);
  double phase = 0.0;
  for (auto _ : state) {
    phase += 1e-3;
    for (int k = 0; k < n; ++k) {
      Pose bb = b;
      bb.pos.x() += 1e-5 * std::sin(phase + k);
      jobs[k] = PairJob{&s, a, &s, bb, &hist[k], {}, {}};
    }
    if (isa < 0) {
      for (PairJob& j : jobs) j.geom = pairContact(s, j.pa, s, j.pb, *j.hist, &j.info);
    } else {
      pairContactBatch(jobs.data(), n, PairSolverOptions(), static_cast<PairBatchIsa>(isa));
    }
    benchmark::DoNotOptimize(jobs[0].geom.depth);
  }
  state.counters["pairs"] = n;
}
BENCHMARK(BM_PairContactBatch)->ArgsProduct({{1, 4, 8}, {-1, 1, 2, 3}})->ArgNames({"n", "isa"});

// A new pair, the same pose: continuation from ellipsoids (no history).
void BM_PairContactCold(benchmark::State& state) {
  const Superquadric s = kernelShape(state);
  Pose a, b;
  touchingPair(s, &a, &b);
  for (auto _ : state) {
    MidwayHistory hist;
    const ContactGeom g = pairContact(s, a, s, b, hist);
    benchmark::DoNotOptimize(g.depth);
  }
}
BENCHMARK(BM_PairContactCold)->Apply(kernelExponents);

// Floor contact from the closed-form support point: the domino rocking about 0.2 rad, over
// 256 precomputed poses (so that the time is the kernel's, not the rotation's sin and cos).
void BM_FloorContact(benchmark::State& state) {
  const Superquadric s = kernelShape(state);
  std::vector<Pose> poses;
  for (int i = 0; i < 256; ++i)
    poses.push_back(Pose{Vec3(0.0, 0.0, 0.0216),
                         Eigen::AngleAxisd(0.2 + 0.01 * std::sin(0.1 * i), Vec3::UnitY()).toRotationMatrix()});
  std::size_t i = 0;
  for (auto _ : state) {
    const ContactGeom g = floorContact(s, poses[i]);
    benchmark::DoNotOptimize(g.depth);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_FloorContact)->Apply(kernelExponents);

// n floor contacts of one shape (the poses of BM_FloorContact) together by floorContactBatch
// with instruction set isa (as BM_PairContactBatch: 0 auto, 1 baseline SSE2, 2 AVX2,
// 3 AVX-512), or (isa -1) one by one with floorContact; ns_per_body: the time per body (s).
void BM_FloorContactBatch(benchmark::State& state) {
  const Superquadric s(Vec3(0.00385, 0.01095, 0.0216), Vec3(7, 7, 7));
  const int n = static_cast<int>(state.range(0));
  const int isa = static_cast<int>(state.range(1));
  std::vector<FloorJob> jobs(n);
  for (int i = 0; i < n; ++i) {
    jobs[i].s = &s;
    jobs[i].p = Pose{Vec3(0.0, 0.0, 0.0216),
                     Eigen::AngleAxisd(0.2 + 0.01 * std::sin(0.1 * i), Vec3::UnitY()).toRotationMatrix()};
  }
  for (auto _ : state) {
    if (isa < 0) {
      for (FloorJob& j : jobs) j.geom = floorContact(s, j.p);
    } else {
      floorContactBatch(jobs.data(), n, static_cast<PairBatchIsa>(isa));
    }
    benchmark::DoNotOptimize(jobs[0].geom.depth);
  }
  state.counters["ns_per_body"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_FloorContactBatch)->ArgsProduct({{1, 8, 11}, {-1, 1, 2, 3}})->ArgNames({"n", "isa"});

// One support point (body frame) over 256 precomputed random unit directions: the closed form
// and its roots, nothing else.
void BM_Support(benchmark::State& state) {
  const Superquadric s = kernelShape(state);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Vec3> dirs;
  for (int i = 0; i < 256; ++i) dirs.push_back(Vec3(n(rng), n(rng), n(rng)).normalized());
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3 p = s.support(dirs[i]);
    benchmark::DoNotOptimize(p.data());
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_Support)->Apply(kernelExponents);

// ---------------------------------------------------------------------------------------------
// k-th roots: intRoot against std::pow(w, 1/k), cbrt and the sqrt/cbrt forms the support point
// used before. Inputs: 4096 w log-uniform in [1e-8, 1) with random mantissas (the support
// points' w = |d_i| a_i and their weighted sums lie there). "Throughput": independent calls,
// one per iteration; "Latency": each call's argument depends on the previous result (through
// w + 1e-300 y, which does not change w), so the time is the dependency chain.

const std::vector<double>& rootInputs() {
  static const std::vector<double> w = [] {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> lg(-8.0, 0.0), mant(1.0, 2.0);
    std::vector<double> v(4096);
    for (double& x : v) x = std::exp2(std::floor(lg(rng) * 3.3219280948873622)) * mant(rng);
    return v;
  }();
  return w;
}

template <class F>
void rootThroughput(benchmark::State& state, F f) {
  const std::vector<double>& w = rootInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(w[i]));
    i = (i + 1) & 4095;
  }
}

template <class F>
void rootLatency(benchmark::State& state, F f) {
  const std::vector<double>& w = rootInputs();
  std::size_t i = 0;
  double y = 0.0;
  for (auto _ : state) {
    y = f(w[i] + 1e-300 * y);
    i = (i + 1) & 4095;
  }
  benchmark::DoNotOptimize(y);
}

void rootArgs(benchmark::internal::Benchmark* b) {
  for (int k : {2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 16, 19, 20, 32, 64}) b->Arg(k);
  b->ArgName("k");
}

void BM_Root(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  rootThroughput(state, [k](double w) { return intRoot(w, k); });
}
BENCHMARK(BM_Root)->Apply(rootArgs);

void BM_RootTablePath(benchmark::State& state) {  // the table path also for k = 2
  const int k = static_cast<int>(state.range(0));
  rootThroughput(state, [k](double w) { return detail::intRootTablePath(w, k); });
}
BENCHMARK(BM_RootTablePath)->Arg(2)->Arg(6)->Arg(7)->ArgName("k");

void BM_PowRoot(benchmark::State& state) {
  const double inv_k = 1.0 / static_cast<double>(state.range(0));
  rootThroughput(state, [inv_k](double w) { return std::pow(w, inv_k); });
}
BENCHMARK(BM_PowRoot)->Apply(rootArgs);

void BM_Cbrt(benchmark::State& state) { rootThroughput(state, [](double w) { return std::cbrt(w); }); }
BENCHMARK(BM_Cbrt);
void BM_SqrtCbrt(benchmark::State& state) {  // the old 6th root
  rootThroughput(state, [](double w) { return std::sqrt(std::cbrt(w)); });
}
BENCHMARK(BM_SqrtCbrt);
void BM_Sqrt(benchmark::State& state) { rootThroughput(state, [](double w) { return std::sqrt(w); }); }
BENCHMARK(BM_Sqrt);
void BM_SqrtSqrt(benchmark::State& state) {  // the old 4th root
  rootThroughput(state, [](double w) { return std::sqrt(std::sqrt(w)); });
}
BENCHMARK(BM_SqrtSqrt);

void BM_RootLatency(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  rootLatency(state, [k](double w) { return intRoot(w, k); });
}
BENCHMARK(BM_RootLatency)->Arg(3)->Arg(4)->Arg(6)->Arg(7)->Arg(20)->ArgName("k");
void BM_PowRootLatency(benchmark::State& state) {
  const double inv_k = 1.0 / static_cast<double>(state.range(0));
  rootLatency(state, [inv_k](double w) { return std::pow(w, inv_k); });
}
BENCHMARK(BM_PowRootLatency)->Arg(3)->Arg(4)->Arg(6)->Arg(7)->Arg(20)->ArgName("k");
void BM_CbrtLatency(benchmark::State& state) { rootLatency(state, [](double w) { return std::cbrt(w); }); }
BENCHMARK(BM_CbrtLatency);
void BM_SqrtSqrtLatency(benchmark::State& state) {
  rootLatency(state, [](double w) { return std::sqrt(std::sqrt(w)); });
}
BENCHMARK(BM_SqrtSqrtLatency);

}  // namespace

BENCHMARK_MAIN();
