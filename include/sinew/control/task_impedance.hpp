// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Task-space (Cartesian) impedance control of one frame: the frame behaves like
//   Md (x'' - x_d'') + D (x' - x_d') + K (x - x_d) = F_ext + F_ff
// for the environment's wrench F_ext on the robot and a feed-forward wrench F_ff that the robot
// applies (Hogan 1985; Siciliano et al. 2009, section 9.3; Ott 2008, "Cartesian impedance control
// of redundant and flexible-joint robots"). Pose error e = [p_d - p; log3(R_d R^T)] (world axes),
// J the LOCAL_WORLD_ALIGNED Jacobian, h = C qd + G, Lambda = (J M^-1 J^T + lambda^2 I)^-1, and
// N^T = I - J^T Lambda J M^-1 (dynamically consistent null space of a redundant arm). Three forms:
//  - JacobianTranspose (compliance control, no model of the inertia, no force sensor):
//      tau = J^T (K e + D (xd_d - J qd) + F_ff) + h + N^T tau0
//    At rest the deflection is exactly x - x_d = K^-1 F_ext; the transient has the robot's own
//    task inertia Lambda(q). The robust form used on most torque-controlled arms.
//  - JacobianInverse (inverse dynamics through a damped pseudo-inverse J# = J^T (J J^T + lambda^2 I)^-1):
//      xdd* = xdd_d + Md^-1 (K e + D (xd_d - J qd) + F_ff + F_ext)
//      tau  = M (J# (xdd* - Jdot qd) + (I - J# J) M^-1 tau0) + h - J^T F_ext
//    With the measured F_ext the closed loop is the impedance above exactly (full-rank J,
//    lambda = 0); without a sensor (F_ext = 0 passed) it is shaped by Md Lambda^-1.
//  - OperationalSpace (the form tau = J^T Lambda xdd* + J^T mu + G + N^T tau0, mu the task-space
//    Coriolis force, here carried in joint space by h):
//      with Md:     tau = J^T (Lambda (xdd* - Jdot qd) - F_ext) + h + N^T tau0      (inertia shaping)
//      without Md:  tau = J^T (Lambda (xdd_d - Jdot qd) + K e + D (xd_d - J qd) + F_ff) + h + N^T tau0
//    Without Md the robot keeps its natural inertia Lambda and needs no force sensor.
// Damping: D given per axis, or critical: D = 2 zeta sqrt(Md K) in matrix form (critical_damping.hpp)
// with Md = Lambda(q) when no desired inertia is set, recomputed every tick. lambda > 0 damps the
// inverses near singularities. tick() is noexcept and allocation-free; tau is clamped to the
// Model's effort limits (saturated() counts the clipped joints) unless set_torque_limits(false).
#include <cstdint>
#include <memory>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew::control {
namespace detail {
class TaskFrame;
}

/// Stiffness and damping of a task-space impedance ([linear; angular], N/m, Ns/m, Nm/rad, Nms/rad).
struct Impedance {
  Vector6 K = Vector6::Zero();
  Vector6 D = Vector6::Zero();  ///< ignored when critical
  bool critical = false;        ///< D = 2 zeta sqrt(Md K) (matrix form), every tick
  double zeta = 1.0;
};

/// The reference of a task-space controller: pose, twist and acceleration (world axes), and the
/// wrench the robot should apply (feed-forward).
struct TaskReference {
  SE3 pose;
  Vector6 velocity = Vector6::Zero();
  Vector6 acceleration = Vector6::Zero();
  Vector6 wrench = Vector6::Zero();
};

class TaskImpedanceController {
 public:
  enum class Form : std::uint8_t { JacobianTranspose, JacobianInverse, OperationalSpace };
  /// Throws ArgumentError on a bad frame, negative or non-finite gains, or lambda < 0.
  TaskImpedanceController(const Model& model, int frame, Form form, const Impedance& gains, double lambda = 0.0);
  ~TaskImpedanceController();
  TaskImpedanceController(TaskImpedanceController&&) noexcept;

  /// New gains (variable impedance); returns false and keeps the old ones when invalid.
  bool set_gains(const Impedance& gains) noexcept;
  /// Desired inertia Md (diagonal, > 0) for the JacobianInverse and OperationalSpace forms;
  /// clear_desired_inertia() returns to the natural inertia Lambda(q).
  void set_desired_inertia(const Vector6& Md);
  void clear_desired_inertia() noexcept { has_md_ = false; }
  void set_torque_limits(bool on) noexcept { limit_torque_ = on; }

  /// tau (nv) for the state (q, qd), the reference, the measured external wrench on the robot at
  /// the frame (world axes; zeros without a sensor) and a null-space torque tau0 (nv). Returns
  /// false (tau NaN) when M or the task inertia is not positive definite.
  bool tick(ConstVectorRef q, ConstVectorRef qd, const TaskReference& ref, const Vector6& F_ext, ConstVectorRef tau0,
            VectorRef tau) noexcept;
  void reset() noexcept;

  const Impedance& gains() const { return gains_; }
  Form form() const { return form_; }
  int saturated() const noexcept { return saturated_; }      ///< joints clipped by the last tick
  const Vector6& error() const;                               ///< e of the last tick
  const Matrix6& damping() const { return D_; }               ///< D used by the last tick
  const Matrix6& task_inertia() const { return Lambda_; }     ///< Lambda(q) of the last tick
  const SE3& pose() const;                                    ///< frame pose at the last tick

 private:
  Form form_;
  Impedance gains_;
  double lambda_;
  bool has_md_ = false, limit_torque_ = true;
  Vector6 Md_ = Vector6::Ones();
  int saturated_ = 0;
  Matrix6 D_ = Matrix6::Zero(), Lambda_ = Matrix6::Zero();
  std::unique_ptr<detail::TaskFrame> task_;
  VectorX f_, y_;
  MatrixX JJt_pinv_;  // nv x 6: J#
};

}  // namespace sinew::control
