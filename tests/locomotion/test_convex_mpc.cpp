// SPDX-License-Identifier: BSD-3-Clause
// The convex MPC (locomotion/convex_mpc.hpp): its discrete model against RK4 of the continuous
// one and free fall in closed form, the condensed QP against the sparse one (the same optimum
// reached two ways), the standing forces against the weight, the constraints and the KKT
// conditions of every solve, the response to a velocity step, warm against cold starts, no
// allocation, the deadline monitor, bad input and the fallback of a failed QP.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../common/alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/convex_mpc.hpp"

namespace sinew::locomotion {
namespace {

constexpr double kMass = 15.0, kG = 9.81, kHeight = 0.3;
const Matrix3 kInertia = Vector3(0.07, 0.26, 0.24).asDiagonal();

// Feet FL, FR, RL, RR of a Go2-sized body, relative to the CoM at rest.
Vector3 hip(int foot) {
  const double x = foot < 2 ? 0.19 : -0.19, y = foot % 2 == 0 ? 0.13 : -0.13;
  return Vector3(x, y, -kHeight);
}

enum class Gait { Stand, Trot, Bound };

bool in_contact(Gait g, int k, int foot, int phase) {
  const int t = (k + phase) % 10;  // period 10 steps, half in stance
  switch (g) {
    case Gait::Stand: return true;
    case Gait::Trot: return (foot == 0 || foot == 3) ? t < 5 : t >= 5;  // FL + RR, then FR + RL
    case Gait::Bound: return foot < 2 ? t < 5 : t >= 5;                // front pair, then hind pair
  }
  return true;
}

Vector12 stand_state(double x = 0, double y = 0, double yaw = 0) {
  Vector12 s = Vector12::Zero();
  s(2) = yaw, s(3) = x, s(4) = y, s(5) = kHeight;
  return s;
}

// A scenario: the body at x0 moving towards a reference at velocity v (world), yaw rate wz;
// feet held on the ground where the hips are at the start, jittered.
struct Scenario {
  Gait gait = Gait::Stand;
  int phase = 0;
  Vector12 x0 = stand_state();
  Vector3 v = Vector3::Zero();
  double wz = 0;
};

// Loads the scenario's references, contacts and feet; returns the feet offsets r (k nf + a).
std::vector<Vector3> load(ConvexMpc& mpc, const Scenario& s, std::mt19937* rng = nullptr) {
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  const int N = mpc.options().horizon;
  const double dt = mpc.options().dt;
  std::vector<Vector3> r;
  for (int k = 0; k < N; ++k) {
    Vector12 ref = stand_state(s.x0(3) + s.v.x() * (k + 1) * dt, s.x0(4) + s.v.y() * (k + 1) * dt, s.x0(2) + s.wz * (k + 1) * dt);
    ref.segment<3>(6) = Vector3(0, 0, s.wz);
    ref.segment<3>(9) = s.v;
    EXPECT_TRUE(mpc.set_reference(k, ref));
    const Vector3 com = ref.segment<3>(3) - s.v * 0.5 * dt;  // the CoM in the middle of step k
    for (int a = 0; a < mpc.feet(); ++a) {
      Vector3 foot = Vector3(s.x0(3), s.x0(4), kHeight) + hip(a);
      if (rng) {
        foot.x() += jitter(*rng);
        foot.y() += jitter(*rng);
      }
      EXPECT_TRUE(mpc.set_contact(k, a, in_contact(s.gait, k, a, s.phase)));
      EXPECT_TRUE(mpc.set_foot(k, a, foot - com));
      r.push_back(foot - com);
    }
  }
  return r;
}

SrbState perturbed(const Scenario& s, std::mt19937& rng, double amount) {
  std::uniform_real_distribution<double> u(-amount, amount);
  Vector12 x = s.x0;
  for (int i = 0; i < 12; ++i) x(i) += u(rng);
  return SrbState::from_vector(x);
}

double max_force(const ConvexMpc& m) {
  double f = 0;
  for (int k = 0; k < m.diagnostics().horizon; ++k)
    for (int a = 0; a < m.feet(); ++a) f = std::max(f, m.force(k, a).cwiseAbs().maxCoeff());
  return f;
}

// every step: feet in the air without force, the pyramid and the normal bounds
void expect_constraints(const ConvexMpc& m, const Scenario& s, double tol = 1e-7) {
  const ConvexMpcOptions& o = m.options();
  for (int k = 0; k < m.diagnostics().horizon; ++k)
    for (int a = 0; a < m.feet(); ++a) {
      const Vector3 f = m.force(k, a);
      ASSERT_TRUE(f.allFinite());
      if (!in_contact(s.gait, k, a, s.phase)) {
        EXPECT_EQ(f.norm(), 0.0) << k << " " << a;
        continue;
      }
      EXPECT_LE(std::abs(f.x()), o.mu * f.z() + tol) << k << " " << a;
      EXPECT_LE(std::abs(f.y()), o.mu * f.z() + tol) << k << " " << a;
      EXPECT_GE(f.z(), o.f_min - tol);
      EXPECT_LE(f.z(), o.f_max + tol);
    }
}

TEST(ConvexMpc, DiscreteModelMatchesRk4OfTheContinuousModel) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const double yaw = 3 * u(rng), dt = 0.03;
    Matrix3X r(3, 4);
    for (int a = 0; a < 4; ++a) r.col(a) = hip(a) + 0.05 * Vector3(u(rng), u(rng), u(rng));
    Matrix12 A, Ad;
    Matrix12X B, Bd;
    Vector12 c, d;
    srb_continuous_model(kMass, kInertia, yaw, r, kG, A, B, c);
    srb_discrete_model(kMass, kInertia, yaw, r, kG, dt, Ad, Bd, d);
    Vector12 x;
    Eigen::VectorXd f(12);
    for (int i = 0; i < 12; ++i) x(i) = u(rng);
    for (int i = 0; i < 12; ++i) f(i) = 50 * u(rng) + (i % 3 == 2 ? 40 : 0);
    // RK4 of x' = A x + B f + c, f held, 1000 steps
    auto rhs = [&](const Vector12& y) -> Vector12 { return A * y + B * f + c; };
    Vector12 y = x;
    const int n = 1000;
    const double hs = dt / n;
    for (int i = 0; i < n; ++i) {
      const Vector12 k1 = rhs(y), k2 = rhs(y + 0.5 * hs * k1), k3 = rhs(y + 0.5 * hs * k2), k4 = rhs(y + hs * k3);
      y += hs / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const Vector12 xd = Ad * x + Bd * f + d;
    EXPECT_LT((xd - y).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, y.cwiseAbs().maxCoeff())) << trial;
    // the continuous model itself: omega' is I_w^-1 sum r x f with I_w = Rz I Rz^T
    const Matrix3 Rz = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    Vector3 torque = Vector3::Zero(), fsum = Vector3::Zero();
    for (int a = 0; a < 4; ++a) torque += r.col(a).cross(f.segment<3>(3 * a)), fsum += f.segment<3>(3 * a);
    const Vector12 xdot = rhs(x);
    EXPECT_LT((xdot.segment<3>(6) - (Rz * kInertia * Rz.transpose()).inverse() * torque).norm(), 1e-10);
    EXPECT_LT((xdot.segment<3>(9) - (fsum / kMass - Vector3(0, 0, kG))).norm(), 1e-12);
    EXPECT_LT((xdot.segment<3>(0) - Rz.transpose() * x.segment<3>(6)).norm(), 1e-12);
  }
}

