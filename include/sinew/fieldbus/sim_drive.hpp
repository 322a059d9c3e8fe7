// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A simulated CiA 402 servo drive: object dictionary (device type 0x1000 = 0x00020192, identity
// 0x1018, PDO mapping 0x1600 / 0x1A00 and assignment 0x1C12 / 0x1C13, the drive objects), the
// power state machine, and the drive's own position / velocity / torque loops in CSP, CSV and
// CST, which command the torque of its motor (a DriveMotor: the built-in InertiaLoad unless one
// is plugged in).
#include <cstdint>

#include "sinew/fieldbus/cia402.hpp"
#include "sinew/fieldbus/drive_motor.hpp"
#include "sinew/fieldbus/object_dictionary.hpp"

namespace sinew::fieldbus {

struct MotorParams {
  InertiaLoadParams load;         ///< the built-in motor's inertia, friction and torque limit
  double rated_torque = 20.0;     ///< N m at the joint; 0x6071 / 0x6077 are in thousandths of it
  double counts_per_rad = 131072.0 / 6.283185307179586;  ///< 17-bit encoder at the joint
  double bandwidth_hz = 20.0;     ///< position loop
  double quick_stop_decel = 50;   ///< rad/s^2
};

class SimDrive {
 public:
  explicit SimDrive(const MotorParams& p = {});
  SimDrive(SimDrive&&) = default;  // the entry pointers below stay valid: they point into od's heap buffer
  SimDrive(const SimDrive&) = delete;
  SimDrive& operator=(const SimDrive&) = delete;

  ObjectDictionary od;
  /// One drive period: reads the command objects, steps the state machine and the motor, writes
  /// the feedback objects.
  void step(double dt) noexcept;
  /// Forced torque off (process data no longer valid: the slave left OP).
  void disable() noexcept;
  void inject_fault(std::uint16_t error_code = 0x7300) noexcept { fault_pending_ = error_code; }
  /// Drives `motor` from now on instead of the built-in load (nullptr: back to it). The motor is
  /// not owned and must outlive its use.
  void plug(DriveMotor* motor) noexcept { plugged_ = motor; }
  DriveMotor& motor() noexcept { return plugged_ ? *plugged_ : static_cast<DriveMotor&>(load_); }
  const DriveMotor& motor() const noexcept { return plugged_ ? *plugged_ : static_cast<const DriveMotor&>(load_); }

  cia402::State state() const noexcept { return state_; }
  double position() const noexcept { return motor().position(); }
  double velocity() const noexcept { return motor().velocity(); }
  double torque() const noexcept { return tau_; }
  /// |commanded - actual| position at the last step in operation enabled (rad), and its maximum.
  double tracking_error() const noexcept { return err_; }
  double max_tracking_error() const noexcept { return max_err_; }
  void reset_tracking() noexcept { max_err_ = 0; }

 private:
  MotorParams p_;
  cia402::State state_ = cia402::State::NotReadyToSwitchOn;
  std::uint16_t prev_cw_ = 0;
  std::uint16_t fault_pending_ = 0;
  InertiaLoad load_;
  DriveMotor* plugged_ = nullptr;
  double tau_ = 0, prev_target_ = 0, err_ = 0, max_err_ = 0;
  bool have_prev_target_ = false;
  OdEntry *cw_, *sw_, *mode_, *mode_disp_, *tpos_, *tvel_, *ttrq_, *apos_, *avel_, *atrq_, *err_code_;
};

}  // namespace sinew::fieldbus
