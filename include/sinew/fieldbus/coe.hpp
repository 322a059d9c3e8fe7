// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Mailbox and CoE SDO messages (ETG.1000.6 sections 5.6 and 5.6.2; CiA 301 section 7.2.4.3 for
// the SDO command specifiers). Mailbox header: length(2) address(2) channel/priority(1)
// type/counter(1); CoE header: number (9 bits) and service (4 bits, 2 = SDO request, 3 = SDO
// response); SDO: command(1) index(2) subindex(1) data(4). Expedited transfers (up to 4 bytes) and
// normal transfers that fit one mailbox (ETG.1000.6 5.6.2.2 / 5.6.2.4: the 4 data bytes hold the
// complete size and the data follow); segmented transfers are not implemented.
#include <cstdint>
#include <span>

namespace sinew::fieldbus {

constexpr std::size_t kMailboxHeader = 6, kSdoFrame = kMailboxHeader + 2 + 8;
constexpr std::uint8_t kMailboxCoE = 3;
constexpr std::uint16_t kCoeSdoRequest = 2, kCoeSdoResponse = 3;

namespace sdo_abort {
constexpr std::uint32_t Toggle = 0x05030000, Timeout = 0x05040000, UnknownCommand = 0x05040001,
                        ReadOnly = 0x06010002, WriteOnly = 0x06010001, NoObject = 0x06020000,
                        NotMappable = 0x06040041, MappingTooLong = 0x06040042, LengthMismatch = 0x06070010,
                        NoSubindex = 0x06090011, ValueRange = 0x06090030, StateRefused = 0x08000022;
}
const char* sdo_abort_text(std::uint32_t code) noexcept;

struct SdoMessage {
  enum Kind : std::uint8_t { UploadRequest, UploadResponse, DownloadRequest, DownloadResponse, Abort } kind = Abort;
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t size = 0;    ///< 1..4 data bytes (expedited)
  std::uint32_t data = 0;   ///< value, or the abort code
  std::uint8_t counter = 0; ///< mailbox counter 1..7
  /// Normal transfer (download request / upload response): the data, in the caller's buffer.
  const std::uint8_t* bytes = nullptr;
  std::uint16_t nbytes = 0;
};

/// Writes a full mailbox message (mailbox header + CoE + SDO) into `out`; returns bytes used.
std::size_t encode_sdo(const SdoMessage& m, std::span<std::uint8_t> out) noexcept;
/// Reads one; false when it is not a CoE SDO message.
bool decode_sdo(std::span<const std::uint8_t> in, SdoMessage& m) noexcept;

}  // namespace sinew::fieldbus
