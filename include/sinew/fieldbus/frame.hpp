// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// EtherCAT frames (IEC 61158-4-12 / ETG.1000.4, section 5.3): an Ethernet II frame with EtherType
// 0x88A4, a 2-byte EtherCAT header (length: 11 bits, reserved: 1, type: 4; type 1 = datagrams)
// and datagrams, each a 10-byte header (command, index, 32-bit address, length: 11 bits, 3
// reserved, circulating bit 14, more-datagrams bit 15, IRQ), data and a 16-bit working counter.
// All fields little endian. Encoding writes into a caller-owned buffer; nothing allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace sinew::fieldbus {

constexpr std::uint16_t kEtherType = 0x88A4;
constexpr std::size_t kEthHeader = 14, kEcatHeader = 2, kDatagramHeader = 10, kWkcSize = 2;
constexpr std::size_t kMinFrame = 60;    ///< Ethernet minimum without FCS (padding added)
constexpr std::size_t kMaxFrame = 1514;  ///< Ethernet maximum without FCS
constexpr std::size_t kMaxDatagramData = kMaxFrame - kEthHeader - kEcatHeader - kDatagramHeader - kWkcSize;

/// Datagram commands (ETG.1000.4 table 11).
enum class Command : std::uint8_t {
  NOP = 0, APRD = 1, APWR = 2, APRW = 3, FPRD = 4, FPWR = 5, FPRW = 6, BRD = 7, BWR = 8, BRW = 9,
  LRD = 10, LWR = 11, LRW = 12, ARMW = 13, FRMW = 14,
};
const char* to_string(Command c) noexcept;
bool is_logical(Command c) noexcept;

inline void put16(std::uint8_t* p, std::uint16_t v) noexcept { p[0] = std::uint8_t(v), p[1] = std::uint8_t(v >> 8); }
inline void put32(std::uint8_t* p, std::uint32_t v) noexcept { put16(p, std::uint16_t(v)), put16(p + 2, std::uint16_t(v >> 16)); }
inline void put64(std::uint8_t* p, std::uint64_t v) noexcept { put32(p, std::uint32_t(v)), put32(p + 4, std::uint32_t(v >> 32)); }
inline std::uint16_t get16(const std::uint8_t* p) noexcept { return std::uint16_t(p[0] | (p[1] << 8)); }
inline std::uint32_t get32(const std::uint8_t* p) noexcept { return get16(p) | (std::uint32_t(get16(p + 2)) << 16); }
inline std::uint64_t get64(const std::uint8_t* p) noexcept { return get32(p) | (std::uint64_t(get32(p + 4)) << 32); }

/// One datagram inside a frame buffer (a view: data and wkc point into the frame).
struct Datagram {
  Command cmd = Command::NOP;
  std::uint8_t index = 0;
  std::uint16_t adp = 0;  ///< position / station address (or low half of a logical address)
  std::uint16_t ado = 0;  ///< register offset (or high half of a logical address)
  std::uint16_t length = 0;
  bool circulating = false, more = false;
  std::uint16_t irq = 0;
  std::uint8_t* header = nullptr;  ///< the 10 header bytes (slaves update adp in place)
  std::uint8_t* data = nullptr;
  std::uint16_t wkc = 0;

  std::uint32_t logical() const noexcept { return adp | (std::uint32_t(ado) << 16); }
  void set_wkc(std::uint16_t w) noexcept { wkc = w, put16(data + length, w); }
  void set_adp(std::uint16_t a) noexcept { adp = a, put16(header + 2, a); }
};

using MacAddress = std::array<std::uint8_t, 6>;
constexpr MacAddress kBroadcast{0xff, 0xff, 0xff, 0xff, 0xff, 0xff};

/// Builds one frame in `buf`: Ethernet header, EtherCAT header, datagrams in order.
class FrameBuilder {
 public:
  explicit FrameBuilder(std::span<std::uint8_t> buf, const MacAddress& src = {0x02, 0, 0, 0, 0, 1},
                        const MacAddress& dst = kBroadcast) noexcept;
  /// Appends a datagram with `length` data bytes copied from `data` (zeros when null). Returns a
  /// pointer to its data in the frame, or null when it does not fit.
  std::uint8_t* add(Command cmd, std::uint8_t index, std::uint16_t adp, std::uint16_t ado, std::uint16_t length,
                    const void* data = nullptr, std::uint16_t irq = 0) noexcept;
  std::uint8_t* add_logical(Command cmd, std::uint8_t index, std::uint32_t addr, std::uint16_t length,
                            const void* data = nullptr) noexcept {
    return add(cmd, index, std::uint16_t(addr), std::uint16_t(addr >> 16), length, data);
  }
  /// Bytes to send (padded to the Ethernet minimum).
  std::size_t size() const noexcept;
  std::size_t payload() const noexcept { return end_; }
  int count() const noexcept { return count_; }

 private:
  std::span<std::uint8_t> buf_;
  std::size_t end_;
  std::size_t last_ = 0;  // header offset of the last datagram (its "more" bit is set on add)
  int count_ = 0;
};

/// Parses a received frame in place. Returns the number of datagrams written to `out` (at most
/// out.size()), or -1 when the frame is not a well-formed EtherCAT frame.
int parse_frame(std::span<std::uint8_t> frame, std::span<Datagram> out) noexcept;

}  // namespace sinew::fieldbus
