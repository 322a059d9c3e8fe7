// SPDX-License-Identifier: BSD-3-Clause
// Object dictionary lookups and SDO access checks (CiA 301 section 7.4, abort codes table 22).
#include "sinew/fieldbus/object_dictionary.hpp"

#include <algorithm>

#include "sinew/fieldbus/coe.hpp"

namespace sinew::fieldbus {

namespace {
bool before(const OdEntry& e, std::uint32_t key) { return ((std::uint32_t(e.index) << 8) | e.subindex) < key; }
}  // namespace

void ObjectDictionary::add(std::uint16_t index, std::uint8_t sub, std::uint8_t bits, bool writable, bool mappable,
                           std::uint32_t value) {
  const std::uint32_t key = (std::uint32_t(index) << 8) | sub;
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key, before);
  entries_.insert(it, OdEntry{index, sub, bits, writable, mappable, value, {}});
}

void ObjectDictionary::add_string(std::uint16_t index, std::uint8_t sub, const std::string& text, bool writable) {
  add(index, sub, 0, writable, false);
  find(index, sub)->text = text;
}

const OdEntry* ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) const noexcept {
  const std::uint32_t key = (std::uint32_t(index) << 8) | sub;
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key, before);
  return (it != entries_.end() && it->index == index && it->subindex == sub) ? &*it : nullptr;
}

OdEntry* ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) noexcept {
  return const_cast<OdEntry*>(static_cast<const ObjectDictionary*>(this)->find(index, sub));
}

std::uint32_t ObjectDictionary::read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value,
                                     std::uint8_t& size) const noexcept {
  const OdEntry* e = find(index, sub);
  if (!e) return find(index, 0) ? sdo_abort::NoSubindex : sdo_abort::NoObject;
  value = e->value;
  size = e->bits / 8;
  return 0;
}

std::uint32_t ObjectDictionary::write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) noexcept {
  OdEntry* e = find(index, sub);
  if (!e) return find(index, 0) ? sdo_abort::NoSubindex : sdo_abort::NoObject;
  if (!e->writable) return sdo_abort::ReadOnly;
  if (e->bits == 0 || size != e->bits / 8) return sdo_abort::LengthMismatch;
  e->value = value;
  return 0;
}

}  // namespace sinew::fieldbus
