// SPDX-License-Identifier: BSD-3-Clause
// SII EEPROM image (ETG.2010): identity at words 0x08..0x0F, standard mailbox at 0x18..0x1C,
// categories from word 0x40: Strings (type 10: count, then length-prefixed strings) and General
// (type 30: byte 3 is NameIdx, 1-based into Strings).
#include "sinew/fieldbus/sii.hpp"

namespace sinew::fieldbus {

std::vector<std::uint16_t> make_sii(const Identity& id, const MailboxConfig& m, const std::string& name) {
  std::vector<std::uint16_t> w(sii::CategoriesStart, 0);
  auto put32 = [&](std::uint16_t at, std::uint32_t v) {
    w[at] = std::uint16_t(v);
    w[at + 1] = std::uint16_t(v >> 16);
  };
  put32(sii::VendorId, id.vendor);
  put32(sii::ProductCode, id.product);
  put32(sii::Revision, id.revision);
  put32(sii::Serial, id.serial);
  w[sii::RxMailboxOffset] = m.rx_offset;
  w[sii::RxMailboxSize] = m.rx_size;
  w[sii::TxMailboxOffset] = m.tx_offset;
  w[sii::TxMailboxSize] = m.tx_size;
  w[sii::MailboxProtocol] = sii::ProtocolCoE;
  std::vector<std::uint8_t> strings = {2};  // count, then each string with its length first
  for (const std::string& s : {std::string("sinew"), name}) {
    strings.push_back(static_cast<std::uint8_t>(s.size()));
    strings.insert(strings.end(), s.begin(), s.end());
  }
  if (strings.size() % 2) strings.push_back(0);
  w.push_back(sii::CategoryStrings);
  w.push_back(static_cast<std::uint16_t>(strings.size() / 2));
  for (std::size_t i = 0; i < strings.size(); i += 2) w.push_back(static_cast<std::uint16_t>(strings[i] | (strings[i + 1] << 8)));
  w.push_back(sii::CategoryGeneral);
  w.push_back(16);
  w.push_back(0x0001);  // GroupIdx 1, ImgIdx 0
  w.push_back(0x0200);  // OrderIdx 0, NameIdx 2
  w.insert(w.end(), 14, 0);
  w.push_back(sii::CategoryEnd);
  return w;
}

std::string sii_device_name(std::span<const std::uint16_t> c) {
  std::vector<std::string> strings;
  int name_idx = 0;
  for (std::size_t at = 0; at + 1 < c.size() && c[at] != sii::CategoryEnd;) {
    const std::uint16_t type = c[at], size = c[at + 1];
    const std::size_t data = at + 2;
    if (data + size > c.size()) break;
    auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(c[data + i / 2] >> (8 * (i % 2))); };
    if (type == sii::CategoryStrings && size > 0) {
      std::size_t i = 1;
      for (int k = 0, n = byte(0); k < n && i < 2u * size; ++k) {
        const std::size_t len = byte(i++);
        std::string s;
        for (std::size_t j = 0; j < len && i < 2u * size; ++j) s += static_cast<char>(byte(i++));
        strings.push_back(s);
      }
    }
    if (type == sii::CategoryGeneral && size >= 2) name_idx = byte(3);
    at = data + size;
  }
  return name_idx >= 1 && name_idx <= static_cast<int>(strings.size()) ? strings[static_cast<std::size_t>(name_idx - 1)] : "";
}

}  // namespace sinew::fieldbus
