// Scenario tests of the contact solvers (SCENARIOS.md sections 1-4) on the fixed-step loop of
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

// SCENARIOS.md 1: settle 0.5 s, push to 2 m/s along x, run 2 s.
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
    EXPECT_TRUE(st == SolveStatus::Converged || st == SolveStatus::MaxIterations) << solve_status_name(st);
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

INSTANTIATE_TEST_SUITE_P(Solvers, SlidingBox, ::testing::Values(SolverType::Convex, SolverType::PGS, SolverType::Lemke),
                         [](const auto& info) { return std::string(solver_type_name(info.param)); });
