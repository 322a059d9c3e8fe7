// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The divergent component of motion (DCM, or capture point) of the linear inverted pendulum:
// its reference through a ZMP plan, its tracking law, and the pendulum itself.
//
// Linear inverted pendulum (LIP), CoM x at constant height z above the ZMP plane, omega^2 = g / z:
//   x'' = omega^2 (x - p)            p: the ZMP
//   xi  = x + x' / omega             the DCM (Englsberger, Ott and Albu-Schaeffer, IEEE T-RO 2015)
//   xi' = omega (xi - p),  x' = omega (xi - x)
// The DCM diverges from the ZMP and the CoM converges to the DCM: controlling xi is enough.
//
// Reference (DcmPlanner): the ZMP plan is piecewise linear in time (constant on a stance foot in
// single support, moving linearly from one foot to the next in double support), and the DCM
// reference is the one bounded solution of xi' = omega (xi - p), found backwards from the end of
// the plan, where the ZMP stays and xi = p. On a segment p(s) = p0 + b (s - t0), s in [t0, t1]:
//   xi(t) = p(t) + b / omega + exp(omega (t - t1)) (xi(t1) - p(t1) - b / omega)
// This is the reverse recursion of Englsberger 2015 with its double-support blending replaced by
// the exact DCM of a linear ZMP transfer: the reference is consistent with the pendulum
// everywhere, so a pendulum that starts on it stays on it with p = p_ref (tested).
//
// Tracking (DcmTracker), the law of Englsberger 2015 and of Caron's lipm_walking_controller: with
// e = xi - xi_ref and a leaky integral I' = e - I / tau (tau: the integrator's time constant),
//   p_cmd = p_ref + (1 + kp / omega) e + (ki / omega) I + (kd / omega) e'
// gives e' = -kp e - ki I - kd e' on the pendulum. p_cmd is then projected on the support
// polygon (the ZMP limits); the integral does not grow while the command is projected.
#include <vector>

#include "sinew/locomotion/zmp.hpp"

namespace sinew::locomotion {

using Vector2 = Eigen::Vector2d;

/// omega = sqrt(g / z) of a pendulum of height z (> 0) under gravity g (> 0); throws ArgumentError.
double lip_omega(double height, double gravity = 9.81);

/// The state of a LIP in the plane: CoM position and velocity.
struct LipState {
  Vector2 x = Vector2::Zero(), v = Vector2::Zero();
  Vector2 dcm(double omega) const noexcept { return x + v / omega; }
};

/// The pendulum over dt with the ZMP p held (exact solution), plus an impulse-free external
/// force per unit mass `accel` (a push), also held.
LipState lip_step(const LipState& s, const Vector2& p, double omega, double dt, const Vector2& accel = Vector2::Zero()) noexcept;

/// The DCM reference of a piecewise-linear ZMP plan. Setup allocates (capacity); plan() and
/// sample() do not.
class DcmPlanner {
 public:
  struct Sample {
    Vector2 zmp = Vector2::Zero(), dcm = Vector2::Zero(), dcm_velocity = Vector2::Zero();
  };
  explicit DcmPlanner(double omega = 3.5, int capacity = 512);
  double omega() const noexcept { return omega_; }
  /// Throws ArgumentError for omega <= 0 or not finite.
  void set_omega(double omega);
  /// The plan starts at time t0 (s) with the ZMP at p0.
  void reset(double t0, const Vector2& p0) noexcept;
  /// Appends a segment of `duration` (>= 0) ending at ZMP p_end (linear from the previous end);
  /// false when the capacity is full or the duration is negative or not finite.
  bool append(double duration, const Vector2& p_end) noexcept;
  /// The reverse recursion over the segments (call after the last append).
  void plan() noexcept;
  /// The reference at time t (before the start: the start; after the end: at rest on the last ZMP).
  Sample sample(double t) const noexcept;
  double start_time() const noexcept { return t_.empty() ? 0.0 : t_.front(); }
  double end_time() const noexcept { return t_.empty() ? 0.0 : t_[static_cast<std::size_t>(n_)]; }
  int segments() const noexcept { return n_; }

 private:
  double omega_;
  int n_ = 0;
  std::vector<double> t_;       // n_ + 1 knot times
  std::vector<Vector2> p_, xi_;  // ZMP and DCM at the knots
};

struct DcmGains {
  double kp = 5.0, ki = 10.0, kd = 0.0;
  double integrator_time_constant = 10.0;  ///< s; the integral forgets over this time
};

/// The DCM tracking law with ZMP limits. No allocation.
class DcmTracker {
 public:
  /// Throws ArgumentError for a negative or non-finite gain, omega <= 0, a time constant <= 0.
  DcmTracker(double omega, const DcmGains& gains = {});
  /// The ZMP command for the measured DCM against the reference (dcm_ref, zmp_ref), projected on
  /// `limits` when it has vertices (an empty polygon leaves it free); integrates over dt.
  Vector2 compute(const Vector2& dcm, const Vector2& dcm_ref, const Vector2& zmp_ref, const SupportPolygon& limits,
                  double dt) noexcept;
  void reset() noexcept;
  const Vector2& integral() const noexcept { return integral_; }
  /// True when the last command was projected on the limits.
  bool saturated() const noexcept { return saturated_; }
  /// The last command before the projection.
  const Vector2& unconstrained() const noexcept { return raw_; }
  const DcmGains& gains() const noexcept { return g_; }
  double omega() const noexcept { return omega_; }

 private:
  double omega_;
  DcmGains g_;
  Vector2 integral_ = Vector2::Zero(), last_error_ = Vector2::Zero(), raw_ = Vector2::Zero();
  bool have_last_ = false, saturated_ = false;
};

}  // namespace sinew::locomotion
