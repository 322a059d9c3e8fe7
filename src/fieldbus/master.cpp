// SPDX-License-Identifier: BSD-3-Clause
// Master bring-up: scan, addresses, SII identity, AL state machine, CoE SDO over the mailbox,
// PDO assignment / mapping, process image, FMMU / SM setup, distributed clocks. Follows the
// start-up sequence of ETG.1000.6 section 6.4 and ETG.1020 (the order SOEM uses as well).
#include "sinew/fieldbus/master.hpp"

#include <algorithm>
#include <cstdio>

#include "sinew/fieldbus/coe.hpp"

namespace sinew::fieldbus {

namespace {
// Byte offset of each wanted object inside a PDO of `entries` (left at -1 when not mapped).
void find_offsets(const std::vector<std::uint32_t>& entries, std::initializer_list<std::pair<std::uint16_t, int*>> want) {
  int off = 0;
  for (auto e : entries) {
    for (auto [index, out] : want)
      if (static_cast<std::uint16_t>(e >> 16) == index) *out = off;
    off += static_cast<int>((e & 0xff) / 8);
  }
}

std::string hex(std::uint32_t v, int w = 4) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", w, v);
  return b;
}
}  // namespace

Master::Master(Transport& t, MasterConfig cfg) : t_(t), cfg_(std::move(cfg)) {
  if (cfg_.period_ns < 100 * rt::kMicro) throw ArgumentError("bus period below 100 us");
}

int Master::exchange(Command cmd, std::uint16_t adp, std::uint16_t ado, void* data, std::uint16_t len) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    FrameBuilder fb(tx_);
    seq_ = static_cast<std::uint8_t>(seq_ % 0x7F + 1);  // 1..0x7F; cyclic frames use 0x80..0xFF
    const std::uint8_t idx = seq_;
    fb.add(cmd, idx, adp, ado, len, data);
    if (!t_.send({tx_.data(), fb.size()})) continue;
    const rt::Nanos deadline = t_.now() + 20 * rt::kMilli;
    for (;;) {
      const rt::Nanos left = deadline - t_.now();
      const int n = t_.receive(rx_, std::max<rt::Nanos>(left, 0));
      if (n <= 0) break;
      Datagram d;
      if (parse_frame({rx_.data(), static_cast<std::size_t>(n)}, {&d, 1}) == 1 && d.index == idx) {
        if (data) std::memcpy(data, d.data, len);
        return d.wkc;
      }
    }
  }
  return -1;
}

int Master::scan() {
  std::uint16_t type = 0;
  const int n = exchange(Command::BRD, 0, reg::Type, &type, 2);
  if (n <= 0) throw FieldbusError("bus scan: no slave answered (BRD working counter " + std::to_string(n) + ")");
  slaves_.assign(static_cast<std::size_t>(n), SlaveInfo{});
  log_.push_back("scan: " + std::to_string(n) + " slaves");
  std::uint8_t al[2] = {static_cast<std::uint8_t>(AlState::Init) | kAlError, 0};
  exchange(Command::BWR, 0, reg::AlControl, al, 2);
  std::array<std::uint8_t, 64> zeros{};
  exchange(Command::BWR, 0, reg::Fmmu0, zeros.data(), 64);
  exchange(Command::BWR, 0, reg::Sm0, zeros.data(), 32);
  exchange(Command::BWR, 0, reg::DcActivation, zeros.data(), 1);
  for (int i = 0; i < n; ++i) {
    SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
    s.station = static_cast<std::uint16_t>(0x1001 + i);
    std::uint8_t a[2];
    put16(a, s.station);
    if (exchange(Command::APWR, static_cast<std::uint16_t>(-i), reg::StationAddress, a, 2) != 1)
      throw FieldbusError("slave " + std::to_string(i) + ": station address not accepted");
    s.identity = {sii_read32(i, sii::VendorId), sii_read32(i, sii::ProductCode), sii_read32(i, sii::Revision),
                  sii_read32(i, sii::Serial)};
    const std::uint32_t rx = sii_read32(i, sii::RxMailboxOffset), tx = sii_read32(i, sii::TxMailboxOffset);
    s.mailbox = {static_cast<std::uint16_t>(rx), static_cast<std::uint16_t>(rx >> 16), static_cast<std::uint16_t>(tx),
                 static_cast<std::uint16_t>(tx >> 16)};
    if (!(sii_read32(i, sii::MailboxProtocol) & sii::ProtocolCoE))
      throw FieldbusError("slave " + std::to_string(i) + ": no CoE mailbox in its SII");
    std::vector<std::uint16_t> cat;  // the categories, two words per read, up to the end marker
    for (std::uint16_t w = sii::CategoriesStart; w < sii::CategoriesStart + 512; w = static_cast<std::uint16_t>(w + 2)) {
      const std::uint32_t v = sii_read32(i, w);
      cat.push_back(static_cast<std::uint16_t>(v));
      cat.push_back(static_cast<std::uint16_t>(v >> 16));
      if (v == 0xFFFFFFFF || !sii_device_name(cat).empty()) break;  // erased EEPROM, or found
    }
    s.name = sii_device_name(cat);
    if (i < 2 || i == n - 1)
      log_.push_back("slave " + std::to_string(i) + ": station " + hex(s.station) + ", '" + s.name + "', vendor " +
                     hex(s.identity.vendor, 8) + ", product " + hex(s.identity.product, 8) + ", serial " +
                     std::to_string(s.identity.serial));
  }
  return n;
}