TEST(ConvexMpc, PredictionFollowsTheDiscreteModelAndFreeFall) {
  // the MPC's predicted trajectory stepped with srb_discrete_model and its own forces (trot, yaw
  // turning: each step linearised about its own yaw)
  ConvexMpcOptions o;
  ConvexMpc mpc(kMass, kInertia, 4, o);
  Scenario s;
  s.gait = Gait::Trot, s.v = Vector3(0.5, 0.1, 0), s.wz = 0.8, s.x0 = stand_state(0, 0, 0.3);
  std::mt19937 rng(3);
  const std::vector<Vector3> feet = load(mpc, s, &rng);
  const SrbState x0 = perturbed(s, rng, 0.05);
  ASSERT_EQ(mpc.solve(x0), MpcStatus::Optimal);
  Vector12 x = x0.vector();
  for (int k = 0; k < o.horizon; ++k) {
    const double yaw = k == 0 ? x0.rpy.z() : s.x0(2) + s.wz * k * o.dt;  // the reference's yaw at the step's start
    Matrix3X r(3, 4);
    Eigen::VectorXd f(12);
    for (int a = 0; a < 4; ++a) f.segment<3>(3 * a) = mpc.force(k, a), r.col(a) = feet[static_cast<std::size_t>(k * 4 + a)];
    Matrix12 Ad;
    Matrix12X Bd;
    Vector12 d;
    srb_discrete_model(kMass, kInertia, yaw, r, kG, o.dt, Ad, Bd, d);
    x = Ad * x + Bd * f + d;
    EXPECT_LT((mpc.predicted(k) - x).cwiseAbs().maxCoeff(), 1e-10) << k;
  }
  // every foot in the air: free fall, z(t) = z0 + v t - g t^2 / 2, x, y linear, angles from omega
  ConvexMpc fall(kMass, kInertia, 4, o);
  Scenario air;
  load(fall, air);
  for (int k = 0; k < o.horizon; ++k)
    for (int a = 0; a < 4; ++a) fall.set_contact(k, a, false);
  SrbState y0;
  y0.position = Vector3(0.1, -0.2, 0.5);
  y0.linear_velocity = Vector3(0.3, 0.2, 1.5);
  y0.angular_velocity = Vector3(0.1, -0.2, 0.0);
  ASSERT_EQ(fall.solve(y0), MpcStatus::Optimal);
  for (int k = 0; k < o.horizon; ++k) {
    const double t = (k + 1) * o.dt;
    const Vector12 p = fall.predicted(k);
    EXPECT_NEAR(p(5), 0.5 + 1.5 * t - 0.5 * kG * t * t, 1e-12);
    EXPECT_NEAR(p(3), 0.1 + 0.3 * t, 1e-12);
    EXPECT_NEAR(p(4), -0.2 + 0.2 * t, 1e-12);
    EXPECT_NEAR(p(11), 1.5 - kG * t, 1e-12);
    EXPECT_NEAR(p(0), 0.1 * t, 1e-12);  // yaw 0: Theta' = omega
    EXPECT_NEAR(p(1), -0.2 * t, 1e-12);
    for (int a = 0; a < 4; ++a) EXPECT_EQ(fall.force(k, a).norm(), 0.0);
  }
}

