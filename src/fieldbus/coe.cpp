// SPDX-License-Identifier: BSD-3-Clause
// CoE SDO expedited transfer encoding (ETG.1000.6 section 5.6.2.1-5.6.2.4; CiA 301 7.2.4.3).
// Command byte: ccs/scs in bits 5..7 (download request 1, upload request 2, upload response 2,
// download response 3, abort 4), n = 4 - size in bits 2..3, expedited bit 1, size-indicated bit 0.
#include "sinew/fieldbus/coe.hpp"

#include <algorithm>

#include "sinew/fieldbus/frame.hpp"

namespace sinew::fieldbus {

const char* sdo_abort_text(std::uint32_t code) noexcept {
  switch (code) {
    case sdo_abort::Toggle: return "toggle bit not changed";
    case sdo_abort::Timeout: return "SDO protocol timeout";
    case sdo_abort::UnknownCommand: return "client/server command specifier not valid";
    case sdo_abort::ReadOnly: return "attempt to write a read-only object";
    case sdo_abort::WriteOnly: return "attempt to read a write-only object";
    case sdo_abort::NoObject: return "object does not exist in the object dictionary";
    case sdo_abort::NotMappable: return "object cannot be mapped to the PDO";
    case sdo_abort::MappingTooLong: return "number and length of mapped objects exceed PDO length";
    case sdo_abort::LengthMismatch: return "data type does not match, length of service parameter does not match";
    case sdo_abort::NoSubindex: return "subindex does not exist";
    case sdo_abort::ValueRange: return "value range of parameter exceeded";
    case sdo_abort::StateRefused: return "data cannot be transferred because of the present device state";
  }
  return "unknown SDO abort code";
}

std::size_t encode_sdo(const SdoMessage& m, std::span<std::uint8_t> out) noexcept {
  const bool normal = m.bytes && (m.kind == SdoMessage::DownloadRequest || m.kind == SdoMessage::UploadResponse);
  if (out.size() < kSdoFrame + (normal ? m.nbytes : 0)) return 0;
  std::uint8_t* p = out.data();
  put16(p, static_cast<std::uint16_t>(10 + (normal ? m.nbytes : 0)));  // CoE header + SDO (+ data)
  put16(p + 2, 0);
  p[4] = 0;
  p[5] = static_cast<std::uint8_t>(kMailboxCoE | ((m.counter & 7) << 4));
  const bool request = m.kind == SdoMessage::UploadRequest || m.kind == SdoMessage::DownloadRequest;
  put16(p + 6, static_cast<std::uint16_t>((request ? kCoeSdoRequest : kCoeSdoResponse) << 12));
  const std::uint8_t n = static_cast<std::uint8_t>((4 - (m.size ? m.size : 4)) << 2);
  std::uint8_t cmd = 0;
  switch (m.kind) {
    case SdoMessage::DownloadRequest: cmd = 0x20 | n | 0x03; break;
    case SdoMessage::UploadRequest: cmd = 0x40; break;
    case SdoMessage::UploadResponse: cmd = 0x40 | n | 0x03; break;
    case SdoMessage::DownloadResponse: cmd = 0x60; break;
    case SdoMessage::Abort: cmd = 0x80; break;
  }
  if (normal) cmd = static_cast<std::uint8_t>((cmd & 0xE0) | 0x01);  // size indicated, not expedited
  p[8] = cmd;
  put16(p + 9, m.index);
  p[11] = m.subindex;
  put32(p + 12, normal ? m.nbytes : (m.kind == SdoMessage::UploadRequest || m.kind == SdoMessage::DownloadResponse) ? 0 : m.data);
  if (!normal) return kSdoFrame;
  std::memcpy(p + kSdoFrame, m.bytes, m.nbytes);
  return kSdoFrame + m.nbytes;
}

bool decode_sdo(std::span<const std::uint8_t> in, SdoMessage& m) noexcept {
  if (in.size() < kSdoFrame) return false;
  const std::uint8_t* p = in.data();
  if ((p[5] & 0x0f) != kMailboxCoE || get16(p) < 10) return false;
  const std::uint16_t service = get16(p + 6) >> 12;
  if (service != kCoeSdoRequest && service != kCoeSdoResponse) return false;
  const std::uint8_t cmd = p[8];
  m.counter = (p[5] >> 4) & 7;
  m.index = get16(p + 9);
  m.subindex = p[11];
  m.data = get32(p + 12);
  m.size = (cmd & 0x01) ? static_cast<std::uint8_t>(4 - ((cmd >> 2) & 3)) : 4;
  const std::uint8_t cs = cmd >> 5;
  const bool request = service == kCoeSdoRequest;
  if (cs == 4) m.kind = SdoMessage::Abort;
  else if (request && cs == 1) m.kind = SdoMessage::DownloadRequest;
  else if (request && cs == 2) m.kind = SdoMessage::UploadRequest;
  else if (!request && cs == 2) m.kind = SdoMessage::UploadResponse;
  else if (!request && cs == 3) m.kind = SdoMessage::DownloadResponse;
  else return false;
  m.bytes = nullptr;
  m.nbytes = 0;
  if ((cmd & 0x03) == 0x01 && (m.kind == SdoMessage::DownloadRequest || m.kind == SdoMessage::UploadResponse)) {
    const std::size_t have = std::min<std::size_t>(get16(p) - 10u, in.size() - kSdoFrame);
    if (m.data > have) return false;  // more than one mailbox: would need segments
    m.bytes = p + kSdoFrame;
    m.nbytes = static_cast<std::uint16_t>(m.data);
    m.size = 0;
  }
  if (m.kind == SdoMessage::UploadRequest || m.kind == SdoMessage::DownloadResponse) m.size = 0;
  if (m.kind == SdoMessage::Abort) m.size = 4;
  if (m.size < 4 && m.size > 0) m.data &= (1u << (8 * m.size)) - 1;
  return true;
}

}  // namespace sinew::fieldbus
