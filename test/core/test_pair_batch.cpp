// The batched pair solver (pairContactBatch): its copies per instruction set and its lane
// widths give the same bits, and its results agree with the one-pair solver (pairContact,
// the scalar path) to rounding, in random touching and near poses of dominoes of several
// shapes. Pairs it does not batch (non-integer exponents, cold starts) are solved by the
// scalar path itself, bit for bit. The batched floor contacts (floorContactBatch) are
// floorContact's bits, in every instruction set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "domino_sim/core/contact.h"
#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::rotY;

namespace {

const Vec3 kHalf(0.00385, 0.01095, 0.0216);

struct Case {
  Pose pa, pb;
  MidwayHistory hist;  // warm start from a solve at a slightly different pose
};

// n pairs of dominoes A (tilted, leaning) and B (near upright, yawed, offset), each touching
// or within a fraction of a millimetre, with the warm start a solve one small step earlier
std::vector<Case> makeCases(const Superquadric& A, const Superquadric& B, int n,
                            std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Case> out;
  while (static_cast<int>(out.size()) < n) {
    Case c;
    const double tilt = 0.05 + 0.9 * u(rng), tilt_b = 0.3 * u(rng) - 0.1;
    const double yaw = 0.2 * (u(rng) - 0.5), dy = 0.008 * (u(rng) - 0.5);
    c.pa = Pose{Vec3::Zero(), rotY(tilt)};
    const Mat3 Rb = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix() * rotY(tilt_b);
    const Vec3 nb = Rb * Vec3::UnitX();
    const Vec3 tip = worldSupport(A, c.pa, nb);
    const Vec3 back = worldSupport(B, Pose{Vec3::Zero(), Rb}, -nb);
    const double gap = 4e-4 * (u(rng) - 0.7);  // from 0.28 mm overlap to 0.12 mm apart
    c.pb = Pose{tip - back + nb * gap + Vec3(0.0, dy, -0.3 * A.half().z()), Rb};
    // two earlier solves at poses one and two small steps back
    const Vec3 step(2e-6 * (u(rng) - 0.5), 2e-6 * (u(rng) - 0.5), 2e-6 * (u(rng) - 0.5));
    for (int k = 2; k >= 1; --k) {
      Pose back_pose = c.pb;
      back_pose.pos -= k * step;
      pairContact(A, c.pa, B, back_pose, c.hist);
    }
    if (c.hist.count == 2) out.push_back(c);
  }
  return out;
}

std::vector<PairJob> jobsOf(const Superquadric& A, const Superquadric& B,
                            std::vector<Case>& cases) {
  std::vector<PairJob> jobs(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i)
    jobs[i] = PairJob{&A, cases[i].pa, &B, cases[i].pb, &cases[i].hist, {}, {}};
  return jobs;
}

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 24) == 0; }

void expectSameBits(const PairJob& x, const PairJob& y, const char* what, std::size_t i) {
  EXPECT_TRUE(std::memcmp(&x.geom.depth, &y.geom.depth, 8) == 0) << what << " pair " << i;
  EXPECT_TRUE(sameBits(x.geom.normal, y.geom.normal)) << what << " pair " << i;
  EXPECT_TRUE(sameBits(x.geom.point, y.geom.point)) << what << " pair " << i;
  EXPECT_TRUE(sameBits(x.hist->x[0], y.hist->x[0])) << what << " pair " << i;
  EXPECT_TRUE(std::memcmp(&x.hist->mu[0], &y.hist->mu[0], 8) == 0) << what << " pair " << i;
  EXPECT_EQ(x.info.iterations, y.info.iterations) << what << " pair " << i;
  EXPECT_EQ(x.info.cold, y.info.cold) << what << " pair " << i;
  EXPECT_EQ(x.info.lanes, y.info.lanes) << what << " pair " << i;
}

struct Shapes {
  const char* name;
  Superquadric A, B;
  bool lane_geometry;  ///< equal exponents on both: the geometry is computed in the lanes too
};