TEST(ConvexMpc, CondensedAndSparseGiveTheSameForces) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  int cases = 0;
  for (int N : {10, 16}) {
    for (Gait g : {Gait::Stand, Gait::Trot, Gait::Bound}) {
      for (int trial = 0; trial < 3; ++trial) {
        ConvexMpcOptions o;
        o.horizon = N;
        o.f_min = trial == 2 ? 10.0 : 0.0;
        o.f_max = trial == 1 ? 120.0 : 500.0;
        ConvexMpcOptions os = o;
        os.formulation = MpcFormulation::Sparse;
        ConvexMpc c(kMass, kInertia, 4, o), s(kMass, kInertia, 4, os);
        Scenario sc;
        sc.gait = g, sc.phase = trial * 3, sc.v = Vector3(0.8 * u(rng), 0.3 * u(rng), 0), sc.wz = 0.5 * u(rng);
        sc.x0 = stand_state(u(rng), u(rng), u(rng));
        std::mt19937 r1(100 + trial), r2(100 + trial);
        load(c, sc, &r1);
        load(s, sc, &r2);
        const SrbState x0 = perturbed(sc, rng, 0.1);
        ASSERT_EQ(c.solve(x0), MpcStatus::Optimal);
        ASSERT_EQ(s.solve(x0), MpcStatus::Optimal);
        double diff = 0;
        for (int k = 0; k < N; ++k)
          for (int a = 0; a < 4; ++a) diff = std::max(diff, (c.force(k, a) - s.force(k, a)).cwiseAbs().maxCoeff());
        const double rel = diff / max_force(c);
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-6) << "N " << N << " gait " << static_cast<int>(g) << " trial " << trial;
        for (int k = 0; k < N; ++k) EXPECT_LT((c.predicted(k) - s.predicted(k)).cwiseAbs().maxCoeff(), 1e-6);
        expect_constraints(c, sc);
        expect_constraints(s, sc);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 18);
  std::printf("condensed vs sparse: worst relative force difference %.2e over %d problems\n", worst, cases);
}

