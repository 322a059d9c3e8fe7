// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// CiA 402 drive profile (IEC 61800-7-201, CiA 402-2 section 6): the power drive state machine,
// read from the statusword (0x6041) and driven by the controlword (0x6040); modes of operation.
#include <cstdint>

namespace sinew::fieldbus::cia402 {

enum class State : std::uint8_t {
  NotReadyToSwitchOn, SwitchOnDisabled, ReadyToSwitchOn, SwitchedOn, OperationEnabled, QuickStopActive,
  FaultReactionActive, Fault,
};
const char* to_string(State s) noexcept;

/// Modes of operation (0x6060 / 0x6061).
enum class Mode : std::int8_t { None = 0, CSP = 8, CSV = 9, CST = 10 };

namespace obj {
constexpr std::uint16_t Controlword = 0x6040, Statusword = 0x6041, ModesOfOperation = 0x6060,
                        ModesDisplay = 0x6061, PositionActual = 0x6064, VelocityActual = 0x606C,
                        TargetTorque = 0x6071, TorqueActual = 0x6077, TargetPosition = 0x607A,
                        TargetVelocity = 0x60FF, ErrorCode = 0x603F;
}

namespace cw {  // controlword commands (CiA 402-2 table 30)
constexpr std::uint16_t Shutdown = 0x0006, SwitchOn = 0x0007, EnableOperation = 0x000F, DisableVoltage = 0x0000,
                        QuickStop = 0x0002, DisableOperation = 0x0007, FaultReset = 0x0080;
}

/// Statusword bits (CiA 402-2 table 28): state decoded with the masks of table 29.
State state_from_statusword(std::uint16_t sw) noexcept;
std::uint16_t statusword_for(State s) noexcept;  ///< state bits only (voltage enabled when powered)

/// What the drive does with a controlword in a state: the transitions 2..16 of figure 11.
State next_state(State s, std::uint16_t controlword, std::uint16_t previous_controlword) noexcept;

/// Master side: the controlword that moves a drive one step toward OperationEnabled (fault
/// reset on a fault: alternates with 0 so the reset bit sees a rising edge; quick stop is held
/// until the drive has stopped and left it by itself).
std::uint16_t controlword_toward_enabled(State s, std::uint16_t previous_controlword) noexcept;

}  // namespace sinew::fieldbus::cia402