std::uint32_t Master::sii_read32(int i, std::uint16_t word) {
  const std::uint16_t st = slaves_[static_cast<std::size_t>(i)].station;
  std::uint8_t cmd[6];
  put16(cmd, reg::EepromReadCommand);
  put32(cmd + 2, word);
  if (exchange(Command::FPWR, st, reg::EepromControl, cmd, 6) != 1) throw FieldbusError("slave " + std::to_string(i) + ": SII read refused");
  for (int poll = 0; poll < 100; ++poll) {
    std::uint8_t ctl[2];
    if (exchange(Command::FPRD, st, reg::EepromControl, ctl, 2) == 1 && !(get16(ctl) & reg::EepromBusy)) {
      std::uint8_t d[4];
      exchange(Command::FPRD, st, reg::EepromData, d, 4);
      return get32(d);
    }
  }
  throw FieldbusError("slave " + std::to_string(i) + ": SII stays busy");
}

AlState Master::read_state(int i, std::uint16_t* code) {
  std::uint8_t st[6] = {};
  if (exchange(Command::FPRD, slaves_[static_cast<std::size_t>(i)].station, reg::AlStatus, st, 6) != 1)
    throw FieldbusError("slave " + std::to_string(i) + ": AL status not readable");
  if (code) *code = get16(st + 4);
  return static_cast<AlState>(st[0] & 0x0F);
}

void Master::request_state(int i, AlState want) {
  const std::uint16_t station = slaves_[static_cast<std::size_t>(i)].station;
  std::uint8_t c[2] = {static_cast<std::uint8_t>(want), 0};
  exchange(Command::FPWR, station, reg::AlControl, c, 2);
  for (int poll = 0; poll < 50; ++poll) {
    std::uint8_t st[6] = {};
    if (exchange(Command::FPRD, station, reg::AlStatus, st, 6) != 1) continue;
    if ((st[0] & 0x0F) == static_cast<std::uint8_t>(want) && !(st[0] & kAlError)) return;
    if (st[0] & kAlError)
      throw FieldbusError("slave " + std::to_string(i) + ": refused " + to_string(want) + ", AL status code " +
                          hex(get16(st + 4)) + " (" + al_code_text(get16(st + 4)) + ")");
    t_.sleep(rt::kMilli);
  }
  throw FieldbusError("slave " + std::to_string(i) + ": did not reach " + to_string(want));
}

