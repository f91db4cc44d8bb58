#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "domino_sim/core/metrics.h"
#include "domino_sim/core/world.h"

using namespace domino_sim::core;

TEST(Metrics, SpeedIsTwoPitchesOverTwoIntervals) {
  // N = 6 dominoes, 5 contacts, one every 20 ms except a slow first one
  const std::vector<double> t = {0.0, 0.05, 0.07, 0.09, 0.11};
  const double pitch = 0.02156;
  const std::vector<double> v = waveSpeeds(t, pitch);
  ASSERT_EQ(v.size(), t.size());
  EXPECT_TRUE(std::isnan(v[0]));
  EXPECT_NEAR(v[1], 2 * pitch / 0.07, 1e-15);
  EXPECT_NEAR(v[2], 2 * pitch / 0.04, 1e-15);
  EXPECT_NEAR(v[3], 2 * pitch / 0.04, 1e-15);
  EXPECT_TRUE(std::isnan(v[4]));
}

TEST(Metrics, MissingContactsGiveNoSpeed) {
  const std::vector<double> t = {0.0, 0.02, kNoValue, kNoValue};
  const std::vector<double> v = waveSpeeds(t, 0.02);
  EXPECT_TRUE(std::isnan(v[1]));
  EXPECT_TRUE(std::isnan(v[2]));
}

TEST(Metrics, IntrinsicSpeedAveragesDominoes15ToNMinus2) {
  // N = 30: speeds has 29 entries; dominoes 15..28 are indices 14..27
  std::vector<double> v(29, 100.0);
  for (int i = 15; i <= 28; ++i) v[i - 1] = i;
  EXPECT_DOUBLE_EQ(intrinsicSpeed(v), (15 + 28) / 2.0);
  // N = 17: only domino 15
  std::vector<double> v17(16, 1.0);
  v17[14] = 3.0;
  EXPECT_DOUBLE_EQ(intrinsicSpeed(v17), 3.0);
  // N = 16: empty range
  EXPECT_TRUE(std::isnan(intrinsicSpeed(std::vector<double>(15, 1.0))));
  // a missing speed in the range
  v[20] = kNoValue;
  EXPECT_TRUE(std::isnan(intrinsicSpeed(v)));
}

// The tilt series stores a domino only while it moves, and loses nothing: every dense row
// rebuilt from it equals the tilts sampled directly, on a real wave.
TEST(TiltSeries, StoresOnlyMovingDominoesAndRebuildsEveryRow) {
  SimConfig cfg;
  cfg.scene.count = 60;
  World w(cfg);
  auto deg = [&w](int i) { return w.tilt(i) * 180.0 / M_PI; };
  std::vector<float> all(w.bodyCount());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<float>(deg(static_cast<int>(i)));
  TiltSeries ts;
  ts.start(0.0, all, w.awakeBodies());
  std::vector<std::vector<float>> dense{all};
  const int every = 20;
  for (int s = 1; s <= 16000; ++s) {
    ASSERT_TRUE(w.step());
    if (s % every) {
      ts.noteAwake(w.awakeBodies());
      continue;
    }
    ts.sample(w.time(), w.awakeBodies(), deg);
    std::vector<float> row(w.bodyCount());
    for (std::size_t i = 0; i < row.size(); ++i) row[i] = static_cast<float>(deg(static_cast<int>(i)));
    dense.push_back(row);
  }
  ASSERT_EQ(ts.size(), dense.size());
  for (std::size_t k = 0; k < dense.size(); k += 7) EXPECT_EQ(ts.row(k), dense[k]) << "sample " << k;
  EXPECT_EQ(ts.row(dense.size() - 1), dense.back());
  EXPECT_LT(ts.stored(), dense.size() * w.bodyCount() / 3) << "resting dominoes must not be stored";
  EXPECT_GT(ts.stored(), w.bodyCount());
  const auto k = ts.samplesOf(10);
  const auto v = ts.valuesOf(10);
  ASSERT_EQ(k.size(), v.size());
  EXPECT_EQ(k.front(), 0u);
  EXPECT_TRUE(std::is_sorted(k.begin(), k.end()));
}

TEST(WaveEnd, LastDominoOrQuietTimeAndNothingMoving) {
  WaveMetrics m;
  m.front = 1;
  // nothing hit yet: the quiet time counts from when the row was set off
  EXPECT_EQ(waveEnd(m, 30, 0.4, 0.0, 0.0, 0.5, 0.01), WaveEnd::kRunning);
  EXPECT_EQ(waveEnd(m, 30, 0.5, 0.0, 0.0, 0.5, 0.01), WaveEnd::kStopped);
  EXPECT_EQ(waveEnd(m, 30, 0.5, 0.2, 0.0, 0.5, 0.01), WaveEnd::kRunning);  // pushed at 0.2 s
  // a domino hit at 0.3 s restarts the quiet time
  m.front = 12;
  m.last_hit_time = 0.3;
  EXPECT_EQ(waveEnd(m, 30, 0.7, 0.0, 0.0, 0.5, 0.01), WaveEnd::kRunning);
  EXPECT_EQ(waveEnd(m, 30, 0.8, 0.0, 0.0, 0.5, 0.01), WaveEnd::kStopped);
  // a body faster than the limit keeps the wave running, however long ago the last hit
  EXPECT_EQ(waveEnd(m, 30, 9.0, 0.0, 0.02, 0.5, 0.01), WaveEnd::kRunning);
  // the creep of a flat domino (~1e-3 m/s) does not
  EXPECT_EQ(waveEnd(m, 30, 9.0, 0.0, 1e-3, 0.5, 0.01), WaveEnd::kStopped);
  // NaN speed (a blow-up) never counts as ended
  EXPECT_EQ(waveEnd(m, 30, 9.0, 0.0, std::nan(""), 0.5, 0.01), WaveEnd::kRunning);
  // the last domino hit: ended as soon as nothing moves
  m.front = 30;
  m.last_hit_time = 0.71;
  EXPECT_EQ(waveEnd(m, 30, 0.72, 0.0, 0.3, 0.5, 0.01), WaveEnd::kRunning);
  EXPECT_EQ(waveEnd(m, 30, 0.72, 0.0, 0.005, 0.5, 0.01), WaveEnd::kLastDomino);
  EXPECT_STREQ(toString(WaveEnd::kLastDomino), "last_domino");
  EXPECT_STREQ(toString(WaveEnd::kStopped), "stopped");
  EXPECT_STREQ(toString(WaveEnd::kRunning), "running");
}

TEST(WaveEnd, LastHitTimeIsTheLatestFirstContact) {
  WaveMetrics m;
  m.contact_times.assign(4, kNoValue);
  m.contact_heights.assign(4, kNoValue);
  m.contact_speeds.assign(4, kNoValue);
  EXPECT_TRUE(std::isnan(m.last_hit_time));
  // overlap 1e-6 now, -1e-6 one step earlier: the onset is half a step back
  ASSERT_TRUE(recordFirstContact(m, 0, 1, 0.10, 5e-5, 1e-6, {0, 0, 0.04}, -0.5, true, -1e-6));
  EXPECT_NEAR(m.last_hit_time, 0.10 - 2.5e-5, 1e-12);
  ASSERT_TRUE(recordFirstContact(m, 1, 2, 0.13, 5e-5, 1e-6, {0, 0, 0.04}, -0.5, false, 0.0));
  EXPECT_NEAR(m.last_hit_time, 0.13, 1e-12);
  EXPECT_EQ(m.front, 3);
}
