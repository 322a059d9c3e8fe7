// SPDX-License-Identifier: BSD-3-Clause
// CiA 402 state machine: statusword decoding (CiA 402-2 table 29), transitions, and the simulated
// drive under a controlword sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sinew/fieldbus/cia402.hpp"
#include "sinew/fieldbus/sim_drive.hpp"

using namespace sinew::fieldbus;
using namespace sinew::fieldbus::cia402;

TEST(Cia402, DecodesStatuswords) {
  EXPECT_EQ(state_from_statusword(0x0000), State::NotReadyToSwitchOn);
  EXPECT_EQ(state_from_statusword(0x0250), State::SwitchOnDisabled);
  EXPECT_EQ(state_from_statusword(0x0231), State::ReadyToSwitchOn);
  EXPECT_EQ(state_from_statusword(0x0233), State::SwitchedOn);
  EXPECT_EQ(state_from_statusword(0x1237), State::OperationEnabled);
  EXPECT_EQ(state_from_statusword(0x0217), State::QuickStopActive);
  EXPECT_EQ(state_from_statusword(0x021F), State::FaultReactionActive);
  EXPECT_EQ(state_from_statusword(0x0218), State::Fault);
  for (State s : {State::SwitchOnDisabled, State::ReadyToSwitchOn, State::SwitchedOn, State::OperationEnabled,
                  State::QuickStopActive, State::Fault})
    EXPECT_EQ(state_from_statusword(statusword_for(s)), s) << to_string(s);
}

TEST(Cia402, Transitions) {
  EXPECT_EQ(next_state(State::SwitchOnDisabled, cw::Shutdown, 0), State::ReadyToSwitchOn);
  EXPECT_EQ(next_state(State::ReadyToSwitchOn, cw::SwitchOn, 0), State::SwitchedOn);
  EXPECT_EQ(next_state(State::SwitchedOn, cw::EnableOperation, 0), State::OperationEnabled);
  EXPECT_EQ(next_state(State::OperationEnabled, cw::QuickStop, 0), State::QuickStopActive);
  EXPECT_EQ(next_state(State::OperationEnabled, cw::DisableOperation, 0), State::SwitchedOn);
  EXPECT_EQ(next_state(State::OperationEnabled, cw::DisableVoltage, 0), State::SwitchOnDisabled);
  EXPECT_EQ(next_state(State::Fault, cw::FaultReset, cw::FaultReset), State::Fault);  // no rising edge
  EXPECT_EQ(next_state(State::Fault, cw::FaultReset, 0), State::SwitchOnDisabled);
  EXPECT_EQ(controlword_toward_enabled(State::Fault, cw::FaultReset), 0);
  EXPECT_EQ(controlword_toward_enabled(State::Fault, 0), cw::FaultReset);
}

TEST(SimDrive, EnablesTracksAndFaults) {
  SimDrive d;
  OdEntry* cwo = d.od.find(obj::Controlword, 0);
  const double dt = 1e-3;
  for (std::uint16_t c : {0, 0x06, 0x07, 0x0F}) {
    cwo->value = c;
    d.step(dt);
  }
  EXPECT_EQ(d.state(), State::OperationEnabled);
  EXPECT_EQ(state_from_statusword(static_cast<std::uint16_t>(d.od.find(obj::Statusword, 0)->value)), State::OperationEnabled);
  const double cpr = MotorParams{}.counts_per_rad;
  for (int k = 0; k < 2000; ++k) {  // CSP ramp to 1 rad over 1 s, then hold
    d.od.find(obj::TargetPosition, 0)->value = static_cast<std::uint32_t>(static_cast<std::int32_t>(cpr * std::min(1.0, k * dt)));
    d.step(dt);
  }
  EXPECT_NEAR(d.position(), 1.0, 1e-3);
  EXPECT_NEAR(static_cast<std::int32_t>(d.od.find(obj::PositionActual, 0)->value) / cpr, 1.0, 1e-3);
  EXPECT_LT(d.max_tracking_error(), 0.05);
  d.inject_fault();
  d.step(dt);
  d.step(dt);
  EXPECT_EQ(d.state(), State::Fault);
  EXPECT_NE(d.od.find(obj::ErrorCode, 0)->value, 0u);
  cwo->value = cw::FaultReset;
  d.step(dt);
  EXPECT_EQ(d.state(), State::SwitchOnDisabled);
}

