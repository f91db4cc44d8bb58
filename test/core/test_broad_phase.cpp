// Broad phase: the grid reports exactly the overlapping boxes, and in a running World the
// contact cache holds exactly the pairs an all-pairs box test finds, on random layouts
// (rows, piles, random poses), so a domino falling sideways or onto a far neighbour is found.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "domino_sim/core/broad_phase.h"
#include "domino_sim/core/world.h"
#include "sim_test_context.h"

using namespace domino_sim::core;
using domino_sim::test::shapeDef;

namespace {

using PairSet = std::set<std::pair<int, int>>;

Aabb randomBox(Rng& rng, double extent, double size) {
  const Vec3 c((rng.uniform() - 0.5) * extent, (rng.uniform() - 0.5) * extent, rng.uniform() * 0.1);
  // mostly small boxes, a few large ones (spanning many cells or more than the grid keeps)
  const double s = rng.uniform() < 0.05 ? size * (5.0 + 60.0 * rng.uniform()) : size * (0.2 + rng.uniform());
  const Vec3 h(s * (0.2 + rng.uniform()), s * (0.2 + rng.uniform()), s * (0.2 + rng.uniform()));
  return {c - h, c + h};
}

Quat randomRotation(Rng& rng) {
  Quat q(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
  return q.normalized();
}

// The layouts: a row with a sideways push, a pile dropped from layers, random poses.
struct Layout {
  const char* name;
  SimConfig cfg;
  Scene scene;
};

std::vector<Layout> layouts(std::uint64_t seed) {
  std::vector<Layout> out;
  Rng rng(seed);
  {
    SimConfig cfg;
    cfg.scene.count = 24;
    cfg.scene.spacing_ratio = 0.6 + 2.0 * rng.uniform();
    cfg.scene.seed = seed;
    Scene sc = dominoRow(cfg);
    // domino 10 falls sideways across the row's neighbours
    const Vec3 w(12.0, 0.0, 3.0);
    sc.bodies[9].w = w;
    out.push_back({"row", cfg, sc});
  }
  {
    SimConfig cfg;
    Scene sc;
    sc.shapes.push_back({dominoShape(cfg.domino), dominoMass(cfg.domino)});
    sc.pitch = 0.0;
    // 3 layers of 3 x 3 in 5 cm cells, randomly turned: they tumble onto each other
    for (int layer = 0; layer < 3; ++layer)
      for (int ix = 0; ix < 3; ++ix)
        for (int iy = 0; iy < 3; ++iy) {
          BodyInit b;
          b.x = Vec3(0.05 * ix + 0.02 * layer + 0.004 * rng.uniform(),
                     0.05 * iy + 0.02 * layer + 0.004 * rng.uniform(), 0.03 + 0.055 * layer);
          b.q = randomRotation(rng);
          sc.bodies.push_back(b);
        }
    out.push_back({"pile", cfg, sc});
  }
  {
    SimConfig cfg;
    Scene sc;
    sc.shapes.push_back({dominoShape(cfg.domino), dominoMass(cfg.domino)});
    sc.shapes.push_back(shapeDef(Vec3(0.008, 0.02, 0.04), Vec3(4.0, 4.0, 4.0), 631.0));
    // standing at random places and yaws, some thrown
    const double z0 = 0.0216 - staticFloorOverlap(cfg, sc.shapes[0].mass.mass);
    while (sc.bodies.size() < 20) {
      BodyInit b;
      b.shape = sc.bodies.size() % 5 == 0 ? 1 : 0;
      b.x = Vec3(0.35 * rng.uniform(), 0.35 * rng.uniform(), b.shape ? 0.0405 : z0);
      bool free = true;
      for (const BodyInit& o : sc.bodies) free &= (o.x - b.x).head<2>().norm() > 0.06;
      if (!free) continue;
      b.q = Quat(Eigen::AngleAxisd(2.0 * M_PI * rng.uniform(), Vec3::UnitZ()));
      if (rng.uniform() < 0.4) {
        b.v = Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, 0.3 * rng.uniform());
        b.w = Vec3(20.0 * (rng.uniform() - 0.5), 20.0 * (rng.uniform() - 0.5), 5.0 * rng.uniform());
      }
      sc.bodies.push_back(b);
    }
    out.push_back({"random poses", cfg, sc});
  }
  return out;
}

PairSet cached(const World& w) {
  const auto v = w.cachedPairs();
  return PairSet(v.begin(), v.end());
}

}  // namespace

