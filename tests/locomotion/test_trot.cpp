// SPDX-License-Identifier: BSD-3-Clause
// Quadrupeds in the simulator through the whole stack (tools/trot.hpp): Go2 at the issue's
// commands (1 m/s, lateral, yaw), every gait, gait switches while moving, pushes, solo12 from its
// URDF alone, the legs' own control at 2 m/s, and bad input. The velocity is measured in the
// simulator (the base's mean velocity over the last half of the run), independently of the
// controller's estimate. Under the sanitizers (the Debug job, some 25 times slower) each run is
// shorter and there are fewer variants: that job looks for memory and undefined-behaviour errors
// on the same code paths; the Release job checks the figures in full.
#include <gtest/gtest.h>

#include <algorithm>

#include "sinew/error.hpp"
#include "tools/trot.hpp"

namespace sinew::tools {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
double seconds(double s) { return kSanitized ? std::min(s, 1.5) : s; }

TrotConfig robot(const char* name, std::vector<TrotSegment> segments) {
  TrotConfig c;
  c.robot = std::string(SINEW_MODELS_DIR) + "/" + name + ".urdf";
  c.segments = std::move(segments);
  c.record = false;
  return c;
}

void expect_tracked(const TrotResult& r, const Vector3& want, double tol, const std::string& what) {
  EXPECT_FALSE(r.fell) << what << ": " << r.message;
  if (kSanitized) return;  // too short to settle
  EXPECT_LE(r.velocity_error, tol) << what << ": " << r.message;
  EXPECT_NEAR(r.mean_velocity.x(), want.x(), tol) << what;
  EXPECT_NEAR(r.mean_velocity.y(), want.y(), tol) << what;
  EXPECT_NEAR(r.mean_velocity.z(), want.z(), tol) << what;
  EXPECT_EQ(r.mpc_fallbacks, 0) << what;
}

TEST(Trot, Go2AtOneMeterPerSecond) {
  const Vector3 v(1.0, 0.0, 0.0);
  const TrotResult r = run_trot(robot("go2", {{"trot", v, seconds(20.0)}}));
  expect_tracked(r, v, 0.1, "1 m/s");
  EXPECT_TRUE(r.success || kSanitized) << r.message;
  EXPECT_EQ(r.wbc_fallbacks, 0);
  // the distance is the velocity's integral (a ramp of 1 s and 0.5 s standing first)
  if (!kSanitized) {
    EXPECT_NEAR(r.distance.x(), 1.0 * (20.0 - 0.5), 0.5);
  }
  EXPECT_GT(r.touchdowns, kSanitized ? 10 : 100);
  EXPECT_GT(r.mpc_solves, 0);
}

TEST(Trot, Go2CommandsOfEveryDirection) {
  for (const Vector3& v : {Vector3(0.0, 0.5, 0.0), Vector3(0.0, 0.0, 1.5), Vector3(-0.4, 0.0, 0.0), Vector3(0.6, -0.3, 0.5),
                           Vector3(0.8, 0.0, -1.0)}) {
    const TrotResult r = run_trot(robot("go2", {{"trot", v, seconds(6.0)}}));
    expect_tracked(r, v, 0.1, "command " + std::to_string(v.x()) + "," + std::to_string(v.y()) + "," + std::to_string(v.z()));
    if (kSanitized) break;
  }
}

TEST(Trot, Go2EveryGait) {
  for (const char* g : {"pace", "bound", "pronk", "walk", "trot"}) {
    const Vector3 v(0.5, 0.0, 0.0);
    const TrotResult r = run_trot(robot("go2", {{g, v, seconds(8.0)}}));
    EXPECT_EQ(r.gait, g);
    expect_tracked(r, v, 0.1, g);
    if (kSanitized) break;
  }
  // standing still holds its place
  const TrotResult s = run_trot(robot("go2", {{"stand", Vector3::Zero(), seconds(3.0)}}));
  EXPECT_FALSE(s.fell);
  EXPECT_LT(s.distance.head<2>().norm(), 0.01);
  EXPECT_EQ(s.touchdowns, 0);
}

TEST(Trot, GaitsSwitchWhileMoving) {
  const Vector3 v(0.5, 0.0, 0.0);
  std::vector<TrotSegment> segs;
  for (const char* g : {"trot", "bound", "pace", "walk", "trot", "pronk", "trot"}) segs.push_back({g, v, seconds(3.0)});
  if (kSanitized) segs.resize(2);
  const TrotResult r = run_trot(robot("go2", segs));
  EXPECT_FALSE(r.fell) << r.message;
  EXPECT_EQ(r.gait, segs.back().gait);
  if (!kSanitized) {
    EXPECT_LE(r.velocity_error, 0.1) << r.message;
  }
}

TEST(Trot, Go2TakesPushesWhileTrotting) {
  struct Push {
    double force, duration;
    Vector3 dir;
  };
  for (const Push& p : {Push{60.0, 0.1, Vector3::UnitY()}, Push{60.0, 0.1, -Vector3::UnitY()}, Push{80.0, 0.1, Vector3::UnitX()},
                        Push{40.0, 0.3, Vector3(1, 1, 0)}}) {
    TrotConfig c = robot("go2", {{"trot", Vector3(1.0, 0.0, 0.0), seconds(8.0)}});
    c.push_force = p.force, c.push_duration = p.duration, c.push_direction = p.dir;
    c.push_time = kSanitized ? 1.2 : 4.0;
    const TrotResult r = run_trot(c);
    EXPECT_FALSE(r.fell) << p.force << " N: " << r.message;
    if (!kSanitized) {
      EXPECT_LE(r.velocity_error, 0.1) << p.force << " N: " << r.message;
    }
    if (kSanitized) break;
  }
}

TEST(Trot, Solo12FromItsUrdfAlone) {
  for (const Vector3& v : {Vector3(0.5, 0.0, 0.0), Vector3(0.0, 0.3, 0.0), Vector3(0.3, 0.0, 1.0)}) {
    const TrotResult r = run_trot(robot("solo12", {{"trot", v, seconds(6.0)}}));
    expect_tracked(r, v, 0.1, "solo12");
    EXPECT_LT(r.mass, 5.0);
    if (kSanitized) break;
  }
  for (const char* g : {"pace", "bound", "pronk", "walk"}) {
    const TrotResult r = run_trot(robot("solo12", {{g, Vector3(0.5, 0.0, 0.0), seconds(6.0)}}));
    expect_tracked(r, Vector3(0.5, 0.0, 0.0), 0.1, std::string("solo12 ") + g);
    if (kSanitized) break;
  }
}

TEST(Trot, LegControlWithoutWbcRunsAtTwoMetersPerSecond) {
  TrotConfig c = robot("go2", {{"trot", Vector3(2.0, 0.0, 0.0), seconds(8.0)}});
  c.controller.use_wbc = false;
  const TrotResult r = run_trot(c);
  expect_tracked(r, Vector3(2.0, 0.0, 0.0), 0.1, "2 m/s without the WBC");
}

TEST(Trot, BadInputIsRefusedByName) {
  auto refused = [](TrotConfig c, const char* needle) {
    try {
      run_trot(c);
      ADD_FAILURE() << "accepted, expected an error naming " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused(robot("go2", {{"gallop", Vector3(0.5, 0, 0), 1.0}}), "gallop");
  TrotConfig c = robot("go2", {{"trot", Vector3(0.5, 0, 0), 1.0}});
  c.feet = {"FL_foot", "FR_foot", "RL_foot", "RR_paw"};
  refused(c, "RR_paw");
  c = robot("go2", {{"trot", Vector3(0.5, 0, 0), 1.0}});
  c.height = 0.9;
  refused(c, "--height");
  refused(robot("go2", {{"trot", Vector3(6.0, 0, 0), 1.0}}), "--speed");
  refused(robot("go2", {{"stand", Vector3(0.5, 0, 0), 1.0}}), "--speed");
  refused(robot("go2", {{"trot", Vector3(0.5, 0, 0), 0.0}}), "--duration");
  c = robot("go2", {{"trot", Vector3(0.5, 0, 0), 1.0}});
  c.push_force = 10.0, c.push_direction = Vector3::Zero();
  refused(c, "--push-direction");
}

}  // namespace
}  // namespace sinew::tools