std::vector<Shapes> shapeSets() {
  return {{"[2 2 2]", Superquadric(kHalf, Vec3(2, 2, 2)), Superquadric(kHalf, Vec3(2, 2, 2)), true},
          {"[7 7 7]", Superquadric(kHalf, Vec3(7, 7, 7)), Superquadric(kHalf, Vec3(7, 7, 7)), true},
          {"[20 20 20]", Superquadric(kHalf, Vec3(20, 20, 20)),
           Superquadric(kHalf, Vec3(20, 20, 20)), true},
          {"[3 3 3] on [4 4 4], B larger", Superquadric(kHalf, Vec3(3, 3, 3)),
           Superquadric(1.3 * kHalf, Vec3(4, 4, 4)), true},
          {"[2 10 10] on [7 7 7], B larger", Superquadric(kHalf, Vec3(2, 10, 10)),
           Superquadric(1.3 * kHalf, Vec3(7, 7, 7)), false}};
}

}  // namespace

TEST(PairBatch, EveryInstructionSetAndWidthGivesTheSameBits) {
  const int n = 29;  // groups of 8, 8, 8 and 5; and one by one
  for (const Shapes& s : shapeSets()) {
    const std::vector<Case> base = makeCases(s.A, s.B, n, 11);
    std::vector<Case> ref_cases = base;
    std::vector<PairJob> ref = jobsOf(s.A, s.B, ref_cases);
    pairContactBatch(ref.data(), n, PairSolverOptions(), PairBatchIsa::kBaseline);
    int isas = 0;
    for (PairBatchIsa isa : {PairBatchIsa::kAvx2, PairBatchIsa::kAvx512, PairBatchIsa::kAuto}) {
      if (!pairBatchIsaSupported(isa)) continue;
      ++isas;
      std::vector<Case> c = base;
      std::vector<PairJob> jobs = jobsOf(s.A, s.B, c);
      pairContactBatch(jobs.data(), n, PairSolverOptions(), isa);
      for (int i = 0; i < n; ++i) expectSameBits(jobs[i], ref[i], pairBatchIsaName(isa), i);
    }
    // widths 1, 2 and 4 (groups of 1, 2, 3, 4 pairs)
    for (int group : {1, 2, 3, 4}) {
      std::vector<Case> c = base;
      std::vector<PairJob> jobs = jobsOf(s.A, s.B, c);
      for (int i = 0; i < n; i += group) pairContactBatch(jobs.data() + i, std::min(group, n - i));
      for (int i = 0; i < n; ++i) expectSameBits(jobs[i], ref[i], "group", i);
    }
    std::printf("%s: %d wider instruction sets checked (auto: %s)\n", s.name, isas,
                pairBatchIsaName());
  }
}

TEST(PairBatch, AgreesWithTheOnePairSolverToRounding) {
  const int n = 200;
  for (const Shapes& s : shapeSets()) {
    std::vector<Case> base = makeCases(s.A, s.B, n, 12);
    std::vector<Case> c = base;
    std::vector<PairJob> jobs = jobsOf(s.A, s.B, c);
    pairContactBatch(jobs.data(), n);
    double worst_depth = 0.0, worst_normal = 0.0, worst_point = 0.0;
    int same_iterations = 0, touching = 0, lanes = 0;
    for (int i = 0; i < n; ++i) {
      MidwayHistory h = base[i].hist;
      SolveInfo info;
      const ContactGeom g = pairContact(s.A, base[i].pa, s.B, base[i].pb, h, &info);
      ASSERT_TRUE(info.converged && jobs[i].info.converged) << s.name << " pair " << i;
      EXPECT_FALSE(jobs[i].info.cold) << s.name << " pair " << i;
      touching += g.depth > 0.0;
      worst_depth = std::max(worst_depth, std::abs(jobs[i].geom.depth - g.depth));
      worst_normal = std::max(worst_normal, (jobs[i].geom.normal - g.normal).norm());
      worst_point = std::max(worst_point, (jobs[i].geom.point - g.point).norm());
      same_iterations += jobs[i].info.iterations == info.iterations;
      lanes += jobs[i].info.lanes;
      EXPECT_FALSE(info.lanes);
    }
    std::printf("%s: %d of %d touching; largest differences: depth %.3g m, normal %.3g rad, "
                "point %.3g m; same iteration count in %d\n",
                s.name, touching, n, worst_depth, worst_normal, worst_point, same_iterations);
    // the cases are a mix of touching and apart pairs
    EXPECT_GT(touching, n / 4) << s.name;
    EXPECT_LT(touching, 3 * n / 4) << s.name;
    // the two sum in different orders and the lanes take reciprocals: the last bits differ
    // (measured: depth <= 4e-18 m, normal <= 2.4e-15 rad, point <= 1.8e-15 m); a different
    // Newton iteration count would show as differences of ~1e-12 and more
    EXPECT_LT(worst_depth, 1e-16) << s.name;
    EXPECT_LT(worst_normal, 1e-13) << s.name;
    EXPECT_LT(worst_point, 1e-13) << s.name;
    EXPECT_EQ(same_iterations, n) << s.name;
    EXPECT_EQ(lanes, s.lane_geometry ? n : 0) << s.name << ": geometry from the lanes";
  }
}

