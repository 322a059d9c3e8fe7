// SII EEPROM image: identity at words 0x08..0x0F, standard mailbox at 0x18..0x1C (ETG.2010 table 2).
#include "sinew/fieldbus/sii.hpp"

namespace sinew::fieldbus {

std::vector<std::uint16_t> make_sii(const Identity& id, const MailboxConfig& m) {
  std::vector<std::uint16_t> w(64, 0);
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
  w[0x003E] = 0xFFFF;  // end of categories: none
  return w;
}

}  // namespace sinew::fieldbus
