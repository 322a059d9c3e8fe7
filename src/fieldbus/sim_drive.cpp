// SPDX-License-Identifier: BSD-3-Clause
// Simulated CiA 402 drive. Loops (per drive period, 4 sub-steps of the motor):
//   CSP: tau = Kp (q* - q) + Kd (dq*_ff - dq), dq*_ff from the change of the target position
//   CSV: tau = Kd (dq* - dq)        CST: tau = 0x6071 / 1000 * rated torque
// with Kp = J w^2, Kd = 2 J w (critically damped at the position bandwidth w, J the motor's
// inertia at the joint); tau is clamped to the motor's peak torque. Quick stop (option 2):
// decelerate at quick_stop_decel, then switch on disabled.
#include "sinew/fieldbus/sim_drive.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::fieldbus {

using namespace cia402;

SimDrive::SimDrive(const MotorParams& p) : p_(p), load_(p.load) {
  od.add(0x1000, 0, 32, false, false, 0x00020192);  // device type: CiA 402 servo drive
  od.add_string(0x1008, 0, "sinew simulated CiA 402 drive");  // manufacturer device name
  od.add_string(0x1009, 0, "sim-1");                          // hardware version
  od.add_string(0x100A, 0, "0.1.0");                          // software version
  od.add(0x1018, 0, 8, false, false, 4);
  od.add(0x1018, 1, 32, false, false, 0x00000AB5);  // vendor (simulated)
  od.add(0x1018, 2, 32, false, false, 0x00000402);
  od.add(0x1018, 3, 32, false, false, 1);
  od.add(0x1018, 4, 32, false, false, 0);
  for (std::uint16_t idx : {std::uint16_t(0x1600), std::uint16_t(0x1A00)}) {
    od.add(idx, 0, 8, true, false, 0);
    for (std::uint8_t s = 1; s <= 8; ++s) od.add(idx, s, 32, true, false, 0);
  }
  for (std::uint16_t idx : {std::uint16_t(0x1C12), std::uint16_t(0x1C13)}) {
    od.add(idx, 0, 8, true, false, 1);
    od.add(idx, 1, 16, true, false, idx == 0x1C12 ? 0x1600 : 0x1A00);
  }
  od.add(obj::ErrorCode, 0, 16, false, true, 0);
  od.add(obj::Controlword, 0, 16, true, true, 0);
  od.add(obj::Statusword, 0, 16, false, true, 0);
  od.add(obj::ModesOfOperation, 0, 8, true, true, std::uint8_t(Mode::CSP));
  od.add(obj::ModesDisplay, 0, 8, false, true, std::uint8_t(Mode::CSP));
  od.add(obj::PositionActual, 0, 32, false, true, 0);
  od.add(obj::VelocityActual, 0, 32, false, true, 0);
  od.add(obj::TargetTorque, 0, 16, true, true, 0);
  od.add(obj::TorqueActual, 0, 16, false, true, 0);
  od.add(obj::TargetPosition, 0, 32, true, true, 0);
  od.add(obj::TargetVelocity, 0, 32, true, true, 0);
  cw_ = od.find(obj::Controlword, 0);
  sw_ = od.find(obj::Statusword, 0);
  mode_ = od.find(obj::ModesOfOperation, 0);
  mode_disp_ = od.find(obj::ModesDisplay, 0);
  tpos_ = od.find(obj::TargetPosition, 0);
  tvel_ = od.find(obj::TargetVelocity, 0);
  ttrq_ = od.find(obj::TargetTorque, 0);
  apos_ = od.find(obj::PositionActual, 0);
  avel_ = od.find(obj::VelocityActual, 0);
  atrq_ = od.find(obj::TorqueActual, 0);
  err_code_ = od.find(obj::ErrorCode, 0);
  sw_->value = statusword_for(state_);
}

void SimDrive::disable() noexcept {
  if (state_ != State::Fault && state_ != State::FaultReactionActive) state_ = State::SwitchOnDisabled;
  sw_->value = statusword_for(state_);
  have_prev_target_ = false;
}

void SimDrive::step(double dt) noexcept {
  const auto cw = static_cast<std::uint16_t>(cw_->value);
  if (fault_pending_) {
    state_ = State::FaultReactionActive;
    err_code_->value = fault_pending_;
    fault_pending_ = 0;
  } else {
    const State before = state_;
    state_ = next_state(state_, cw, prev_cw_);
    if (before == State::Fault && state_ != State::Fault) err_code_->value = 0;
  }
  prev_cw_ = cw;
  DriveMotor& motor = this->motor();
  const double J = motor.inertia();
  const double w = 2 * M_PI * p_.bandwidth_hz, Kp = J * w * w, Kd = 2 * J * w;
  const double peak = motor.peak_torque();
  const auto mode = static_cast<Mode>(static_cast<std::int8_t>(mode_->value));
  const double target = static_cast<std::int32_t>(tpos_->value) / p_.counts_per_rad;
  const double dq_ff = have_prev_target_ && dt > 0 ? (target - prev_target_) / dt : 0.0;
  const bool enabled = state_ == State::OperationEnabled;
  have_prev_target_ = enabled && mode == Mode::CSP;
  prev_target_ = target;
  if (enabled && mode == Mode::CSP) {
    err_ = std::abs(target - motor.position());
    max_err_ = std::max(max_err_, err_);
  }
  const int sub = 4;
  const double h = dt / sub;
  for (int i = 0; i < sub; ++i) {
    const double q = motor.position(), v = motor.velocity();
    double tau = 0;
    if (enabled && mode == Mode::CSP) tau = Kp * (target - q) + Kd * (dq_ff - v);
    else if (enabled && mode == Mode::CSV) tau = Kd * (static_cast<std::int32_t>(tvel_->value) / p_.counts_per_rad - v);
    else if (enabled && mode == Mode::CST) tau = static_cast<std::int16_t>(ttrq_->value) * 1e-3 * p_.rated_torque;
    else if (state_ == State::QuickStopActive) tau = -std::copysign(std::min(peak, J * p_.quick_stop_decel), v);
    tau_ = std::clamp(tau, -peak, peak);
    motor.step(tau_, h);
    if (state_ == State::QuickStopActive && motor.velocity() * v <= 0) motor.set_state(motor.position(), 0.0);  // stopped
  }
  if (state_ == State::QuickStopActive && motor.velocity() == 0) state_ = State::SwitchOnDisabled;
  sw_->value = statusword_for(state_);
  mode_disp_->value = mode_->value;
  apos_->value = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(motor.position() * p_.counts_per_rad)));
  avel_->value = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(motor.velocity() * p_.counts_per_rad)));
  atrq_->value = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(tau_ / p_.rated_torque * 1e3)));
}

}  // namespace sinew::fieldbus