TEST(PairBatch, RefinementAndLineOverlapStartFromTheLanesGeometry) {
  // overlap_model least (descent to the penetration depth) and line: finishPair works on the
  // lanes' normal, overlap and support points, and agrees with pairContact as the plain
  // geometry does; where the descent does not take over, the geometry is the plain one, bit
  // for bit (so least gives the support model's wave wherever it keeps the midway normal)
  const Superquadric S(kHalf, Vec3(7, 7, 7));
  for (const bool line : {false, true}) {
    PairSolverOptions opt;
    if (line) opt.line_overlap = true; else opt.refine_iterations = 30;
    const int n = 60;
    std::vector<Case> base = makeCases(S, S, n, 15);
    std::vector<Case> c = base, p = base;
    std::vector<PairJob> jobs = jobsOf(S, S, c), plain = jobsOf(S, S, p);
    pairContactBatch(jobs.data(), n, opt);
    pairContactBatch(plain.data(), n);
    double worst_depth = 0.0, worst_point = 0.0;
    int refined = 0;
    for (int i = 0; i < n; ++i) {
      MidwayHistory h = base[i].hist;
      SolveInfo info;
      const ContactGeom g = pairContact(S, base[i].pa, S, base[i].pb, h, &info, opt);
      EXPECT_TRUE(jobs[i].info.lanes) << i;
      EXPECT_EQ(jobs[i].info.refined, info.refined) << i;
      refined += info.refined;
      worst_depth = std::max(worst_depth, std::abs(jobs[i].geom.depth - g.depth));
      worst_point = std::max(worst_point, (jobs[i].geom.point - g.point).norm());
      if (!jobs[i].info.refined) {
        EXPECT_TRUE(sameBits(jobs[i].geom.point, plain[i].geom.point)) << i;
        EXPECT_TRUE(sameBits(jobs[i].geom.normal, plain[i].geom.normal)) << i;
        if (!line) EXPECT_TRUE(std::memcmp(&jobs[i].geom.depth, &plain[i].geom.depth, 8) == 0) << i;
      }
    }
    std::printf("%s: %d of %d refined; largest differences against pairContact: depth %.3g m, "
                "point %.3g m\n", line ? "line" : "least", refined, n, worst_depth, worst_point);
    EXPECT_LT(worst_depth, 1e-16);
    EXPECT_LT(worst_point, 1e-13);
  }
}

