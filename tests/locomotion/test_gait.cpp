// SPDX-License-Identifier: BSD-3-Clause
// The gait scheduler against the table of offsets and duty factors it implements (each leg's
// stance time measured by stepping through a period), its predictions against the schedule it
// then follows, gait switching at the wrap; Raibert's foothold against its closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/foothold.hpp"
#include "sinew/locomotion/gait.hpp"

namespace sinew::locomotion {
namespace {

// Fraction of one period each leg spends in stance, stepping the scheduler by dt.
std::array<double, kLegs> measured_duty(const Gait& g, double dt) {
  GaitScheduler s(g);
  std::array<double, kLegs> in{};
  const int n = static_cast<int>(std::lround(g.period / dt));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < kLegs; ++i) in[static_cast<std::size_t>(i)] += s.stance(i) ? 1.0 / n : 0.0;
    s.advance(dt);
  }
  return in;
}

TEST(Gait, EveryGaitHasItsDutyFactorsAndPairs) {
  for (const char* name : {"stand", "trot", "pace", "bound", "pronk", "walk"}) {
    const Gait g = gait_by_name(name);
    const auto d = measured_duty(g, 1e-4);
    for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(d[static_cast<std::size_t>(i)], g.duty[static_cast<std::size_t>(i)], 2e-4) << name << " leg " << i;
  }
  // which legs move together, checked over a period at 1 ms
  auto together = [](const char* name, int a, int b) {
    GaitScheduler s(gait_by_name(name));
    bool same = true;
    for (int k = 0; k < 300; ++k, s.advance(1e-3)) same = same && s.stance(a) == s.stance(b);
    return same;
  };
  EXPECT_TRUE(together("trot", 0, 3));   // FL with RR
  EXPECT_TRUE(together("trot", 1, 2));
  EXPECT_FALSE(together("trot", 0, 1));
  EXPECT_TRUE(together("pace", 0, 2));   // left pair
  EXPECT_FALSE(together("pace", 0, 1));
  EXPECT_TRUE(together("bound", 0, 1));  // front pair
  EXPECT_FALSE(together("bound", 0, 2));
  EXPECT_TRUE(together("pronk", 0, 1) && together("pronk", 0, 2) && together("pronk", 0, 3));
  // the walk: never more than one leg in the air
  GaitScheduler w(gait_by_name("walk"));
  for (int k = 0; k < 600; ++k, w.advance(1e-3)) {
    int air = 0;
    for (int i = 0; i < kLegs; ++i) air += w.stance(i) ? 0 : 1;
    EXPECT_LE(air, 1) << "t = " << k * 1e-3;
  }
}

TEST(Gait, PredictionsComeTrue) {
  GaitScheduler s(gait_by_name("trot"));
  s.advance(0.037);
  GaitScheduler copy = s;
  const double h = 0.03;
  std::array<std::array<bool, kLegs>, 20> predicted{};
  for (int k = 0; k < 20; ++k)
    for (int i = 0; i < kLegs; ++i) predicted[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = s.stance_at(i, k * h + 1e-6);
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < kLegs; ++i) EXPECT_EQ(copy.stance(i), predicted[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)]) << k << " " << i;
    copy.advance(h);
  }
  // time left and progress agree with the phase
  GaitScheduler t(gait_by_name("trot"));
  t.advance(0.06);  // phase 0.2: FL in stance, 0.4 of its 0.15 s stance done
  EXPECT_TRUE(t.stance(0));
  EXPECT_NEAR(t.progress(0), 0.4, 1e-12);
  EXPECT_NEAR(t.time_left(0), 0.09, 1e-12);
  EXPECT_FALSE(t.stance(1));
  EXPECT_NEAR(t.progress(1), 0.4, 1e-12);  // FR: swing from phase 0
  EXPECT_NEAR(t.time_left(1), 0.09, 1e-12);
  EXPECT_NEAR(t.stance_time(0), 0.15, 1e-12);
  EXPECT_NEAR(t.swing_time(0), 0.15, 1e-12);
}