void expect_kkt(const ConvexMpc& mpc) {
  qp::Result r = mpc.last_result();
  Eigen::VectorXd work(std::max({r.x.size(), r.y.size(), r.z.size()}));
  qp::kkt_residuals(mpc.last_problem(), r, work);
  EXPECT_LT(r.dual_residual, 1e-8);
  EXPECT_LT(r.primal_residual, 1e-8);
}

TEST(ConvexMpc, StandingForcesCarryTheWeightEquallyWithinTheConstraints) {
  // At the reference, f = m g / 4 per foot keeps every state on it: with a vanishing force
  // regularisation that is the optimum, on every step of the horizon but the last, whose force
  // reaches only x_N through dt / m (its share of the cost stays comparable to alpha longest).
  for (MpcFormulation f : {MpcFormulation::Condensed, MpcFormulation::Sparse}) {
    ConvexMpcOptions o;
    o.formulation = f, o.alpha = 1e-9;
    ConvexMpc mpc(kMass, kInertia, 4, o);
    Scenario s;
    load(mpc, s);
    ASSERT_EQ(mpc.solve(SrbState::from_vector(s.x0)), MpcStatus::Optimal);
    for (int k = 0; k < o.horizon; ++k) {
      const double tol = k + 1 < o.horizon ? 1e-4 : 2e-3;
      Vector3 sum = Vector3::Zero();
      for (int a = 0; a < 4; ++a) sum += mpc.force(k, a);
      EXPECT_NEAR(sum.z(), kMass * kG, tol * kMass * kG) << to_string(f) << " step " << k;
      for (int a = 1; a < 4; ++a) EXPECT_NEAR(mpc.force(k, a).z(), mpc.force(k, 0).z(), 1e-6 * kMass * kG) << k << " " << a;
      for (int a = 0; a < 4; ++a) EXPECT_LT(mpc.force(k, a).head<2>().norm(), 1e-6 * kMass * kG);
      EXPECT_LT((mpc.predicted(k) - s.x0).cwiseAbs().maxCoeff(), tol) << k;
    }
    expect_constraints(mpc, s);
    expect_kkt(mpc);
  }
  // The published alpha = 4e-5 makes forces expensive against Q: at the reference the plan lets
  // the body sag towards the horizon's end, the late forces falling below m g and step 0 above
  // it. In closed loop (each solve from the last prediction) the body settles where step 0
  // carries the weight exactly: an equilibrium a little off the reference height (above it: the
  // plan pushes less from higher up).
  for (MpcFormulation f : {MpcFormulation::Condensed, MpcFormulation::Sparse}) {
    ConvexMpcOptions o;
    o.formulation = f;
    ConvexMpc mpc(kMass, kInertia, 4, o);
    Scenario s;
    load(mpc, s);
    SrbState x = SrbState::from_vector(s.x0);
    ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
    double first = 0, last = 0;
    for (int a = 0; a < 4; ++a) first += mpc.force(0, a).z(), last += mpc.force(o.horizon - 1, a).z();
    EXPECT_GT(first, kMass * kG);
    EXPECT_LT(last, kMass * kG);
    for (int t = 0; t < 400; ++t) {
      ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
      x = SrbState::from_vector(mpc.predicted(0));
    }
    ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
    Vector3 sum = Vector3::Zero();
    for (int a = 0; a < 4; ++a) sum += mpc.force(0, a);
    EXPECT_NEAR(sum.z(), kMass * kG, 1e-6 * kMass * kG) << to_string(f);
    EXPECT_LT(sum.head<2>().norm(), 1e-6 * kMass * kG);
    for (int a = 1; a < 4; ++a) EXPECT_NEAR(mpc.force(0, a).z(), mpc.force(0, 0).z(), 1e-6 * kMass * kG);
    EXPECT_LT(x.linear_velocity.norm(), 1e-6);
    const double sag = kHeight - x.position.z();
    EXPECT_LT(std::abs(sag), 0.05);
    EXPECT_LT(x.rpy.norm() + x.position.head<2>().norm(), 1e-6);
    std::printf("%s, published weights: standing equilibrium %.1f mm above the reference (step 0 at the reference: %.1f %% of m g)\n",
                to_string(f), -1e3 * sag, 100 * first / (kMass * kG));
    expect_constraints(mpc, s);
    expect_kkt(mpc);
  }
  // two feet lifted (trot): zero force on them, the diagonal pair carries the weight
  ConvexMpcOptions o;
  o.alpha = 1e-9;
  ConvexMpc mpc(kMass, kInertia, 4, o);
  Scenario s;
  s.gait = Gait::Trot;
  load(mpc, s);
  ASSERT_EQ(mpc.solve(SrbState::from_vector(s.x0)), MpcStatus::Optimal);
  expect_constraints(mpc, s);
  for (int k = 0; k + 1 < o.horizon; ++k) {
    double sum = 0;
    for (int a = 0; a < 4; ++a) sum += mpc.force(k, a).z();
    EXPECT_NEAR(sum, kMass * kG, 1e-4 * kMass * kG) << k;
  }
  EXPECT_EQ(mpc.force(0, 1).norm(), 0.0);
  EXPECT_EQ(mpc.force(0, 2).norm(), 0.0);
  EXPECT_EQ(mpc.force(7, 0).norm(), 0.0);
  expect_kkt(mpc);
}

