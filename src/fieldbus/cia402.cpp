// SPDX-License-Identifier: BSD-3-Clause
// CiA 402 power drive state machine (CiA 402-2 figure 11; statusword masks table 29,
// controlword commands table 30). Quick stop option 2: decelerate, then switch on disabled.
#include "sinew/fieldbus/cia402.hpp"

namespace sinew::fieldbus::cia402 {

const char* to_string(State s) noexcept {
  switch (s) {
    case State::NotReadyToSwitchOn: return "not ready to switch on";
    case State::SwitchOnDisabled: return "switch on disabled";
    case State::ReadyToSwitchOn: return "ready to switch on";
    case State::SwitchedOn: return "switched on";
    case State::OperationEnabled: return "operation enabled";
    case State::QuickStopActive: return "quick stop active";
    case State::FaultReactionActive: return "fault reaction active";
    case State::Fault: return "fault";
  }
  return "?";
}

State state_from_statusword(std::uint16_t sw) noexcept {
  if ((sw & 0x4F) == 0x00) return State::NotReadyToSwitchOn;
  if ((sw & 0x4F) == 0x40) return State::SwitchOnDisabled;
  if ((sw & 0x6F) == 0x21) return State::ReadyToSwitchOn;
  if ((sw & 0x6F) == 0x23) return State::SwitchedOn;
  if ((sw & 0x6F) == 0x27) return State::OperationEnabled;
  if ((sw & 0x6F) == 0x07) return State::QuickStopActive;
  if ((sw & 0x4F) == 0x0F) return State::FaultReactionActive;
  if ((sw & 0x4F) == 0x08) return State::Fault;
  return State::NotReadyToSwitchOn;
}

std::uint16_t statusword_for(State s) noexcept {
  switch (s) {
    case State::NotReadyToSwitchOn: return 0x0000;
    case State::SwitchOnDisabled: return 0x0040;
    case State::ReadyToSwitchOn: return 0x0031;  // + voltage enabled (bit 4)
    case State::SwitchedOn: return 0x0033;
    case State::OperationEnabled: return 0x0037;
    case State::QuickStopActive: return 0x0017;
    case State::FaultReactionActive: return 0x001F;
    case State::Fault: return 0x0018;
  }
  return 0;
}

State next_state(State s, std::uint16_t c, std::uint16_t prev) noexcept {
  const bool reset_edge = (c & 0x80) && !(prev & 0x80);
  const bool disable_voltage = (c & 0x02) == 0;
  const bool quick_stop = (c & 0x06) == 0x02;
  const bool shutdown = (c & 0x87) == 0x06;
  const bool switch_on = (c & 0x8F) == 0x07;
  const bool enable = (c & 0x8F) == 0x0F;
  switch (s) {
    case State::NotReadyToSwitchOn: return State::SwitchOnDisabled;                      // 1
    case State::SwitchOnDisabled: return shutdown ? State::ReadyToSwitchOn : s;          // 2
    case State::ReadyToSwitchOn:
      if (disable_voltage || quick_stop) return State::SwitchOnDisabled;                  // 7
      if (switch_on || enable) return State::SwitchedOn;                                  // 3
      return s;
    case State::SwitchedOn:
      if (disable_voltage || quick_stop) return State::SwitchOnDisabled;                  // 10
      if (shutdown) return State::ReadyToSwitchOn;                                        // 6
      if (enable) return State::OperationEnabled;                                         // 4
      return s;
    case State::OperationEnabled:
      if (disable_voltage) return State::SwitchOnDisabled;                                // 9
      if (quick_stop) return State::QuickStopActive;                                      // 11
      if (shutdown) return State::ReadyToSwitchOn;                                        // 8
      if (switch_on) return State::SwitchedOn;                                            // 5
      return s;
    case State::QuickStopActive:
      if (disable_voltage) return State::SwitchOnDisabled;                                // 12
      return s;  // the drive leaves by itself once stopped (option 2)
    case State::FaultReactionActive: return State::Fault;                                 // 14
    case State::Fault: return reset_edge ? State::SwitchOnDisabled : s;                   // 15
  }
  return s;
}

std::uint16_t controlword_toward_enabled(State s, std::uint16_t prev) noexcept {
  switch (s) {
    case State::NotReadyToSwitchOn:
    case State::SwitchOnDisabled: return cw::Shutdown;
    case State::ReadyToSwitchOn: return cw::SwitchOn;
    case State::SwitchedOn:
    case State::OperationEnabled: return cw::EnableOperation;
    case State::QuickStopActive: return cw::QuickStop;  // let the drive finish stopping
    case State::FaultReactionActive: return 0;
    case State::Fault: return (prev & cw::FaultReset) ? 0 : cw::FaultReset;
  }
  return 0;
}

}  // namespace sinew::fieldbus::cia402