TEST(PairBatch, BatchedFloorContactsAreFloorContactsBitForBit) {
  // random poses over a tilt of 0 to 90 degrees and any yaw, lifted so that some touch;
  // runs of one shape (lanes of 4 to 8, shorter runs one by one), shapes of other exponents between them (non-integer,
  // unequal: one by one), in every instruction set
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<Superquadric> shapes = {
      Superquadric(kHalf, Vec3(2, 2, 2)), Superquadric(kHalf, Vec3(3, 3, 3)),
      Superquadric(kHalf, Vec3(7, 7, 7)), Superquadric(kHalf, Vec3(20, 20, 20)),
      Superquadric(kHalf, Vec3(7.3, 7.3, 7.3)), Superquadric(kHalf, Vec3(2, 10, 10))};
  std::vector<FloorJob> jobs;
  for (int run = 0; run < 40; ++run) {
    const Superquadric* s = &shapes[run % shapes.size()];
    const int len = 1 + static_cast<int>(u(rng) * 11);  // 1 to 11: lanes of 8 and the rest
    for (int k = 0; k < len; ++k) {
      FloorJob j;
      j.s = s;
      const Mat3 R = (Eigen::AngleAxisd(2 * M_PI * u(rng), Vec3::UnitZ()) *
                      Eigen::AngleAxisd(0.5 * M_PI * u(rng), Vec3::UnitY()) *
                      Eigen::AngleAxisd(0.3 * (u(rng) - 0.5), Vec3::UnitX()))
                         .toRotationMatrix();
      j.p = Pose{Vec3(u(rng) - 0.5, u(rng) - 0.5, 0.0), R};
      j.p.pos.z() = -floorContact(*s, j.p).depth + 4e-4 * (u(rng) - 0.5);
      jobs.push_back(j);
    }
  }
  // an axis-aligned pose (support directions with zero components) in a run too
  jobs[1].p.R = Mat3::Identity();
  int touching = 0;
  for (const FloorJob& j : jobs) touching += floorContact(*j.s, j.p).depth > 0.0;
  EXPECT_GT(touching, static_cast<int>(jobs.size()) / 4);
  for (PairBatchIsa isa : {PairBatchIsa::kBaseline, PairBatchIsa::kAvx2, PairBatchIsa::kAvx512}) {
    if (!pairBatchIsaSupported(isa)) continue;
    std::vector<FloorJob> b = jobs;
    floorContactBatch(b.data(), static_cast<int>(b.size()), isa);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const ContactGeom g = floorContact(*b[i].s, b[i].p);
      EXPECT_TRUE(std::memcmp(&b[i].geom.depth, &g.depth, 8) == 0) << pairBatchIsaName(isa) << " " << i;
      EXPECT_TRUE(sameBits(b[i].geom.point, g.point)) << pairBatchIsaName(isa) << " " << i;
      EXPECT_TRUE(sameBits(b[i].geom.normal, g.normal)) << pairBatchIsaName(isa) << " " << i;
    }
  }
}

TEST(PairBatch, PairsItDoesNotBatchAreTheScalarPathsBitForBit) {
  // non-integer exponents (pow), and cold starts (no history: continuation)
  const Superquadric A(kHalf, Vec3(7.3, 7.3, 7.3)), I(kHalf, Vec3(7, 7, 7));
  std::vector<Case> warm = makeCases(A, A, 12, 13);
  std::vector<Case> cold = makeCases(I, I, 12, 14);
  for (Case& c : cold) c.hist.reset();
  for (std::vector<Case>* set : {&warm, &cold}) {
    const Superquadric& S = set == &warm ? A : I;
    std::vector<Case> c = *set;
    std::vector<PairJob> jobs = jobsOf(S, S, c);
    pairContactBatch(jobs.data(), static_cast<int>(jobs.size()));
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      MidwayHistory h = (*set)[i].hist;
      PairJob one{&S, (*set)[i].pa, &S, (*set)[i].pb, &h, {}, {}};
      one.geom = pairContact(S, one.pa, S, one.pb, h, &one.info);
      expectSameBits(jobs[i], one, set == &warm ? "7.3" : "cold", i);
    }
  }
}

TEST(PairBatch, ThePaperWaveIsTheSameWaveWithAndWithoutBatching) {
  // not bit for bit (rounding differs, and the wave is chaotic in detail), but the same
  // physics: every domino falls, in order, at the same speed to within the seed scatter
  double v[2];
  for (int b = 0; b < 2; ++b) {
    SimConfig cfg;
    cfg.solver.pair_batch = b == 1;
    World w(cfg);
    while (w.time() < 1.5 && w.step()) w.clearEvents();
    ASSERT_EQ(w.status(), WorldStatus::kRunning) << w.errorMessage();
    EXPECT_EQ(w.metrics().front, 30) << "batch " << b;
    v[b] = intrinsicSpeed(waveSpeeds(w.metrics().contact_times, w.scene().pitch));
    EXPECT_EQ(w.stats().fallbacks, 0u) << "batch " << b;
  }
  std::printf("v_inf: one by one %.5f m/s, batched %.5f m/s\n", v[0], v[1]);
  EXPECT_NEAR(v[1], v[0], 0.01 * v[0]);  // single runs of one seed scatter by ~0.3% (sd)
}