void Master::mailbox_exchange(int i, const SdoMessage& req, SdoMessage& rsp, std::array<std::uint8_t, 1024>& buf) {
  const SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
  if (s.mailbox.rx_size > buf.size() || s.mailbox.tx_size > buf.size()) throw FieldbusError("mailbox too large");
  std::array<std::uint8_t, 1024> out{};
  if (encode_sdo(req, {out.data(), s.mailbox.rx_size}) == 0)
    throw FieldbusError("slave " + std::to_string(i) + ": SDO data larger than the mailbox (segmented transfer not implemented)");
  std::memcpy(buf.data(), out.data(), s.mailbox.rx_size);
  if (exchange(Command::FPWR, s.station, s.mailbox.rx_offset, buf.data(), s.mailbox.rx_size) != 1)
    throw FieldbusError("slave " + std::to_string(i) + ": mailbox write not accepted");
  for (int poll = 0; poll < 100; ++poll) {
    std::uint8_t st = 0;
    exchange(Command::FPRD, s.station, reg::Sm0 + reg::SmSize + 5, &st, 1);
    if (!(st & reg::SmStatusMailboxFull)) {
      t_.sleep(100 * rt::kMicro);
      continue;
    }
    exchange(Command::FPRD, s.station, s.mailbox.tx_offset, buf.data(), s.mailbox.tx_size);
    if (!decode_sdo({buf.data(), s.mailbox.tx_size}, rsp)) throw FieldbusError("slave " + std::to_string(i) + ": not a CoE SDO answer");
    if (rsp.kind == SdoMessage::Abort)
      throw FieldbusError("slave " + std::to_string(i) + ": SDO " + hex(req.index) + ":" + std::to_string(req.subindex) +
                          " aborted, " + hex(rsp.data, 8) + " (" + sdo_abort_text(rsp.data) + ")");
    return;
  }
  throw FieldbusError("slave " + std::to_string(i) + ": no SDO answer");
}

std::uint32_t Master::sdo_read(int i, std::uint16_t index, std::uint8_t sub) {
  const std::string b = sdo_read_bytes(i, index, sub);
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < b.size() && k < 4; ++k) v |= std::uint32_t(static_cast<std::uint8_t>(b[k])) << (8 * k);
  return v;
}

std::string Master::sdo_read_bytes(int i, std::uint16_t index, std::uint8_t sub) {
  SdoMessage req{.kind = SdoMessage::UploadRequest, .index = index, .subindex = sub, .counter = static_cast<std::uint8_t>(1 + seq_ % 7)}, rsp;
  std::array<std::uint8_t, 1024> buf{};
  mailbox_exchange(i, req, rsp, buf);
  if (rsp.bytes) return std::string(reinterpret_cast<const char*>(rsp.bytes), rsp.nbytes);
  std::string b(rsp.size, '\0');
  for (std::size_t k = 0; k < b.size(); ++k) b[k] = static_cast<char>(rsp.data >> (8 * k));
  return b;
}

void Master::sdo_write(int i, std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) {
  SdoMessage req{SdoMessage::DownloadRequest, index, sub, size, value, static_cast<std::uint8_t>(1 + seq_ % 7)}, rsp;
  std::array<std::uint8_t, 1024> buf{};
  mailbox_exchange(i, req, rsp, buf);
}

void Master::sdo_write_bytes(int i, std::uint16_t index, std::uint8_t sub, const std::string& bytes) {
  SdoMessage req{.kind = SdoMessage::DownloadRequest, .index = index, .subindex = sub, .counter = static_cast<std::uint8_t>(1 + seq_ % 7),
                 .bytes = reinterpret_cast<const std::uint8_t*>(bytes.data()), .nbytes = static_cast<std::uint16_t>(bytes.size())}, rsp;
  std::array<std::uint8_t, 1024> buf{};
  mailbox_exchange(i, req, rsp, buf);
}

void Master::configure() {
  if (slaves_.empty()) throw FieldbusError("configure before scan");
  for (int i = 0; i < slave_count(); ++i) {
    const SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
    std::uint8_t sm[16] = {};
    put16(sm, s.mailbox.rx_offset), put16(sm + 2, s.mailbox.rx_size), sm[4] = 0x26, sm[6] = 1;
    put16(sm + 8, s.mailbox.tx_offset), put16(sm + 10, s.mailbox.tx_size), sm[12] = 0x22, sm[14] = 1;
    exchange(Command::FPWR, s.station, reg::Sm0, sm, 16);
    request_state(i, AlState::PreOp);
  }
  log_.push_back(std::to_string(slave_count()) + " slaves: INIT -> PRE-OP (mailbox on SM0 / SM1)");
  configure_process_data();
  if (cfg_.distributed_clocks) configure_dc();
  build_cyclic_frames();
  for (int i = 0; i < slave_count(); ++i) request_state(i, AlState::SafeOp);
  log_.push_back(std::to_string(slave_count()) + " slaves: PRE-OP -> SAFE-OP (PDO mapping 0x1600 / 0x1A00 by SDO, SM2 / SM3, FMMU)");
}

