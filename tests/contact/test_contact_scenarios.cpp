// SPDX-License-Identifier: BSD-3-Clause
// Scenario tests of the contact solvers (scenarios 1-4 of docs/testing.md) on the fixed-step loop of
// solver_fixture.hpp: sliding box, incline stick and slip, resting box and stack.
#include <gtest/gtest.h>

#include "solver_fixture.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::test;

namespace {

SolverOptions with(SolverType t, ConeType c = ConeType::Elliptic) {
  SolverOptions o;
  o.type = t, o.cone = c;
  return o;
}

struct Slide {
  double decel, t_stop01, d_stop, d_end, drift, pitch;
};

// scenario 1 of docs/testing.md: settle 0.5 s, push to 2 m/s along x, run 2 s.
Slide slide(const SolverOptions& o) {
  Sim sim(Scene{}, o);
  for (int k = 0; k < 500; ++k) EXPECT_EQ(sim.step(), SolveStatus::Converged);
  const Vector3 p0 = sim.position(0);
  sim.set_velocity(0, Vector3(2.0, 0, 0));
  std::vector<double> ts, vs;
  Slide r{0, -1, -1, 0, 0, 0};
  double v_prev = 2.0;
  for (int k = 1; k <= 2000; ++k) {
    const SolveStatus st = sim.step();
    EXPECT_TRUE(st == SolveStatus::Converged || st == SolveStatus::MaxIterations) << to_string(st);
    const double t = k * sim.dt, vx = sim.velocity(0).x(), x = sim.position(0).x() - p0.x();
    if (vx >= 0.2 && vx <= 1.8) ts.push_back(t), vs.push_back(vx);
    if (r.t_stop01 < 0 && vx < 0.01) r.t_stop01 = t - sim.dt * (0.01 - vx) / (v_prev - vx);
    if (r.d_stop < 0 && vx < 1e-3) r.d_stop = x;
    r.drift = std::max(r.drift, std::abs(sim.position(0).y() - p0.y()));
    r.pitch = std::max(r.pitch, std::acos(std::min(1.0, sim.rotation(0)(2, 2))));
    v_prev = vx;
    r.d_end = x;
  }
  r.decel = -slope(ts, vs);
  return r;
}

}  // namespace

class SlidingBox : public ::testing::TestWithParam<SolverType> {};

TEST_P(SlidingBox, DeceleratesAtMuGAndStops) {
  const SolverType type = GetParam();
  const Slide r = slide(with(type, type == SolverType::Lemke ? ConeType::Pyramid4 : ConeType::Elliptic));
  const double a = 0.5 * kG;
  EXPECT_NEAR(r.decel, a, 0.01 * a);
  EXPECT_NEAR(r.d_stop, 0.40775, 0.01 * 0.40775);
  EXPECT_NEAR(r.t_stop01, 0.40571, 0.03 * 0.40571);
  EXPECT_NEAR(r.d_end, r.d_stop, 1e-3);  // no creep after stopping
  EXPECT_LT(r.drift, 1e-6);
  EXPECT_LT(r.pitch, 0.03);
  if (type != SolverType::Convex) {  // hard contact: exact to the time discretisation (DART)
    EXPECT_NEAR(r.decel, a, 1e-6 * a);
    EXPECT_NEAR(r.d_stop, 0.40675, 1e-4);
  }
  std::printf("%s: decel %.5f t(0.01) %.5f d_stop %.5f d(2 s) %.5f pitch %.2e\n", solver_type_name(type), r.decel,
              r.t_stop01, r.d_stop, r.d_end, r.pitch);
}

