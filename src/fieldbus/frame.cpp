// SPDX-License-Identifier: BSD-3-Clause
// EtherCAT frame and datagram encoding and decoding (ETG.1000.4 section 5.3, tables 10-11).
#include "sinew/fieldbus/frame.hpp"

namespace sinew::fieldbus {

const char* to_string(Command c) noexcept {
  static constexpr const char* names[] = {"NOP", "APRD", "APWR", "APRW", "FPRD", "FPWR", "FPRW", "BRD",
                                          "BWR", "BRW",  "LRD",  "LWR",  "LRW",  "ARMW", "FRMW"};
  const auto i = static_cast<std::size_t>(c);
  return i < std::size(names) ? names[i] : "?";
}

bool is_logical(Command c) noexcept { return c == Command::LRD || c == Command::LWR || c == Command::LRW; }

FrameBuilder::FrameBuilder(std::span<std::uint8_t> buf, const MacAddress& src, const MacAddress& dst) noexcept
    : buf_(buf), end_(kEthHeader + kEcatHeader) {
  std::memcpy(buf_.data(), dst.data(), 6);
  std::memcpy(buf_.data() + 6, src.data(), 6);
  buf_[12] = kEtherType >> 8;  // EtherType is big endian, as every Ethernet field
  buf_[13] = kEtherType & 0xff;
  put16(buf_.data() + kEthHeader, 0x1000);  // length 0, type 1
}

std::uint8_t* FrameBuilder::add(Command cmd, std::uint8_t index, std::uint16_t adp, std::uint16_t ado,
                                std::uint16_t length, const void* data, std::uint16_t irq) noexcept {
  const std::size_t need = kDatagramHeader + length + kWkcSize;
  if (length > 0x7ff || end_ + need > buf_.size() || end_ + need > kMaxFrame) return nullptr;
  if (count_ > 0) buf_[last_ + 7] |= 0x80;  // previous datagram: more follow
  std::uint8_t* h = buf_.data() + end_;
  h[0] = static_cast<std::uint8_t>(cmd);
  h[1] = index;
  put16(h + 2, adp);
  put16(h + 4, ado);
  put16(h + 6, length);
  put16(h + 8, irq);
  if (data) std::memcpy(h + kDatagramHeader, data, length);
  else std::memset(h + kDatagramHeader, 0, length);
  put16(h + kDatagramHeader + length, 0);
  last_ = end_;
  end_ += need;
  ++count_;
  put16(buf_.data() + kEthHeader, static_cast<std::uint16_t>(0x1000 | (end_ - kEthHeader - kEcatHeader)));
  return h + kDatagramHeader;
}

std::size_t FrameBuilder::size() const noexcept {
  if (end_ < kMinFrame) std::memset(buf_.data() + end_, 0, kMinFrame - end_);
  return end_ < kMinFrame ? kMinFrame : end_;
}

int parse_frame(std::span<std::uint8_t> f, std::span<Datagram> out) noexcept {
  if (f.size() < kEthHeader + kEcatHeader || f[12] != (kEtherType >> 8) || f[13] != (kEtherType & 0xff)) return -1;
  const std::uint16_t eh = get16(f.data() + kEthHeader);
  const std::size_t len = eh & 0x7ff;
  if ((eh >> 12) != 1 || kEthHeader + kEcatHeader + len > f.size()) return -1;
  std::size_t pos = kEthHeader + kEcatHeader;
  const std::size_t end = pos + len;
  int n = 0;
  for (bool more = true; more; ++n) {
    if (pos + kDatagramHeader + kWkcSize > end) return -1;
    std::uint8_t* h = f.data() + pos;
    const std::uint16_t lf = get16(h + 6);
    const std::uint16_t dlen = lf & 0x7ff;
    if (pos + kDatagramHeader + dlen + kWkcSize > end) return -1;
    more = lf & 0x8000;
    if (static_cast<std::size_t>(n) < out.size()) {
      Datagram& d = out[static_cast<std::size_t>(n)];
      d.cmd = static_cast<Command>(h[0]);
      d.index = h[1];
      d.adp = get16(h + 2);
      d.ado = get16(h + 4);
      d.length = dlen;
      d.circulating = lf & 0x4000;
      d.more = more;
      d.irq = get16(h + 8);
      d.header = h;
      d.data = h + kDatagramHeader;
      d.wkc = get16(d.data + dlen);
    }
    pos += kDatagramHeader + dlen + kWkcSize;
  }
  return n < static_cast<int>(out.size()) ? n : static_cast<int>(out.size());
}

}  // namespace sinew::fieldbus