TEST(BroadPhase, GridReportsExactlyTheOverlappingBoxes) {
  Rng rng(3);
  const int n = 300;
  const double cell = 0.05;
  BroadPhase bp;
  bp.reset(cell, n);
  std::vector<Aabb> boxes(n);
  for (int i = 0; i < n; ++i) bp.setFatBox(i, boxes[i] = randomBox(rng, 2.0, cell));
  for (int round = 0; round < 20; ++round) {
    for (int i = 0; i < n; ++i) {
      std::set<int> got;
      bp.query(i, [&](int j) { got.insert(j); });
      std::set<int> want;
      for (int j = 0; j < n; ++j)
        if (j != i && boxes[i].overlaps(boxes[j])) want.insert(j);
      ASSERT_EQ(got, want) << "round " << round << ", body " << i;
    }
    // move a third of them: small steps, jumps across the grid, and size changes
    for (int i = 0; i < n; ++i) {
      if (rng.uniform() > 0.33) continue;
      if (rng.uniform() < 0.7) {
        const Vec3 d = 0.02 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
        boxes[i] = {boxes[i].lo + d, boxes[i].hi + d};
      } else {
        boxes[i] = randomBox(rng, 2.0, cell);
      }
      bp.setFatBox(i, boxes[i]);
    }
  }
  EXPECT_GT(bp.cellCount(), 100u);
}

TEST(BroadPhase, OrientedBoxBoundsContainTheBox) {
  Rng rng(5);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 half(0.01 + 0.02 * rng.uniform(), 0.01 + 0.02 * rng.uniform(), 0.01 + 0.02 * rng.uniform());
    const Pose p{Vec3(rng.uniform(), rng.uniform(), rng.uniform()), randomRotation(rng).toRotationMatrix()};
    const Aabb b = orientedBoxBounds(half, p, 0.0);
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z());
      const Vec3 x = p.pos + p.R * corner;
      for (int a = 0; a < 3; ++a) {
        EXPECT_LE(b.lo[a], x[a] + 1e-15);
        EXPECT_GE(b.hi[a], x[a] - 1e-15);
      }
    }
  }
}

// After every step the cache holds exactly the pairs whose broad-phase boxes overlap (an
// all-pairs test), and every pair whose narrow-phase boxes overlapped at the start of the
// step (an all-pairs oriented-box test, what the pair window used to restrict) was in it.
TEST(BroadPhase, CacheEqualsAllPairsBoxTestOnRandomLayouts) {
  int narrow_pairs = 0, far_pairs = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (const Layout& lay : layouts(seed)) {
      World w(lay.cfg, lay.scene);
      const int n = static_cast<int>(w.bodyCount());
      const double margin = w.model().box_margin;
      for (int s = 0; s < 2400; ++s) {
        const SimState before = w.state();
        ASSERT_TRUE(w.step()) << lay.name << ": " << w.errorMessage();
        if (s < 2 || s % 40 != 0) continue;
        const PairSet got = cached(w);
        PairSet want;
        for (int i = 0; i < n; ++i)
          for (int j = i + 1; j < n; ++j)
            if (w.broadPhase().fatBox(i).overlaps(w.broadPhase().fatBox(j))) want.insert({i, j});
        ASSERT_EQ(got, want) << lay.name << " seed " << seed << " step " << s;
        for (int i = 0; i < n; ++i)
          for (int j = i + 1; j < n; ++j) {
            const Pose pi{before.x[i], before.q[i].toRotationMatrix()};
            const Pose pj{before.x[j], before.q[j].toRotationMatrix()};
            if (!boxesOverlap(w.shape(i).half(), pi, w.shape(j).half(), pj, margin)) continue;
            ++narrow_pairs;
            far_pairs += j - i > 2;
            ASSERT_TRUE(got.count({i, j})) << lay.name << " seed " << seed << " step " << s
                                           << ": bodies " << i << ", " << j << " not cached";
          }
      }
    }
  }
  EXPECT_GT(narrow_pairs, 100) << "the layouts should bring bodies together";
  EXPECT_GT(far_pairs, 10) << "and some beyond the old pair window";
}

// A domino that falls sideways onto one standing beside the row (4 indices away) touches
// it: the pair window (|i - j| <= 2) could never have found this contact.
TEST(BroadPhase, SidewaysFallOntoAParallelRowIsFound) {
  SimConfig cfg;
  cfg.scene.count = 6;
  cfg.scene.omega0 = 0.0;
  Scene sc = dominoRow(cfg);
  BodyInit side = sc.bodies[2];
  side.x.y() += 0.03;  // beside domino 3, across the row
  sc.bodies.push_back(side);
  World w(cfg, sc);
  // domino 3 falls towards +y (rotation about -x through its side edge)
  const Vec3 pivot = w.state().x[2] + Vec3(0.0, 0.5 * cfg.domino.width, -0.5 * cfg.domino.height);
  const Vec3 omega(-8.0, 0.0, 0.0);
  w.setBodyState(2, w.state().x[2], w.state().q[2], omega.cross(w.state().x[2] - pivot), omega);
  bool found = false;
  for (int k = 0; k < 12000 && !found; ++k) {
    ASSERT_TRUE(w.step());
    for (const ContactEvent& e : w.events())
      found |= e.kind == ContactEventKind::kBegin && e.body_a == 3 && e.body_b == 7;
    w.clearEvents();
  }
  EXPECT_TRUE(found) << "domino 3 falling sideways never touched domino 7 beside it";
}