TEST(Gait, SwitchesAtTheWrap) {
  GaitScheduler s(gait_by_name("trot"));
  s.advance(0.1);
  s.request(gait_by_name("bound"));
  EXPECT_TRUE(s.switch_pending());
  EXPECT_EQ(s.gait().name, "trot");
  // predicted across the wrap: the bound's pattern (front pair in stance at its start)
  EXPECT_TRUE(s.stance_at(0, 0.2 + 0.01));
  EXPECT_TRUE(s.stance_at(1, 0.2 + 0.01));
  EXPECT_FALSE(s.stance_at(2, 0.2 + 0.01));
  s.advance(0.19);
  EXPECT_EQ(s.gait().name, "trot");
  s.advance(0.02);  // wraps at 0.3 s
  EXPECT_EQ(s.gait().name, "bound");
  EXPECT_FALSE(s.switch_pending());
  EXPECT_NEAR(s.phase(), 0.01 / 0.3, 1e-9);
  EXPECT_TRUE(s.stance(0) && s.stance(1) && !s.stance(2) && !s.stance(3));
  // from a stand the switch is at once
  GaitScheduler st(gait_by_name("stand"));
  st.advance(0.123);
  st.request(gait_by_name("pace"));
  EXPECT_EQ(st.gait().name, "pace");
  EXPECT_EQ(st.phase(), 0.0);
  // no allocation while stepping
  test::Counter c;
  for (int k = 0; k < 1000; ++k) s.advance(1e-3), (void)s.stance(k % 4), (void)s.stance_at(k % 4, 0.1);
  EXPECT_EQ(c.count(), 0);
}

TEST(Gait, BadGaitsAreRefusedByName) {
  try {
    gait_by_name("gallop");
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("gallop"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("trot"), std::string::npos);
  }
  Gait g = gait_by_name("trot");
  g.offset[2] = 1.0;
  EXPECT_THROW(check(g), ArgumentError);
  g = gait_by_name("trot");
  g.duty[0] = 0.0;
  EXPECT_THROW(GaitScheduler{g}, ArgumentError);
  g = gait_by_name("trot");
  g.period = std::nan("");
  EXPECT_THROW(check(g), ArgumentError);
}

TEST(Foothold, RaibertAndCapturePointTerms) {
  FootholdOptions o;
  o.height = 0.3, o.gravity = 9.81, o.max_offset = 1.0;
  const Vector3 hip(1.0, 2.0, 0.4);
  // at the commanded speed: the neutral point, v T / 2 ahead of the hip
  Eigen::Vector2d p = raibert_foothold(hip, Vector3(0.8, 0.2, 0), Vector3(0.8, 0.2, 0), 0.0, 0.2, o);
  EXPECT_NEAR(p.x(), 1.0 + 0.08, 1e-12);
  EXPECT_NEAR(p.y(), 2.0 + 0.02, 1e-12);
  // faster than commanded: further ahead by sqrt(h / g) (v - v_cmd)
  p = raibert_foothold(hip, Vector3(1.0, 0, 0), Vector3(0.5, 0, 0), 0.0, 0.2, o);
  EXPECT_NEAR(p.x(), 1.0 + 0.1 + std::sqrt(0.3 / 9.81) * 0.5, 1e-12);
  // turning left (omega > 0) while going forward: the foot moves outwards to the right (-y)
  p = raibert_foothold(hip, Vector3(1.0, 0, 0), Vector3(1.0, 0, 0), 1.0, 0.2, o);
  EXPECT_NEAR(p.y(), 2.0 - 0.3 / 9.81, 1e-12);
  // clipped to the reach
  o.max_offset = 0.05;
  p = raibert_foothold(hip, Vector3(3.0, 0, 0), Vector3(0, 0, 0), 0.0, 0.2, o);
  EXPECT_NEAR((p - hip.head<2>()).norm(), 0.05, 1e-12);
}

}  // namespace
}  // namespace sinew::locomotion
