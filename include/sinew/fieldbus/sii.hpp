#pragma once
// Slave information interface (SII EEPROM, ETG.1000.6 section 5.4 and ETG.2010): the word
// addresses of the identity and mailbox configuration a master reads at scan.
#include <cstdint>
#include <vector>

namespace sinew::fieldbus {

namespace sii {
constexpr std::uint16_t Alias = 0x0004, VendorId = 0x0008, ProductCode = 0x000A, Revision = 0x000C, Serial = 0x000E;
constexpr std::uint16_t RxMailboxOffset = 0x0018, RxMailboxSize = 0x0019, TxMailboxOffset = 0x001A,
                        TxMailboxSize = 0x001B, MailboxProtocol = 0x001C;
constexpr std::uint16_t ProtocolCoE = 0x0004;
}  // namespace sii

struct Identity {
  std::uint32_t vendor = 0, product = 0, revision = 0, serial = 0;
  bool operator==(const Identity&) const = default;
};

struct MailboxConfig {
  std::uint16_t rx_offset = 0x1000, rx_size = 128;  ///< master -> slave (SM0)
  std::uint16_t tx_offset = 0x1080, tx_size = 128;  ///< slave -> master (SM1)
};

/// A 64-word SII image with identity, mailbox configuration and CoE support (checksum excluded).
std::vector<std::uint16_t> make_sii(const Identity& id, const MailboxConfig& mbx);

}  // namespace sinew::fieldbus
