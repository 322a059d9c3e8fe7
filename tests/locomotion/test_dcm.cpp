// SPDX-License-Identifier: BSD-3-Clause
// The DCM reference against the pendulum it is planned for (a LIP driven by the planned ZMP stays
// on it and ends at rest), its differential equation by finite differences, and the tracking law
// against its closed-form error dynamics, with and without ZMP limits.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/dcm.hpp"

namespace sinew::locomotion {
namespace {

DcmPlanner walk_plan(double omega) {
  DcmPlanner p(omega, 64);
  p.reset(0.0, Vector2(0.0, 0.0));
  p.append(0.3, Vector2(0.0, 0.0));
  p.append(0.8, Vector2(0.0, 0.1));  // to the left foot
  double x = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double y = k % 2 ? 0.1 : -0.1;
    p.append(0.6, Vector2(x, -y));     // single support, held
    x += 0.2;
    p.append(0.1, Vector2(x, y));      // double support, to the landed foot
  }
  p.append(0.8, Vector2(x, 0.0));
  p.plan();
  return p;
}

TEST(Dcm, ReferenceSatisfiesTheDcmEquation) {
  const double w = lip_omega(0.8);
  const DcmPlanner p = walk_plan(w);
  const double h = 1e-6;
  for (double t = 0.01; t < p.end_time(); t += 0.0137) {
    const DcmPlanner::Sample a = p.sample(t - h), b = p.sample(t + h), s = p.sample(t);
    const Vector2 fd = (b.dcm - a.dcm) / (2 * h);
    EXPECT_LT((fd - w * (s.dcm - s.zmp)).norm(), 1e-5) << t;
    EXPECT_LT((s.dcm_velocity - w * (s.dcm - s.zmp)).norm(), 1e-12);
    EXPECT_LT((b.dcm - a.dcm).norm(), 1e-4) << "continuous at " << t;
  }
  EXPECT_LT((p.sample(p.end_time() + 1).dcm - Vector2(1.2, 0.0)).norm(), 1e-15);
}

TEST(Dcm, ReferenceIsTheBackwardIntegralOfTheZmp) {
  // xi' = w (xi - p) integrated backwards from rest at the end (its stable direction), in small
  // steps with the ZMP at each step's midpoint: the closed form must agree everywhere
  const double w = lip_omega(0.8), dt = 1e-4;
  const DcmPlanner p = walk_plan(w);
  Vector2 xi = p.sample(p.end_time()).dcm;
  double worst = 0;
  for (double t = p.end_time(); t > dt; t -= dt) {
    const Vector2 zmp = p.sample(t - 0.5 * dt).zmp;
    xi = zmp + std::exp(-w * dt) * (xi - zmp);
    worst = std::max(worst, (xi - p.sample(t - dt).dcm).norm());
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Dcm, TrackedPendulumWalksThePlanWithTheZmpOnItsReference) {
  // the pendulum is unstable open loop; with the tracking law it stays on the plan, its ZMP
  // command on the reference, and it ends at rest on the final ZMP
  const double w = lip_omega(0.8), dt = 1e-3;
  const DcmPlanner p = walk_plan(w);
  DcmTracker tr(w);
  LipState s;
  s.x = p.sample(0).dcm;
  const SupportPolygon free_zmp;
  double worst_dcm = 0, worst_zmp = 0;
  for (double t = 0; t < p.end_time() + 2.0; t += dt) {
    const DcmPlanner::Sample r = p.sample(t);
    const Vector2 cmd = tr.compute(s.dcm(w), r.dcm, r.zmp, free_zmp, dt);
    worst_dcm = std::max(worst_dcm, (s.dcm(w) - r.dcm).norm());
    worst_zmp = std::max(worst_zmp, (cmd - r.zmp).norm());
    s = lip_step(s, cmd, w, dt);
  }
  EXPECT_LT(worst_dcm, 1e-3);
  EXPECT_LT(worst_zmp, 5e-3);
  EXPECT_LT((s.x - Vector2(1.2, 0.0)).norm(), 1e-3);
  EXPECT_LT(s.v.norm(), 1e-3);
}

TEST(Dcm, LipStepIsTheExactSolution) {
  const double w = 3.0;
  LipState s;
  s.x = Vector2(0.1, -0.2), s.v = Vector2(0.3, 0.1);
  const Vector2 p(0.05, 0.0), a(1.0, -2.0);
  // x(t) = p* + (x0 - p*) cosh(wt) + v0/w sinh(wt): many small steps equal one big one
  LipState fine = s;
  for (int i = 0; i < 1000; ++i) fine = lip_step(fine, p, w, 1e-3, a);
  const LipState one = lip_step(s, p, w, 1.0, a);
  EXPECT_LT((fine.x - one.x).norm(), 1e-10);
  EXPECT_LT((fine.v - one.v).norm(), 1e-10);
  // and the DCM of the pushed pendulum diverges as xi' = w (xi - p*)
  const Vector2 ps = p - a / (w * w);
  EXPECT_LT((one.dcm(w) - (ps + std::exp(w) * (s.dcm(w) - ps))).norm(), 1e-10);
}

TEST(DcmTracker, ErrorDecaysAsKpWithoutLimits) {
  const double w = lip_omega(0.78), dt = 1e-4;
  DcmGains g;
  g.ki = 0.0;
  DcmTracker tr(w, g);
  LipState s;
  s.x = Vector2(0.03, -0.02);  // at rest 3 cm, -2 cm off a reference at rest at the origin
  const SupportPolygon free_zmp;
  for (int i = 0; i < 5000; ++i) s = lip_step(s, tr.compute(s.dcm(w), Vector2::Zero(), Vector2::Zero(), free_zmp, dt), w, dt);
  const Vector2 expect = Vector2(0.03, -0.02) * std::exp(-g.kp * 0.5);
  EXPECT_LT((s.dcm(w) - expect).norm(), 1e-3 * expect.norm() + 1e-6);
}

TEST(DcmTracker, LimitsHoldTheZmpAndTheIntegral) {
  const double w = lip_omega(0.78);
  DcmTracker tr(w);
  SupportPolygon sole;
  sole.add_sole(SE3::Identity(), 0.1, 0.05);
  sole.hull();
  test::Counter counter;
  const Vector2 p = tr.compute(Vector2(0.2, 0.0), Vector2::Zero(), Vector2::Zero(), sole, 1e-3);
  const long allocs = counter.count();
  EXPECT_EQ(allocs, 0);
  EXPECT_TRUE(tr.saturated());
  EXPECT_NEAR(p.x(), 0.1, 1e-15);   // projected on the front edge
  EXPECT_GT(tr.unconstrained().x(), 0.2);
  EXPECT_EQ(tr.integral().norm(), 0.0);  // no wind-up
  tr.compute(Vector2(0.01, 0.0), Vector2::Zero(), Vector2::Zero(), sole, 1e-3);
  EXPECT_FALSE(tr.saturated());
  EXPECT_NEAR(tr.integral().x(), 1e-5, 1e-12);
  EXPECT_THROW(DcmTracker(w, DcmGains{-1.0, 0.0, 0.0, 10.0}), ArgumentError);
  EXPECT_THROW(DcmTracker(0.0), ArgumentError);
  EXPECT_THROW(lip_omega(0.0), ArgumentError);
}

}  // namespace
}  // namespace sinew::locomotion