TEST(ConvexMpc, TightFrictionAndForceBoundsAreRespectedOnEveryStep) {
  // a hard push sideways at low friction and a low f_max: the constraints become active
  for (MpcFormulation f : {MpcFormulation::Condensed, MpcFormulation::Sparse}) {
    ConvexMpcOptions o;
    o.formulation = f, o.mu = 0.2, o.f_min = 5, o.f_max = 60;
    ConvexMpc mpc(kMass, kInertia, 4, o);
    Scenario s;
    s.gait = Gait::Trot, s.v = Vector3(0, 2.0, 0);
    load(mpc, s);
    ASSERT_EQ(mpc.solve(SrbState::from_vector(stand_state())), MpcStatus::Optimal);
    expect_constraints(mpc, s, 1e-8);
    int active = 0;
    for (int k = 0; k < o.horizon; ++k)
      for (int a = 0; a < 4; ++a) {
        const Vector3 F = mpc.force(k, a);
        if (in_contact(s.gait, k, a, 0) && std::abs(std::abs(F.y()) - o.mu * F.z()) < 1e-6) ++active;
      }
    EXPECT_GT(active, 0) << "the friction pyramid should limit the sideways push";
  }
}

TEST(ConvexMpc, VelocityStepGivesForwardForcesAndPredictionTowardsTheReference) {
  ConvexMpc mpc(kMass, kInertia, 4);
  Scenario s;
  s.gait = Gait::Trot, s.v = Vector3(1.0, 0, 0);
  load(mpc, s);
  ASSERT_EQ(mpc.solve(SrbState::from_vector(stand_state())), MpcStatus::Optimal);
  Vector3 sum = Vector3::Zero();
  for (int a = 0; a < 4; ++a) sum += mpc.force(0, a);
  EXPECT_GT(sum.x(), 1.0);  // pushes forward
  const int N = mpc.options().horizon;
  EXPECT_GT(mpc.predicted(N - 1)(9), 0.3);     // vx grows towards 1 m/s
  EXPECT_LT(mpc.predicted(N - 1)(9), 1.2);
  for (int k = 1; k < N; ++k) EXPECT_GE(mpc.predicted(k)(9), mpc.predicted(k - 1)(9) - 1e-9) << k;
  // backwards and sideways: the sign follows
  s.v = Vector3(-1.0, 0, 0);
  load(mpc, s);
  ASSERT_EQ(mpc.solve(SrbState::from_vector(stand_state())), MpcStatus::Optimal);
  sum.setZero();
  for (int a = 0; a < 4; ++a) sum += mpc.force(0, a);
  EXPECT_LT(sum.x(), -1.0);
  // on four feet the stance is symmetric left-right: no sideways force
  s.gait = Gait::Stand, s.v = Vector3(1.0, 0, 0);
  load(mpc, s);
  ASSERT_EQ(mpc.solve(SrbState::from_vector(stand_state())), MpcStatus::Optimal);
  sum.setZero();
  for (int a = 0; a < 4; ++a) sum += mpc.force(0, a);
  EXPECT_GT(sum.x(), 1.0);
  EXPECT_LT(std::abs(sum.y()), 1e-6 * sum.x());
  s.gait = Gait::Trot, s.v = Vector3(0, 0.5, 0);
  load(mpc, s);
  ASSERT_EQ(mpc.solve(SrbState::from_vector(stand_state())), MpcStatus::Optimal);
  sum.setZero();
  for (int a = 0; a < 4; ++a) sum += mpc.force(0, a);
  EXPECT_GT(sum.y(), 0.5);
}

