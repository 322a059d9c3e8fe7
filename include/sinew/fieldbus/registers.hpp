// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// EtherCAT slave controller (ESC) register map, the subset a master needs (ETG.1000.4 section 6
// and the Beckhoff ESC datasheet, section II), and the AL state codes (ETG.1000.6 section 6.4).
#include <cstdint>

namespace sinew::fieldbus::reg {

constexpr std::uint16_t Type = 0x0000, Revision = 0x0001, FmmuCount = 0x0004, SmCount = 0x0005, RamSize = 0x0006;
constexpr std::uint16_t StationAddress = 0x0010, StationAlias = 0x0012;
constexpr std::uint16_t DlStatus = 0x0110;
constexpr std::uint16_t AlControl = 0x0120, AlStatus = 0x0130, AlStatusCode = 0x0134;
constexpr std::uint16_t EepromControl = 0x0502, EepromAddress = 0x0504, EepromData = 0x0508;
constexpr std::uint16_t Fmmu0 = 0x0600, FmmuSize = 16;  ///< logical start(4) length(2) start bit, end bit, physical(2), phys bit, type, activate
constexpr std::uint16_t Sm0 = 0x0800, SmSize = 8;       ///< start(2) length(2) control, status, activate, pdi control
constexpr std::uint16_t DcReceiveTime = 0x0900;         ///< port 0..3 receive times (4 bytes each); a write latches them
constexpr std::uint16_t DcSystemTime = 0x0910, DcReceiveTimeEcat = 0x0918, DcSystemTimeOffset = 0x0920;
constexpr std::uint16_t DcSystemTimeDelay = 0x0928, DcSystemTimeDifference = 0x092C;
constexpr std::uint16_t DcActivation = 0x0981, DcSync0StartTime = 0x0990, DcSync0CycleTime = 0x09A0;
constexpr std::uint16_t ProcessRam = 0x1000;
constexpr std::uint16_t EscMemory = 0x2000;  ///< size of the simulated slave's address space

constexpr std::uint16_t EepromReadCommand = 0x0100, EepromBusy = 0x8000;
constexpr std::uint8_t SmStatusMailboxFull = 0x08;
constexpr std::uint8_t FmmuRead = 1, FmmuWrite = 2;

}  // namespace sinew::fieldbus::reg

namespace sinew::fieldbus {

/// Application-layer states (AL control / AL status, bits 0..3); bit 4 is error (ack in control).
enum class AlState : std::uint8_t { None = 0, Init = 1, PreOp = 2, Boot = 3, SafeOp = 4, Op = 8 };
constexpr std::uint8_t kAlError = 0x10;
const char* to_string(AlState s) noexcept;

/// AL status codes used here (ETG.1000.6 table 11).
namespace al_code {
constexpr std::uint16_t NoError = 0x0000, InvalidStateChange = 0x0011, UnknownState = 0x0012,
                        InvalidMailboxConfig = 0x0016, InvalidSmConfig = 0x0017, SmWatchdog = 0x001B,
                        InvalidOutputConfig = 0x001D, InvalidInputConfig = 0x001E, SyncError = 0x002C;
}
const char* al_code_text(std::uint16_t code) noexcept;

}  // namespace sinew::fieldbus
