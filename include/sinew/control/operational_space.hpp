// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Operational-space control of one frame (Khatib 1987; Siciliano et al. 2009, section 9.6):
//   Lambda = (J M^-1 J^T + lambda^2 I)^-1          task-space inertia (damped near singularities)
//   xdd*   = xdd_d + K e + D (xd_d - J qd)           e = [p_d - p; log3(R_d R^T)] (world axes)
//   tau    = J^T Lambda (xdd* - Jdot qd) + h(q, qd) + N^T tau0,
//   N^T    = I - J^T Jbar^T,  Jbar = M^-1 J^T Lambda  (dynamically consistent null space)
// With lambda = 0 and the exact model, the frame's acceleration (LOCAL_WORLD_ALIGNED, [linear;
// angular]) is exactly xdd* whatever tau0 is: the task is decoupled and tau0 acts in the null space.
// J is the frame's LOCAL_WORLD_ALIGNED Jacobian, Jdot qd its classical-acceleration bias. The
// controller owns its Data and buffers: tick() is noexcept and does not allocate. tau is clamped
// to the Model's effort limits (saturated() tells how many joints were clipped) unless
// set_torque_limits(false).
#include "sinew/model/configuration.hpp"
#include <memory>

#include "sinew/model/data.hpp"

namespace sinew::control {
namespace detail {
class TaskFrame;
}

class OperationalSpaceController {
 public:
  /// K, D: 6 gains each ([linear; angular]); damping lambda of the task inertia's inverse.
  OperationalSpaceController(const Model& model, int frame, const Vector6& K, const Vector6& D, double lambda = 0.0);
  ~OperationalSpaceController();
  OperationalSpaceController(OperationalSpaceController&&) noexcept;
  /// tau for the state (q, qd), the goal pose, twist and acceleration (world axes), and tau0 (nv).
  /// Returns false (tau NaN) when M or J M^-1 J^T + lambda^2 I is not positive definite (a
  /// singular task without damping): numerical failure is a status, never a silent torque.
  bool tick(ConstVectorRef q, ConstVectorRef qd, const SE3& goal, const Vector6& xd_d, const Vector6& xdd_d,
            ConstVectorRef tau0, VectorRef tau) noexcept;
  /// The commanded task acceleration xdd* of the last tick.
  const Vector6& commanded_acceleration() const { return xdd_star_; }
  void set_torque_limits(bool on) noexcept { limit_torque_ = on; }
  /// Joints clipped at their effort limit by the last tick.
  int saturated() const noexcept { return saturated_; }
  void reset() noexcept { xdd_star_.setZero(), saturated_ = 0; }

 private:
  Vector6 K_, D_, xdd_star_ = Vector6::Zero();
  double lambda_;
  bool limit_torque_ = true;
  int saturated_ = 0;
  std::unique_ptr<detail::TaskFrame> task_;
  VectorX f_;
};

}  // namespace sinew::control