void Master::configure_process_data() {
  const DriveMapping& m = cfg_.mapping;
  if (m.rx.size() > 8 || m.tx.size() > 8) throw ArgumentError("at most 8 entries per PDO");
  auto bytes = [](const std::vector<std::uint32_t>& e) {
    std::uint16_t n = 0;
    for (auto x : e) n = static_cast<std::uint16_t>(n + (x & 0xff) / 8);
    return n;
  };
  const std::uint16_t ob = bytes(m.rx), ib = bytes(m.tx);
  out_total_ = std::size_t(ob) * slaves_.size();
  image_.assign(out_total_ + std::size_t(ib) * slaves_.size(), 0);
  for (int i = 0; i < slave_count(); ++i) {
    SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
    struct Pdo {
      std::uint16_t assign, pdo;
      const std::vector<std::uint32_t>* entries;
    };
    for (const auto& [assign, pdo, entries] : {Pdo{0x1C12, 0x1600, &m.rx}, Pdo{0x1C13, 0x1A00, &m.tx}}) {
      sdo_write(i, assign, 0, 0, 1);
      sdo_write(i, pdo, 0, 0, 1);
      for (std::size_t k = 0; k < entries->size(); ++k) sdo_write(i, pdo, static_cast<std::uint8_t>(k + 1), (*entries)[k], 4);
      sdo_write(i, pdo, 0, static_cast<std::uint32_t>(entries->size()), 1);
      sdo_write(i, assign, 1, pdo, 2);
      sdo_write(i, assign, 0, 1, 1);
    }
    sdo_write(i, cia402::obj::ModesOfOperation, 0, static_cast<std::uint8_t>(cfg_.mode), 1);
    s.out_offset = static_cast<std::uint16_t>(i * ob);
    s.out_bytes = ob;
    s.in_offset = static_cast<std::uint16_t>(out_total_ + std::size_t(i) * ib);
    s.in_bytes = ib;
    using namespace cia402::obj;
    find_offsets(m.rx, {{Controlword, &s.o_cw}, {ModesOfOperation, &s.o_mode}, {TargetPosition, &s.o_tpos},
                        {TargetVelocity, &s.o_tvel}, {TargetTorque, &s.o_ttrq}});
    find_offsets(m.tx, {{Statusword, &s.i_sw}, {ModesDisplay, &s.i_mode}, {PositionActual, &s.i_pos},
                        {VelocityActual, &s.i_vel}, {TorqueActual, &s.i_trq}});
    if (s.o_cw < 0 || s.i_sw < 0) throw ArgumentError("the PDO mapping must hold the controlword and the statusword");
    // SM2 outputs at 0x1100 and SM3 inputs at 0x1180 (buffered mode), FMMU0 write, FMMU1 read
    std::uint8_t sm[16] = {};
    put16(sm, 0x1100), put16(sm + 2, ob), sm[4] = 0x64, sm[6] = ob ? 1 : 0;
    put16(sm + 8, 0x1180), put16(sm + 10, ib), sm[12] = 0x20, sm[14] = ib ? 1 : 0;
    exchange(Command::FPWR, s.station, reg::Sm0 + 2 * reg::SmSize, sm, 16);
    std::uint8_t f[32] = {};
    put32(f, s.out_offset), put16(f + 4, ob), f[7] = 7, put16(f + 8, 0x1100), f[11] = reg::FmmuWrite, f[12] = 1;
    put32(f + 16, s.in_offset), put16(f + 20, ib), f[23] = 7, put16(f + 24, 0x1180), f[27] = reg::FmmuRead, f[28] = 1;
    exchange(Command::FPWR, s.station, reg::Fmmu0, f, 32);
  }
  expected_lrw_ = static_cast<std::uint16_t>(slaves_.size() * ((ob ? 2 : 0) + (ib ? 1 : 0)));
  target_pos_.assign(slaves_.size(), 0);
  target_vel_.assign(slaves_.size(), 0);
  target_trq_.assign(slaves_.size(), 0);
  cw_.assign(slaves_.size(), 0);
  drive_faulted_.assign(slaves_.size(), 0);
  slave_bad_.assign(slaves_.size(), 0);
  stopped_.assign(slaves_.size(), 1);
  log_.push_back("process image: " + std::to_string(out_total_) + " output + " + std::to_string(image_.size() - out_total_) +
                 " input bytes, expected LRW working counter " + std::to_string(expected_lrw_));
}

}  // namespace sinew::fieldbus
