// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// CANopen object dictionary of a simulated slave (CiA 301 section 7.4): entries addressed by index
// and subindex, up to 32 bits each, with access rights and PDO mappability. Built once; reads and
// writes on the cycle path are lookups in a sorted vector (no allocation).
#include <cstdint>
#include <string>
#include <vector>

namespace sinew::fieldbus {

struct OdEntry {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t bits = 0;  ///< 8, 16 or 32
  bool writable = false;
  bool mappable = false;
  std::uint32_t value = 0;
  std::string text;  ///< VISIBLE_STRING entries (bits == 0)
};

/// A mapping entry of 0x1600.. / 0x1A00..: index (16 bits), subindex (8), length in bits (8).
constexpr std::uint32_t pdo_entry(std::uint16_t index, std::uint8_t sub, std::uint8_t bits) noexcept {
  return (std::uint32_t(index) << 16) | (std::uint32_t(sub) << 8) | bits;
}

class ObjectDictionary {
 public:
  void add(std::uint16_t index, std::uint8_t sub, std::uint8_t bits, bool writable, bool mappable, std::uint32_t value = 0);
  void add_string(std::uint16_t index, std::uint8_t sub, const std::string& text, bool writable = false);
  OdEntry* find(std::uint16_t index, std::uint8_t sub) noexcept;
  const OdEntry* find(std::uint16_t index, std::uint8_t sub) const noexcept;
  /// SDO access: returns 0 or the SDO abort code.
  std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, std::uint8_t& size) const noexcept;
  std::uint32_t write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) noexcept;

 private:
  std::vector<OdEntry> entries_;
};

}  // namespace sinew::fieldbus