// The convex solver with MuJoCo's pyramid (4 edges): the edge along the slip gives mu.
TEST(SlidingBoxConvexPyramid, DeceleratesAtMuG) {
  {
    const Slide r = slide(with(SolverType::Convex, ConeType::Pyramid4));
    EXPECT_NEAR(r.decel, 0.5 * kG, 0.01 * 0.5 * kG);
    EXPECT_NEAR(r.d_stop, 0.40775, 0.01 * 0.40775);
    EXPECT_LT(r.drift, 1e-6);
    std::printf("convex pyramid: decel %.5f d_stop %.5f pitch %.2e\n", r.decel, r.d_stop, r.pitch);
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, SlidingBox, ::testing::Values(SolverType::Convex, SolverType::PGS, SolverType::Lemke),
                         [](const auto& info) { return std::string(solver_type_name(info.param)); });

// scenario 2 of docs/testing.md: incline; released at rest, 5 s. 25 degrees sticks, 30 degrees slides.
namespace {

struct Incline {
  double drift, creep, accel, s_end;
};

Incline incline(const SolverOptions& o, double degrees) {
  const double th = degrees * M_PI / 180.0;
  Scene sc;
  sc.normal = Vector3(std::sin(th), 0, std::cos(th));
  sc.tangent = Vector3(std::cos(th), 0, -std::sin(th));
  Sim sim(sc, o);
  const Vector3 p0 = sim.position(0), u = sc.tangent;
  std::vector<double> ts, vs;
  double s1 = 0.0;
  for (int k = 1; k <= 5000; ++k) {
    const SolveStatus st = sim.step();
    EXPECT_TRUE(st == SolveStatus::Converged || st == SolveStatus::MaxIterations) << to_string(st);
    const double t = k * sim.dt;
    if (t >= 0.5 && t <= 3.0) ts.push_back(t), vs.push_back(sim.velocity(0).dot(u));
    if (k == 1000) s1 = (sim.position(0) - p0).dot(u);
  }
  const double s5 = (sim.position(0) - p0).dot(u);
  return {s5, (s5 - s1) / 4.0, slope(ts, vs), s5};
}

}  // namespace

class InclineTest : public ::testing::TestWithParam<SolverType> {};

TEST_P(InclineTest, Sticks25AndSlides30) {
  const SolverType type = GetParam();
  const SolverOptions o = with(type, type == SolverType::Lemke ? ConeType::Pyramid4 : ConeType::Elliptic);
  const Incline a = incline(o, 25.0);
  EXPECT_LT(std::abs(a.drift), 1e-3);
  EXPECT_LT(std::abs(a.creep), 1e-4);
  const Incline b = incline(o, 30.0);
  const double th = M_PI / 6, acc = kG * (std::sin(th) - 0.5 * std::cos(th));
  EXPECT_NEAR(b.accel, acc, 0.02 * acc);
  EXPECT_NEAR(b.s_end, 0.5 * acc * 25.0, 0.01 * 0.5 * acc * 25.0);
  std::printf("%s: 25 deg drift %.2e creep %.2e m/s; 30 deg a %.5f (%.5f) s(5) %.4f\n", solver_type_name(type), a.drift,
              a.creep, b.accel, acc, b.s_end);
}

INSTANTIATE_TEST_SUITE_P(Solvers, InclineTest, ::testing::Values(SolverType::Convex, SolverType::PGS, SolverType::Lemke),
                         [](const auto& info) { return std::string(solver_type_name(info.param)); });

// scenario 4 of docs/testing.md: a resting box and a stack of five, 10 s at rest.
namespace {

struct Rest {
  double penetration, range, drift, tilt, top_drop, max_speed;
};

Rest rest(const SolverOptions& o, int n, double seconds) {
  Scene sc;
  sc.n = n;
  Sim sim(sc, o, 8 * n);
  const VectorX q0 = sim.q;
  Rest r{0, 0, 0, 0, 0, 0};
  double lo = 1e9, hi = -1e9;
  const int steps = static_cast<int>(seconds / sim.dt);
  for (int k = 1; k <= steps; ++k) {
    const SolveStatus st = sim.step();
    EXPECT_TRUE(st == SolveStatus::Converged || st == SolveStatus::MaxIterations) << to_string(st) << " at " << k;
    const double pen = sc.half - sim.position(0).z();
    if (k > steps - 1000) lo = std::min(lo, pen), hi = std::max(hi, pen);
    for (int i = 0; i < n; ++i) {
      r.drift = std::max(r.drift, (sim.position(i) - q0.segment<3>(7 * i)).head<2>().norm());
      r.tilt = std::max(r.tilt, std::acos(std::min(1.0, sim.rotation(i)(2, 2))));
    }
  }
  r.penetration = sc.half - sim.position(0).z();
  r.range = hi - lo;
  r.top_drop = q0[7 * (n - 1) + 2] - sim.position(n - 1).z();
  r.max_speed = sim.v.lpNorm<Eigen::Infinity>();
  return r;
}

}  // namespace

class Resting : public ::testing::TestWithParam<SolverType> {};

TEST_P(Resting, BoxStaysPutWithSteadyPenetration) {
  const Rest r = rest(with(GetParam(), GetParam() == SolverType::Lemke ? ConeType::Pyramid4 : ConeType::Elliptic), 1, 10.0);
  EXPECT_LE(r.penetration, 2e-4);
  EXPECT_LE(r.range, 1e-6);
  EXPECT_LE(r.drift, 1e-6);
  EXPECT_LE(r.tilt, 1e-4);
  EXPECT_LT(r.max_speed, 1e-4);
  std::printf("%s: penetration %.3e range %.1e drift %.1e tilt %.1e |v| %.1e\n", solver_type_name(GetParam()),
              r.penetration, r.range, r.drift, r.tilt, r.max_speed);
}

TEST_P(Resting, StackOfFiveHolds) {
  const Rest r = rest(with(GetParam(), GetParam() == SolverType::Lemke ? ConeType::Pyramid4 : ConeType::Elliptic), 5, 10.0);
  EXPECT_LE(r.top_drop, 1e-3);
  EXPECT_LE(r.drift, 1e-4);
  EXPECT_LE(r.tilt, 1e-3);
  std::printf("%s: stack bottom penetration %.3e top drop %.3e drift %.1e tilt %.1e |v| %.1e\n",
              solver_type_name(GetParam()), r.penetration, r.top_drop, r.drift, r.tilt, r.max_speed);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Resting, ::testing::Values(SolverType::Convex, SolverType::PGS, SolverType::Lemke),
                         [](const auto& info) { return std::string(solver_type_name(info.param)); });
