// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Slave information interface (SII EEPROM, ETG.1000.6 section 5.4 and ETG.2010): the word
// addresses of the identity and mailbox configuration a master reads at scan.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sinew::fieldbus {

namespace sii {
constexpr std::uint16_t Alias = 0x0004, VendorId = 0x0008, ProductCode = 0x000A, Revision = 0x000C, Serial = 0x000E;
constexpr std::uint16_t RxMailboxOffset = 0x0018, RxMailboxSize = 0x0019, TxMailboxOffset = 0x001A,
                        TxMailboxSize = 0x001B, MailboxProtocol = 0x001C;
constexpr std::uint16_t ProtocolCoE = 0x0004;
/// Categories from word 0x40: header (type, size in words), data; type 0xFFFF ends the list.
constexpr std::uint16_t CategoriesStart = 0x0040, CategoryStrings = 10, CategoryGeneral = 30, CategoryEnd = 0xFFFF;
}  // namespace sii

struct Identity {
  std::uint32_t vendor = 0, product = 0, revision = 0, serial = 0;
  bool operator==(const Identity&) const = default;
};

struct MailboxConfig {
  std::uint16_t rx_offset = 0x1000, rx_size = 128;  ///< master -> slave (SM0)
  std::uint16_t tx_offset = 0x1080, tx_size = 128;  ///< slave -> master (SM1)
};

/// An SII image: identity, mailbox configuration, CoE support, and the Strings and General
/// categories naming the device (checksum excluded).
std::vector<std::uint16_t> make_sii(const Identity& id, const MailboxConfig& mbx, const std::string& name);
/// The device name from SII words starting at CategoriesStart (General NameIdx into Strings);
/// empty when there is none.
std::string sii_device_name(std::span<const std::uint16_t> categories);

}  // namespace sinew::fieldbus