TEST(SimDrive, QuickStopDeceleratesThenDisables) {
  SimDrive d;
  OdEntry* cwo = d.od.find(obj::Controlword, 0);
  d.od.find(obj::ModesOfOperation, 0)->value = static_cast<std::uint8_t>(Mode::CSV);
  for (std::uint16_t c : {0, 0x06, 0x07, 0x0F}) {
    cwo->value = c;
    d.step(1e-3);
  }
  d.od.find(obj::TargetVelocity, 0)->value = static_cast<std::uint32_t>(static_cast<std::int32_t>(MotorParams{}.counts_per_rad * 5));
  for (int k = 0; k < 500; ++k) d.step(1e-3);
  EXPECT_NEAR(d.velocity(), 5.0, 0.1);
  cwo->value = cw::QuickStop;
  d.step(1e-3);
  EXPECT_EQ(d.state(), State::QuickStopActive);
  for (int k = 0; k < 100 && d.state() == State::QuickStopActive; ++k) d.step(1e-3);
  EXPECT_EQ(d.state(), State::SwitchOnDisabled);  // 5 rad/s at 200 rad/s^2: 25 ms
  EXPECT_EQ(d.velocity(), 0.0);
}

namespace {
// A motor plugged in from above: an inertia of 3 kg m^2 with a 150 N m limit, recording the largest
// torque the drive asked of it.
class RecordingMotor final : public DriveMotor {
 public:
  void step(double tau, double dt) noexcept override {
    max_tau = std::max(max_tau, std::abs(tau));
    v_ += tau / 3.0 * dt;
    q_ += v_ * dt;
    ++steps;
  }
  void set_state(double q, double v) noexcept override { q_ = q, v_ = v; }
  double position() const noexcept override { return q_; }
  double velocity() const noexcept override { return v_; }
  double inertia() const noexcept override { return 3.0; }
  double peak_torque() const noexcept override { return 150.0; }
  double max_tau = 0.0;
  int steps = 0;

 private:
  double q_ = 0.0, v_ = 0.0;
};
}  // namespace

TEST(SimDrive, MovesThePluggedMotorWithinItsLimits) {
  SimDrive d;
  RecordingMotor motor;
  d.plug(&motor);
  OdEntry* cwo = d.od.find(obj::Controlword, 0);
  for (std::uint16_t c : {0, 0x06, 0x07, 0x0F}) {
    cwo->value = c;
    d.step(1e-3);
  }
  const double cpr = MotorParams{}.counts_per_rad, dt = 1e-3;
  for (int k = 0; k < 2000; ++k) {  // CSP ramp to 1 rad over 1 s, then hold: gains scaled to J = 3
    d.od.find(obj::TargetPosition, 0)->value = static_cast<std::uint32_t>(static_cast<std::int32_t>(cpr * std::min(1.0, k * dt)));
    d.step(dt);
  }
  EXPECT_GT(motor.steps, 0);
  EXPECT_NEAR(motor.position(), 1.0, 1e-3);
  EXPECT_EQ(d.position(), motor.position());  // the drive reports the plugged motor
  EXPECT_LE(motor.max_tau, 150.0);
  // CST asking 10 x the rated 20 N m: clamped to this motor's 150 N m, not the built-in load's 100
  d.od.find(obj::ModesOfOperation, 0)->value = static_cast<std::uint8_t>(Mode::CST);
  d.od.find(obj::TargetTorque, 0)->value = static_cast<std::uint16_t>(static_cast<std::int16_t>(10000));
  motor.max_tau = 0.0;
  d.step(dt);
  EXPECT_DOUBLE_EQ(motor.max_tau, 150.0);
  d.plug(nullptr);  // back to the built-in load, which has not moved
  EXPECT_EQ(d.position(), 0.0);
}
