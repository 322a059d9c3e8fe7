// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Admittance control: the measured external wrench drives a virtual mass-damper-spring whose
// displacement x_c offsets the reference of an inner, stiff position controller (Siciliano et al.
// 2009, section 9.4; the usual scheme on position-controlled industrial arms):
//   Ma x_c'' + Da x_c' + Ka x_c = F_ext            (per axis, [linear; angular], world axes)
//   reference pose:  p_r = p_d + x_c,lin,   R_r = exp3(x_c,ang) R_d
// The virtual dynamics are discretised exactly for a wrench held over each sample (zero-order
// hold): [x; x']_{k+1} = Phi [x; x']_k + Gamma F_k with [Phi Gamma; 0 1] = exp([A B; 0 0] Ts),
// A = [0 1; -Ka/Ma -Da/Ma], B = [0; 1/Ma], so the filter is the continuous system at the sample
// instants, at any Ts. At rest x_c = Ka^-1 F_ext: the commanded compliance, as long as the inner
// loop is much stiffer than Ka. Ka = 0 gives a pure damper (free motion under the hand). The
// rotational offset is a rotation vector composed on the left (world axes), exact for a fixed
// axis and the usual small-angle reading otherwise. tick() is noexcept and allocation-free.
#include <array>
#include <limits>

#include "sinew/control/task_impedance.hpp"

namespace sinew::control {

struct AdmittanceParams {
  Vector6 M = Vector6::Ones();         ///< virtual mass / inertia (> 0)
  Vector6 D = Vector6::Constant(50.0); ///< damping (>= 0)
  Vector6 K = Vector6::Constant(200.0);///< stiffness (>= 0)
  /// Largest |x_c| per axis (a workspace bound for the reference): the offset stops there, its
  /// velocity into the bound is dropped, and saturated() reports it.
  Vector6 max_offset = Vector6::Constant(std::numeric_limits<double>::infinity());
};

class Admittance {
 public:
  /// Throws ArgumentError on non-positive masses, negative gains or a non-positive Ts.
  Admittance(const AdmittanceParams& params, double Ts);
  /// Advances the virtual system by Ts under F_ext (held over the sample).
  void tick(const Vector6& F_ext) noexcept;
  void reset() noexcept;
  /// The reference for the inner loop: the nominal pose displaced by x_c, with x_c' and x_c''
  /// as its twist and acceleration (and the nominal's feed-forward wrench).
  TaskReference reference(const TaskReference& nominal) const noexcept;

  const Vector6& offset() const { return x_; }        ///< x_c
  const Vector6& velocity() const { return xd_; }     ///< x_c'
  const Vector6& acceleration() const { return xdd_; }///< x_c''
  const AdmittanceParams& params() const { return p_; }
  /// Axes held at max_offset by the last tick.
  int saturated() const noexcept { return saturated_; }
  double Ts() const { return Ts_; }

 private:
  AdmittanceParams p_;
  double Ts_;
  std::array<Eigen::Matrix<double, 2, 3>, 6> discrete_;  // per axis [Phi Gamma]
  Vector6 x_ = Vector6::Zero(), xd_ = Vector6::Zero(), xdd_ = Vector6::Zero();
  int saturated_ = 0;
};

}  // namespace sinew::control
