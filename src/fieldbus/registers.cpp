// SPDX-License-Identifier: BSD-3-Clause
// AL state names and AL status code texts (ETG.1000.6 table 11).
#include "sinew/fieldbus/registers.hpp"

namespace sinew::fieldbus {

const char* to_string(AlState s) noexcept {
  switch (s) {
    case AlState::None: return "NONE";
    case AlState::Init: return "INIT";
    case AlState::PreOp: return "PRE-OP";
    case AlState::Boot: return "BOOT";
    case AlState::SafeOp: return "SAFE-OP";
    case AlState::Op: return "OP";
  }
  return "?";
}

const char* al_code_text(std::uint16_t code) noexcept {
  switch (code) {
    case al_code::NoError: return "no error";
    case al_code::InvalidStateChange: return "invalid requested state change";
    case al_code::UnknownState: return "unknown requested state";
    case al_code::InvalidMailboxConfig: return "invalid mailbox configuration";
    case al_code::InvalidSmConfig: return "invalid sync manager configuration";
    case al_code::SmWatchdog: return "sync manager watchdog";
    case al_code::InvalidOutputConfig: return "invalid output configuration";
    case al_code::InvalidInputConfig: return "invalid input configuration";
    case al_code::SyncError: return "synchronization error";
  }
  return "unknown AL status code";
}

}  // namespace sinew::fieldbus
