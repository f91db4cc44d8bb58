// The batched pair solver (pairContactBatch): its copies per instruction set and its lane
// widths give the same bits, and its results agree with the one-pair solver (pairContact,
// the scalar path) to rounding, in random touching and near poses of dominoes of several
// shapes. Pairs it does not batch (non-integer exponents, cold starts) are solved by the
// scalar path itself, bit for bit.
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
}

struct Shapes {
  const char* name;
  Superquadric A, B;
};

std::vector<Shapes> shapeSets() {
  return {{"[2 2 2]", Superquadric(kHalf, Vec3(2, 2, 2)), Superquadric(kHalf, Vec3(2, 2, 2))},
          {"[7 7 7]", Superquadric(kHalf, Vec3(7, 7, 7)), Superquadric(kHalf, Vec3(7, 7, 7))},
          {"[20 20 20]", Superquadric(kHalf, Vec3(20, 20, 20)),
           Superquadric(kHalf, Vec3(20, 20, 20))},
          {"[2 10 10] on [7 7 7], B larger", Superquadric(kHalf, Vec3(2, 10, 10)),
           Superquadric(1.3 * kHalf, Vec3(7, 7, 7))}};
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
    int same_iterations = 0, touching = 0;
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
