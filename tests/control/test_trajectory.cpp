// SPDX-License-Identifier: BSD-3-Clause
// Trajectories sampled densely: limits honoured exactly, boundary conditions, consistency of
// q, v, a, j by finite differences, multi-axis synchronisation.
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/control/trajectory.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::control;

namespace {
struct Peaks {
  double v = 0, a = 0, j = 0, q_min = 1e300, q_max = -1e300;
};
template <class P>
Peaks scan(const P& p, int n = 200000) {
  Peaks k;
  const double T = p.duration();
  for (int i = 0; i <= n; ++i) {
    const TrajectoryPoint s = p.sample(T * i / n);
    k.v = std::max(k.v, std::abs(s.v)), k.a = std::max(k.a, std::abs(s.a)), k.j = std::max(k.j, std::abs(s.j));
    k.q_min = std::min(k.q_min, s.q), k.q_max = std::max(k.q_max, s.q);
  }
  return k;
}
// v, a are the derivatives of q, a: central differences at interior points
template <class P>
void check_derivatives(const P& p, double tol) {
  const double T = p.duration(), h = 1e-6;
  for (int i = 1; i < 500; ++i) {
    const double t = T * i / 500.0;
    const TrajectoryPoint m = p.sample(t - h), c = p.sample(t), q = p.sample(t + h);
    EXPECT_NEAR((q.q - m.q) / (2 * h), c.v, tol * (1 + std::abs(c.v)) + 50.0 * h) << t;  // a may jump
    EXPECT_NEAR((q.v - m.v) / (2 * h), c.a, tol * (1 + std::abs(c.a)) + 1e-3 * std::abs(c.j) + 1e-3) << t;
  }
}
}  // namespace

TEST(Trajectory, TrapezoidHonoursLimits) {
  for (double d : {1.0, -2.5, 0.01}) {
    const Profile p = Profile::trapezoid(0.3, 0.3 + d, 3.0, 50.0);
    const Peaks k = scan(p);
    SCOPED_TRACE(d);
    EXPECT_LE(k.v, 3.0 * (1 + 1e-12));
    EXPECT_LE(k.a, 50.0 * (1 + 1e-12));
    EXPECT_NEAR(p.sample(p.duration()).q, 0.3 + d, 1e-12);
    EXPECT_NEAR(p.sample(p.duration() * (1 - 1e-9)).q, 0.3 + d, 1e-9);  // continuous at the end
    EXPECT_EQ(p.sample(0.0).q, 0.3);
    EXPECT_GE(k.q_min, std::min(0.3, 0.3 + d) - 1e-12);
    EXPECT_LE(k.q_max, std::max(0.3, 0.3 + d) + 1e-12);
    check_derivatives(p, 1e-5);
  }
  // long move: cruises at v_max, duration d / v + v / a
  const Profile p = Profile::trapezoid(0.0, 1.0, 3.0, 50.0);
  EXPECT_NEAR(p.duration(), 1.0 / 3.0 + 3.0 / 50.0, 1e-12);
  EXPECT_NEAR(scan(p).v, 3.0, 1e-9);
  // short move: triangle with peak sqrt(a d)
  EXPECT_NEAR(Profile::trapezoid(0.0, 0.01, 3.0, 50.0).peak_velocity(), std::sqrt(0.5), 1e-12);
}

TEST(Trajectory, SCurveHonoursLimits) {
  // long, no constant-acceleration segment (v j < a^2), short, very short
  for (double d : {1.0, -3.0, 0.05, 1e-4}) {
    for (double j : {2000.0, 200.0}) {
      const Profile p = Profile::scurve(0.0, d, 3.0, 50.0, j);
      const Peaks k = scan(p);
      SCOPED_TRACE(::testing::Message() << d << " " << j);
      EXPECT_LE(k.v, 3.0 * (1 + 1e-12));
      EXPECT_LE(k.a, 50.0 * (1 + 1e-12));
      EXPECT_LE(k.j, j * (1 + 1e-12));
      EXPECT_NEAR(p.sample(p.duration()).q, d, 1e-12);
      EXPECT_NEAR(p.sample(p.duration() * (1 - 1e-9)).q, d, 1e-9 * (1 + std::abs(d)));
      EXPECT_NEAR(p.sample(p.duration() * (1 - 1e-9)).a, 0.0, 1e-4 * 50.0);  // a continuous
      check_derivatives(p, 1e-5);
    }
  }
  // long move reaches v_max and a_max exactly; duration = d / v + v / a + a / j
  const Profile p = Profile::scurve(0.0, 1.0, 3.0, 50.0, 2000.0);
  EXPECT_NEAR(p.duration(), 1.0 / 3.0 + 3.0 / 50.0 + 50.0 / 2000.0, 1e-12);
  const Peaks k = scan(p);
  EXPECT_NEAR(k.v, 3.0, 1e-9);
  EXPECT_NEAR(k.a, 50.0, 1e-9);
  EXPECT_THROW(Profile::scurve(0.0, 1.0, 3.0, 50.0, 0.0), ArgumentError);
}