TEST(ConvexMpc, WarmStartEqualsColdAndSolveDoesNotAllocate) {
  ConvexMpcOptions warm, cold;
  cold.qp.warm_start = false;
  ConvexMpc a(kMass, kInertia, 4, warm), b(kMass, kInertia, 4, cold);
  std::mt19937 rng(5);
  Scenario s;
  s.gait = Gait::Trot, s.v = Vector3(1.0, 0, 0);
  SrbState x = SrbState::from_vector(stand_state());
  load(a, s), load(b, s);
  ASSERT_EQ(a.solve(x), MpcStatus::Optimal);  // first solves: outside the counter
  ASSERT_EQ(b.solve(x), MpcStatus::Optimal);
  std::normal_distribution<double> noise(0, 1e-3);
  double worst = 0;
  long allocs = 0;
  for (int t = 0; t < 60; ++t) {
    s.phase = t % 10;
    s.x0 = stand_state(x.position.x(), x.position.y(), 0);
    load(a, s), load(b, s);
    Vector12 xv = a.predicted(0);
    for (int i = 0; i < 12; ++i) xv(i) += noise(rng);
    x = SrbState::from_vector(xv);
    {
      test::Counter counter;
      ASSERT_EQ(a.solve(x), MpcStatus::Optimal);
      allocs += counter.count();
    }
    ASSERT_EQ(b.solve(x), MpcStatus::Optimal);
    double diff = 0;
    for (int k = 0; k < a.horizon(); ++k)
      for (int f = 0; f < 4; ++f) diff = std::max(diff, (a.force(k, f) - b.force(k, f)).cwiseAbs().maxCoeff());
    worst = std::max(worst, diff / max_force(b));
  }
  EXPECT_EQ(allocs, 0);
  EXPECT_LT(worst, 1e-8);
  // the sparse formulation does not allocate either
  ConvexMpcOptions so;
  so.formulation = MpcFormulation::Sparse;
  ConvexMpc sp(kMass, kInertia, 4, so);
  load(sp, s);
  ASSERT_EQ(sp.solve(x), MpcStatus::Optimal);
  s.phase = 3;
  load(sp, s);
  test::Counter counter;
  ASSERT_EQ(sp.solve(x), MpcStatus::Optimal);
  EXPECT_EQ(counter.count(), 0);
}

TEST(ConvexMpc, DeadlineMonitorShortensTheHorizonAndGrowsItBack) {
  ConvexMpcOptions o;
  o.horizon = 10, o.min_horizon = 4, o.budget_us = 1e-3;  // no solve is that fast
  ConvexMpc mpc(kMass, kInertia, 4, o);
  Scenario s;
  s.gait = Gait::Trot;
  load(mpc, s);
  const SrbState x = SrbState::from_vector(stand_state());
  for (int i = 0; i < 20; ++i) {
    const int h = mpc.horizon();
    ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
    EXPECT_EQ(mpc.diagnostics().horizon, h);
    EXPECT_EQ(mpc.horizon(), std::max(4, h - 1));
    EXPECT_EQ(mpc.force(h, 0).norm(), 0.0);  // beyond the horizon used
  }
  EXPECT_EQ(mpc.horizon(), 4);
  EXPECT_EQ(mpc.diagnostics().horizon_shortened, 6);
  EXPECT_EQ(mpc.diagnostics().overruns, 20);
  expect_constraints(mpc, s);
  // a generous budget: back to the full horizon, one step per kGrowAfter fast solves
  ASSERT_TRUE(mpc.set_budget_us(1e9));
  for (int i = 0; i < 6 * ConvexMpc::kGrowAfter; ++i) ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
  EXPECT_EQ(mpc.horizon(), 10);
  EXPECT_EQ(mpc.diagnostics().horizon_shortened, 6);
  EXPECT_FALSE(mpc.set_budget_us(0.0));
  // and a large budget from the start never shortens it
  o.budget_us = 1e9;
  ConvexMpc big(kMass, kInertia, 4, o);
  load(big, s);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(big.solve(x), MpcStatus::Optimal);
  EXPECT_EQ(big.horizon(), 10);
  EXPECT_EQ(big.diagnostics().horizon_shortened, 0);
  EXPECT_EQ(big.diagnostics().overruns, 0);
  // the sparse formulation shortens too (one QP per horizon)
  o.budget_us = 1e-3, o.formulation = MpcFormulation::Sparse;
  ConvexMpc sp(kMass, kInertia, 4, o);
  load(sp, s);
  for (int i = 0; i < 8; ++i) ASSERT_EQ(sp.solve(x), MpcStatus::Optimal);
  EXPECT_EQ(sp.horizon(), 4);
  expect_constraints(sp, s);
}

