// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a simulated drive moves: one joint under a torque. The fieldbus layer holds no robot math,
// so the motor is plugged in from above (a program plugs a motor and joint model of its choice,
// such as the control layer's geared joint with Coulomb friction). Without one, a drive moves its
// InertiaLoad: a rigid inertia on a viscous bearing,
//   J qdd = tau - b qd,   |tau| <= tau_peak,   semi-implicit Euler (qd first, then q with it).
namespace sinew::fieldbus {

class DriveMotor {
 public:
  virtual ~DriveMotor() = default;
  /// Advances by dt under the joint torque tau (already within peak_torque()). noexcept, no allocation.
  virtual void step(double tau, double dt) noexcept = 0;
  /// Sets the state (a stop: set_state(position(), 0)).
  virtual void set_state(double q, double v) noexcept = 0;
  virtual double position() const noexcept = 0;  ///< rad
  virtual double velocity() const noexcept = 0;  ///< rad/s
  /// Inertia seen at the joint [kg m^2]: the drive's position and velocity gains scale with it.
  virtual double inertia() const noexcept = 0;
  /// The drive's torque limit at the joint [N m] (its current limit times the torque constant).
  virtual double peak_torque() const noexcept = 0;
};

struct InertiaLoadParams {
  double J = 1.0;             ///< kg m^2
  double b = 0.1;             ///< N m s / rad
  double peak_torque = 100.0; ///< N m
};

class InertiaLoad final : public DriveMotor {
 public:
  explicit InertiaLoad(const InertiaLoadParams& p = {}) : p_(p) {}
  void step(double tau, double dt) noexcept override {
    v_ += (tau - p_.b * v_) / p_.J * dt;
    q_ += v_ * dt;
  }
  void set_state(double q, double v) noexcept override { q_ = q, v_ = v; }
  double position() const noexcept override { return q_; }
  double velocity() const noexcept override { return v_; }
  double inertia() const noexcept override { return p_.J; }
  double peak_torque() const noexcept override { return p_.peak_torque; }

 private:
  InertiaLoadParams p_;
  double q_ = 0.0, v_ = 0.0;
};

}  // namespace sinew::fieldbus