TEST(Trajectory, Polynomials) {
  const Polynomial c = Polynomial::cubic(0.2, 0.5, 1.0, -0.3, 2.0);
  EXPECT_NEAR(c.sample(0).q, 0.2, 1e-14);
  EXPECT_NEAR(c.sample(0).v, 0.5, 1e-14);
  EXPECT_NEAR(c.sample(2).q, 1.0, 1e-12);
  EXPECT_NEAR(c.sample(2).v, -0.3, 1e-12);
  check_derivatives(c, 1e-5);
  const Polynomial q = Polynomial::quintic(0.2, 0.5, -1.0, 1.0, -0.3, 2.0, 1.5);
  const TrajectoryPoint s0 = q.sample(0), s1 = q.sample(1.5);
  EXPECT_NEAR(s0.q, 0.2, 1e-14);
  EXPECT_NEAR(s0.v, 0.5, 1e-14);
  EXPECT_NEAR(s0.a, -1.0, 1e-14);
  EXPECT_NEAR(s1.q, 1.0, 1e-12);
  EXPECT_NEAR(s1.v, -0.3, 1e-12);
  EXPECT_NEAR(s1.a, 2.0, 1e-11);
  check_derivatives(q, 1e-5);
  // rest-to-rest at the minimum duration: the binding limit is reached, none exceeded
  const double d = 1.3, vm = 2.0, am = 5.0, jm = 40.0;
  const Polynomial cm = Polynomial::cubic(0, 0, d, 0, min_duration_cubic(d, vm, am));
  Peaks k = scan(cm);
  EXPECT_LE(k.v, vm * (1 + 1e-9));
  EXPECT_LE(k.a, am * (1 + 1e-9));
  EXPECT_TRUE(std::abs(k.v - vm) < 1e-6 || std::abs(k.a - am) < 1e-6);
  const Polynomial qm = Polynomial::quintic(0, 0, 0, d, 0, 0, min_duration_quintic(d, vm, am, jm));
  k = scan(qm);
  EXPECT_LE(k.v, vm * (1 + 1e-9));
  EXPECT_LE(k.a, am * (1 + 1e-6));
  EXPECT_LE(k.j, jm * (1 + 1e-9));
  EXPECT_TRUE(std::abs(k.v - vm) < 1e-6 || std::abs(k.a - am) < 1e-4 || std::abs(k.j - jm) < 1e-6);
  EXPECT_THROW(Polynomial::cubic(0, 0, 1, 0, 0.0), ArgumentError);
}

TEST(Trajectory, MultiAxisSynchronised) {
  const std::vector<double> q0{0.0, 1.0, -0.5}, q1{1.0, -2.0, -0.4}, v{3.0, 2.0, 1.0}, a{50.0, 10.0, 5.0},
      j{2000.0, 100.0, 50.0};
  for (bool jerk : {false, true}) {
    const std::vector<Profile> ps = jerk ? synchronize(q0, q1, v, a, j) : synchronize(q0, q1, v, a);
    double T = 0.0;
    for (const Profile& p : ps) T = std::max(T, p.duration());
    for (std::size_t k = 0; k < ps.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_NEAR(ps[k].duration(), T, 1e-12);  // all start and stop together
      const Peaks pk = scan(ps[k], 50000);
      EXPECT_LE(pk.v, v[k] * (1 + 1e-12));
      EXPECT_LE(pk.a, a[k] * (1 + 1e-12));
      if (jerk) {
        EXPECT_LE(pk.j, j[k] * (1 + 1e-12));
      }
      EXPECT_NEAR(ps[k].sample(T).q, q1[k], 1e-12);
      EXPECT_GT(std::abs(ps[k].sample(0.999 * T).q - q1[k]), 0.0);  // still moving near T
    }
  }
  EXPECT_THROW(synchronize({0.0}, {1.0, 2.0}, {1.0}, {1.0}), ArgumentError);
}