TEST(ConvexMpc, NonFiniteInputIsReportedWithZeroForces) {
  ConvexMpc mpc(kMass, kInertia, 4);
  Scenario s;
  load(mpc, s);
  const double nan = std::nan("");
  SrbState x = SrbState::from_vector(stand_state());
  ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
  SrbState bad = x;
  bad.linear_velocity.y() = nan;
  EXPECT_EQ(mpc.solve(bad), MpcStatus::InvalidInput);
  for (int k = 0; k < 10; ++k)
    for (int a = 0; a < 4; ++a) {
      EXPECT_TRUE(mpc.force(k, a).allFinite());
      EXPECT_EQ(mpc.force(k, a).norm(), 0.0);
    }
  EXPECT_TRUE(mpc.predicted(0).allFinite());
  bad = x;
  bad.rpy.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(mpc.solve(bad), MpcStatus::InvalidInput);
  Vector12 ref = stand_state();
  ref(5) = nan;
  mpc.set_reference(7, ref);
  EXPECT_EQ(mpc.solve(x), MpcStatus::InvalidInput);
  mpc.set_reference(7, stand_state());
  ASSERT_EQ(mpc.solve(x), MpcStatus::Optimal);
  mpc.set_foot(3, 2, Vector3(nan, 0, 0));
  EXPECT_EQ(mpc.solve(x), MpcStatus::InvalidInput);
  mpc.set_contact(3, 2, false);  // a foot in the air: its position is not used
  EXPECT_EQ(mpc.solve(x), MpcStatus::Optimal);
  EXPECT_EQ(mpc.diagnostics().invalid_inputs, 4);
  // indices out of range: refused, nothing stored
  EXPECT_FALSE(mpc.set_reference(10, ref));
  EXPECT_FALSE(mpc.set_reference(-1, ref));
  EXPECT_FALSE(mpc.set_contact(0, 4, true));
  EXPECT_FALSE(mpc.set_foot(0, -1, Vector3::Zero()));
  EXPECT_EQ(mpc.force(0, 7).norm(), 0.0);
}

