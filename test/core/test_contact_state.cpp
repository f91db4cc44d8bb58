// Contact state, shared by pair and floor contacts: begin on the first overlap with the
// onset force, peak force while touching, end with the peak, the last tangential force and
// the duration, and the tangential spring released at the end.
#include <gtest/gtest.h>

#include "domino_sim/core/contact_state.h"

using namespace domino_sim::core;

TEST(ContactState, BeginPeakEnd) {
  ContactState s;
  s.geom.depth = 1e-4;
  s.geom.point = Vec3(0.1, 0.0, 0.04);
  s.force.fn = 0.5;
  s.force.ft = 0.05;
  s.force.vn = -0.3;
  s.delta_t = Vec3(1e-6, 0.0, 0.0);
  EXPECT_EQ(advanceContact(s, true, 1.0), Transition::kBegan);
  const ContactEvent b = contactEvent(2, 3, Transition::kBegan, s, 1.0);
  EXPECT_EQ(b.body_a, 3u);
  EXPECT_EQ(b.body_b, 4u);
  EXPECT_EQ(b.kind, ContactEventKind::kBegin);
  EXPECT_EQ(b.normal_force, 0.5);
  EXPECT_EQ(b.normal_speed, 0.3) << "approach speed is positive";
  EXPECT_EQ(b.height, 0.04);
  s.force.fn = 2.0;
  EXPECT_EQ(advanceContact(s, true, 1.1), Transition::kNone);
  s.force.fn = 1.0;
  s.force.ft = 0.2;
  EXPECT_EQ(advanceContact(s, true, 1.2), Transition::kNone);
  EXPECT_EQ(s.peak_fn, 2.0);
  EXPECT_EQ(advanceContact(s, false, 1.3), Transition::kEnded);
  EXPECT_EQ(s.delta_t, Vec3::Zero()) << "the tangential spring is released";
  const ContactEvent e = contactEvent(-1, 3, Transition::kEnded, s, 1.3);
  EXPECT_EQ(e.body_a, 0u) << "the floor is body 0";
  EXPECT_EQ(e.kind, ContactEventKind::kEnd);
  EXPECT_EQ(e.normal_force, 2.0) << "END carries the peak force";
  EXPECT_EQ(e.tangential_force, 0.2);
  EXPECT_NEAR(e.duration, 0.3, 1e-12);
  EXPECT_EQ(advanceContact(s, false, 1.4), Transition::kNone);
  EXPECT_EQ(advanceContact(s, true, 1.5), Transition::kBegan);
  EXPECT_EQ(s.begin_time, 1.5);
  EXPECT_EQ(s.peak_fn, 1.0) << "a new contact starts a new peak";
}