TEST(ConvexMpc, FailedQpFallsBackOnThePreviousPlanThenOnTheWeight) {
  // qp max_iterations = 1: the solver stops after the first active-set change, so it solves only
  // a QP whose unconstrained optimum is feasible. f_min above a quarter of the weight puts the
  // bounds in the working set: that QP cannot return Solved
  ConvexMpcOptions o;
  o.f_min = 0.4 * kMass * kG, o.qp.max_iterations = 1;
  ConvexMpc mpc(kMass, kInertia, 4, o);
  Scenario s;
  load(mpc, s);
  const SrbState x = SrbState::from_vector(stand_state());
  ASSERT_EQ(mpc.solve(x), MpcStatus::Fallback);
  EXPECT_NE(mpc.diagnostics().qp_status, qp::SolveStatus::Solved);
  EXPECT_EQ(mpc.diagnostics().fallbacks, 1);
  // no previous plan: the weight shared, clamped to f_min
  for (int k = 0; k < o.horizon; ++k)
    for (int a = 0; a < 4; ++a) EXPECT_LT((mpc.force(k, a) - Vector3(0, 0, o.f_min)).norm(), 1e-12);
  // a trot with f_min = 0: the weight shared by the stance pair
  ConvexMpcOptions t = o;
  t.f_min = 0;
  ConvexMpc trot(kMass, kInertia, 4, t);
  Scenario st;
  st.gait = Gait::Trot, st.v = Vector3(0, 0, 0);
  load(trot, st);
  SrbState up = x;
  up.linear_velocity.z() = 5.0;  // flying up: the free optimum pulls (fz < 0), the bounds must enter
  ASSERT_EQ(trot.solve(up), MpcStatus::Fallback);
  for (int k = 0; k < t.horizon; ++k)
    for (int a = 0; a < 4; ++a) {
      const double expect = in_contact(Gait::Trot, k, a, 0) ? 0.5 * kMass * kG : 0.0;
      EXPECT_LT((trot.force(k, a) - Vector3(0, 0, expect)).norm(), 1e-12) << k << " " << a;
    }
  // an Optimal plan, then a failure: the plan shifted by one step where the contacts match
  ConvexMpcOptions p;
  p.qp.max_iterations = 1, p.qp.warm_start = false;
  ConvexMpc shift(kMass, kInertia, 4, p);
  Scenario calm;
  calm.gait = Gait::Trot;
  load(shift, calm);
  ASSERT_EQ(shift.solve(x), MpcStatus::Optimal) << "the free optimum of a calm stance is feasible";
  Matrix3X before(3, 40);
  for (int k = 0; k < 10; ++k)
    for (int a = 0; a < 4; ++a) before.col(k * 4 + a) = shift.force(k, a);
  calm.phase = 1;  // the schedule advanced by one step
  load(shift, calm);
  SrbState hard = x;
  hard.linear_velocity.z() = 5.0;  // flying up: the free optimum pulls (fz < 0)
  ASSERT_EQ(shift.solve(hard), MpcStatus::Fallback);
  int shifted = 0;
  for (int k = 0; k + 1 < 10; ++k) {
    for (int a = 0; a < 4; ++a) {
      EXPECT_LT((shift.force(k, a) - before.col((k + 1) * 4 + a)).norm(), 1e-12) << k << " " << a;
      ++shifted;
    }
  }
  EXPECT_EQ(shifted, 36);
  // the last step has no previous plan: the weight shared
  for (int a = 0; a < 4; ++a)
    EXPECT_NEAR(shift.force(9, a).z(), in_contact(Gait::Trot, 9, a, 1) ? 0.5 * kMass * kG : 0.0, 1e-12);
  for (int k = 0; k < 10; ++k)
    for (int a = 0; a < 4; ++a) EXPECT_TRUE(shift.force(k, a).allFinite());
  EXPECT_TRUE(shift.predicted(9).allFinite());
}

TEST(ConvexMpc, ConstructorRejectsBadArgumentsNamingThem) {
  auto throws_naming = [](const std::string& field, auto make) {
    try {
      make();
      ADD_FAILURE() << field << ": no throw";
    } catch (const ArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  throws_naming("mass", [] { ConvexMpc(0.0, kInertia, 4); });
  throws_naming("mass", [] { ConvexMpc(std::nan(""), kInertia, 4); });
  throws_naming("inertia", [] { ConvexMpc(kMass, Matrix3::Zero(), 4); });
  throws_naming("inertia", [] { ConvexMpc(kMass, Vector3(1, -1, 1).asDiagonal().toDenseMatrix(), 4); });
  throws_naming("inertia", [] {
    Matrix3 I = kInertia;
    I(0, 1) = 0.01;
    ConvexMpc(kMass, I, 4);
  });
  throws_naming("nfeet", [] { ConvexMpc(kMass, kInertia, 0); });
  auto with = [](auto edit) {
    ConvexMpcOptions o;
    edit(o);
    ConvexMpc(kMass, kInertia, 4, o);
  };
  throws_naming("horizon", [&] { with([](ConvexMpcOptions& o) { o.horizon = 0; }); });
  throws_naming("dt", [&] { with([](ConvexMpcOptions& o) { o.dt = -0.01; }); });
  throws_naming("mu", [&] { with([](ConvexMpcOptions& o) { o.mu = 0; }); });
  throws_naming("f_min", [&] { with([](ConvexMpcOptions& o) { o.f_min = -1; }); });
  throws_naming("f_max", [&] { with([](ConvexMpcOptions& o) { o.f_min = 100, o.f_max = 50; }); });
  throws_naming("weights[5]", [&] { with([](ConvexMpcOptions& o) { o.weights[5] = -1; }); });
  throws_naming("alpha", [&] { with([](ConvexMpcOptions& o) { o.alpha = 0; }); });
  throws_naming("budget_us", [&] { with([](ConvexMpcOptions& o) { o.budget_us = 0; }); });
  throws_naming("min_horizon", [&] { with([](ConvexMpcOptions& o) { o.min_horizon = 11; }); });
}

}  // namespace
}  // namespace sinew::locomotion
