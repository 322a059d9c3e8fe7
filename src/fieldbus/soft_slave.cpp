// SPDX-License-Identifier: BSD-3-Clause
// Soft EtherCAT slave: datagram addressing and working counters (ETG.1000.4 5.4), AL state machine
// (ETG.1000.6 6.4.1: upward one state at a time, error indicator cleared by acknowledge), SII
// EEPROM read (ESC datasheet II, 0x0502-0x050F), CoE mailbox on SM0 / SM1, FMMU process data,
// sync manager watchdog, and the distributed clock (ETG.1000.4 9.1 / ESC datasheet 9): receive
// time latch on a write to 0x0900, system time = local + offset (0x0920), drift control on a
// write to 0x0910 (compares with the written time plus the delay 0x0928), SYNC0 events.
#include "sinew/fieldbus/soft_slave.hpp"

#include <algorithm>
#include <cstdlib>

#include "sinew/fieldbus/coe.hpp"

namespace sinew::fieldbus {

namespace {
constexpr std::uint16_t sm(int n, int field) { return static_cast<std::uint16_t>(reg::Sm0 + reg::SmSize * n + field); }
bool covers(std::uint16_t ado, std::uint16_t n, std::uint16_t addr) { return addr >= ado && addr < ado + n; }
}  // namespace

SoftSlave::SoftSlave(const SoftSlaveConfig& cfg)
    : cfg_(cfg), mem_(reg::EscMemory, 0), sii_(make_sii(cfg.identity, cfg.mailbox, cfg.name)), drive_(cfg.motor) {
  mem_[reg::Type] = 0x11;  // "ET1100-like"
  mem_[reg::FmmuCount] = 4;
  mem_[reg::SmCount] = 4;
  mem_[reg::RamSize] = 4;  // KiB
  set_al_status();
}

rt::Nanos SoftSlave::local_time(rt::Nanos t) const noexcept {
  return cfg_.clock_start + t + static_cast<rt::Nanos>(static_cast<double>(t) * cfg_.clock_drift_ppm * 1e-6);
}

rt::Nanos SoftSlave::system_time(rt::Nanos t) const noexcept {
  return local_time(t) + static_cast<rt::Nanos>(get64(&mem_[reg::DcSystemTimeOffset])) + dc_adjust_ +
         static_cast<rt::Nanos>(dc_rate_ * static_cast<double>(t - dc_update_t_));
}

void SoftSlave::set_al_status() noexcept {
  mem_[reg::AlStatus] = static_cast<std::uint8_t>(static_cast<std::uint8_t>(state_) | (al_error_ ? kAlError : 0));
  put16(&mem_[reg::AlStatusCode], al_code_);
}

void SoftSlave::force_state(AlState s, std::uint16_t code) noexcept {
  if (s != AlState::Op) drive_.disable();
  state_ = s;
  al_error_ = code != 0;
  al_code_ = code;
  set_al_status();
}

void SoftSlave::advance(rt::Nanos t) noexcept {
  if (state_ == AlState::Op && last_outputs_t_ > 0 && t - last_outputs_t_ > cfg_.sm_watchdog_ns)
    force_state(AlState::SafeOp, al_code::SmWatchdog);
  const bool sync0 = (mem_[reg::DcActivation] & 0x03) == 0x03 && get32(&mem_[reg::DcSync0CycleTime]) > 0;
  if (sync0 && state_ >= AlState::SafeOp) {
    const auto cycle = static_cast<rt::Nanos>(get32(&mem_[reg::DcSync0CycleTime]));
    const rt::Nanos now = system_time(t);
    if (now - next_sync0_ > 100 * cycle) next_sync0_ = now - (now - next_sync0_) % cycle;  // long gap: resync
    bool stepped = false;
    while (now >= next_sync0_) {
      if (state_ != AlState::Op) drive_.disable();
      else drive_.step(static_cast<double>(cycle) * 1e-9);
      next_sync0_ += cycle;
      ++sync0_events_;
      stepped = true;
    }
    if (stepped) pack_inputs();
  }
  last_t_ = t;
}

void SoftSlave::process(Datagram& d, rt::Nanos t_in, rt::Nanos t_back, bool last) noexcept {
  advance(t_in);
  const std::uint16_t me = station_address();
  bool hit = false;
  bool read = false, write = false;
  switch (d.cmd) {
    case Command::APRD: case Command::APWR: case Command::APRW: case Command::ARMW:
      hit = d.adp == 0;
      d.set_adp(static_cast<std::uint16_t>(d.adp + 1));
      break;
    case Command::FPRD: case Command::FPWR: case Command::FPRW: case Command::FRMW: hit = d.adp == me; break;
    case Command::BRD: case Command::BWR: case Command::BRW:
      hit = true;
      d.set_adp(static_cast<std::uint16_t>(d.adp + 1));
      break;
    case Command::LRD: case Command::LWR: case Command::LRW: logical(d, t_in); return;
    default: return;
  }
  switch (d.cmd) {
    case Command::APRD: case Command::FPRD: case Command::BRD: read = hit; break;
    case Command::APWR: case Command::FPWR: case Command::BWR: write = hit; break;
    case Command::APRW: case Command::FPRW: case Command::BRW: read = write = hit; break;
    case Command::ARMW: case Command::FRMW: read = hit, write = !hit; break;
    default: break;
  }
  if (std::size_t(d.ado) + d.length > mem_.size() || (!read && !write)) return;
  if (read && write && d.cmd != Command::ARMW && d.cmd != Command::FRMW) {
    std::uint8_t tmp[kMaxDatagramData];
    std::memcpy(tmp, d.data, d.length);
    read_mem(d.ado, d.data, d.length, false, t_in);
    write_mem(d.ado, tmp, d.length, t_in, t_back, last);
    d.set_wkc(static_cast<std::uint16_t>(d.wkc + 3));
    return;
  }
  if (read) read_mem(d.ado, d.data, d.length, d.cmd == Command::BRD, t_in);
  if (write) write_mem(d.ado, d.data, d.length, t_in, t_back, last);
  d.set_wkc(static_cast<std::uint16_t>(d.wkc + 1));
}

void SoftSlave::read_mem(std::uint16_t ado, std::uint8_t* dst, std::uint16_t n, bool merge, rt::Nanos t) noexcept {
  if (ado < reg::DcSystemTime + 8 && ado + n > reg::DcSystemTime)
    put64(&mem_[reg::DcSystemTime], static_cast<std::uint64_t>(system_time(t)));
  if (merge) for (std::uint16_t i = 0; i < n; ++i) dst[i] |= mem_[ado + i];
  else std::memcpy(dst, &mem_[ado], n);
  const MailboxConfig& m = cfg_.mailbox;
  if (covers(ado, n, static_cast<std::uint16_t>(m.tx_offset + m.tx_size - 1)) && (mem_[sm(1, 6)] & 1))
    mem_[sm(1, 5)] &= static_cast<std::uint8_t>(~reg::SmStatusMailboxFull);
}

void SoftSlave::write_mem(std::uint16_t ado, const std::uint8_t* src, std::uint16_t n, rt::Nanos t_in,
                          rt::Nanos t_back, bool last) noexcept {
  const std::uint8_t sm_status[4] = {mem_[sm(0, 5)], mem_[sm(1, 5)], mem_[sm(2, 5)], mem_[sm(3, 5)]};
  std::memcpy(&mem_[ado], src, n);
  for (int i = 0; i < 4; ++i) mem_[sm(i, 5)] = sm_status[i];  // read-only registers
  set_al_status();
  if (covers(ado, n, reg::AlControl)) al_request(mem_[reg::AlControl]);
  if (covers(ado, n, reg::EepromControl) && (get16(&mem_[reg::EepromControl]) & reg::EepromReadCommand)) {
    const std::uint32_t w = get32(&mem_[reg::EepromAddress]);
    for (std::uint32_t i = 0; i < 4; ++i)
      put16(&mem_[reg::EepromData + 2 * i], w + i < sii_.size() ? sii_[w + i] : 0xFFFF);
    put16(&mem_[reg::EepromControl], 0x0040);  // done, not busy; 8-byte reads supported
  }
  if (covers(ado, n, reg::DcReceiveTime)) {  // latch
    put32(&mem_[reg::DcReceiveTime], static_cast<std::uint32_t>(local_time(t_in)));
    put32(&mem_[reg::DcReceiveTime + 4], static_cast<std::uint32_t>(local_time(last ? t_in : t_back)));
    put64(&mem_[reg::DcReceiveTimeEcat], static_cast<std::uint64_t>(local_time(t_in)));
  }
  if (covers(ado, n, reg::DcSystemTime)) {  // drift control: PI on the difference to the reference
    const auto received = static_cast<rt::Nanos>(get64(&mem_[reg::DcSystemTime]));
    const rt::Nanos diff = received + static_cast<rt::Nanos>(get32(&mem_[reg::DcSystemTimeDelay])) - system_time(t_in);
    dc_adjust_ += static_cast<rt::Nanos>(dc_rate_ * static_cast<double>(t_in - dc_update_t_));
    dc_update_t_ = t_in;
    dc_adjust_ += diff / 2;
    if (dc_last_sync_ > 0 && t_in > dc_last_sync_) dc_rate_ += 0.1 * static_cast<double>(diff) / static_cast<double>(t_in - dc_last_sync_);
    dc_last_sync_ = t_in;
    put32(&mem_[reg::DcSystemTimeDifference],
          static_cast<std::uint32_t>(std::min<rt::Nanos>(std::llabs(diff), 0x7FFFFFFF)) | (diff > 0 ? 0x80000000u : 0u));
  }
  if (covers(ado, n, reg::DcActivation)) next_sync0_ = static_cast<rt::Nanos>(get64(&mem_[reg::DcSync0StartTime]));
  const MailboxConfig& m = cfg_.mailbox;
  if (covers(ado, n, static_cast<std::uint16_t>(m.rx_offset + m.rx_size - 1)) && (mem_[sm(0, 6)] & 1)) mailbox_request(t_in);
}

bool SoftSlave::logical(Datagram& d, rt::Nanos t) noexcept {
  bool did_read = false, did_write = false;
  const std::uint32_t dl = d.logical(), dh = dl + d.length;
  for (int k = 0; k < 4; ++k) {
    const std::uint8_t* f = &mem_[reg::Fmmu0 + reg::FmmuSize * k];
    if (!(f[12] & 1)) continue;
    const std::uint32_t ls = get32(f), lh = ls + get16(f + 4);
    const std::uint16_t phys = get16(f + 8);
    const std::uint32_t lo = std::max(ls, dl), hi = std::min(lh, dh);
    if (lo >= hi || phys + (hi - ls) > mem_.size()) continue;
    std::uint8_t* mem = &mem_[phys + (lo - ls)];
    std::uint8_t* frame = d.data + (lo - dl);
    if (f[11] == reg::FmmuRead && d.cmd != Command::LWR && state_ >= AlState::SafeOp) {
      std::memcpy(frame, mem, hi - lo);
      did_read = true;
    } else if (f[11] == reg::FmmuWrite && d.cmd != Command::LRD && state_ == AlState::Op) {
      std::memcpy(mem, frame, hi - lo);
      did_write = true;
    }
  }
  std::uint16_t w = d.wkc;
  if (did_read) w = static_cast<std::uint16_t>(w + 1);
  if (did_write) w = static_cast<std::uint16_t>(w + (d.cmd == Command::LRW ? 2 : 1));
  d.set_wkc(w);
  if (did_write) {
    const bool free_run = (mem_[reg::DcActivation] & 0x03) != 0x03;
    const double dt = last_outputs_t_ > 0 ? std::clamp(static_cast<double>(t - last_outputs_t_) * 1e-9, 0.0, 0.01) : 0.0;
    last_outputs_t_ = t;
    unpack_outputs();
    if (free_run) {
      drive_.step(dt);
      pack_inputs();
    }
  }
  return did_write;
}

void SoftSlave::al_request(std::uint8_t control) noexcept {
  const auto want = static_cast<AlState>(control & 0x0F);
  const bool ack = control & kAlError;
  if (ack) al_error_ = false, al_code_ = 0;
  if (al_error_ && want > state_) return set_al_status();  // an error must be acknowledged first
  auto fail = [&](std::uint16_t code) {
    al_error_ = true;
    al_code_ = code;
    set_al_status();
  };
  if (want != AlState::Init && want != AlState::PreOp && want != AlState::SafeOp && want != AlState::Op)
    return fail(al_code::UnknownState);
  if (want == state_) return set_al_status();
  if (want < state_) {
    if (state_ == AlState::Op) drive_.disable();
    state_ = want;
    return set_al_status();
  }
  const MailboxConfig& m = cfg_.mailbox;
  std::uint16_t code = 0;
  switch (want) {
    case AlState::PreOp:
      if (state_ != AlState::Init) return fail(al_code::InvalidStateChange);
      if (get16(&mem_[sm(0, 0)]) != m.rx_offset || get16(&mem_[sm(0, 2)]) != m.rx_size || !(mem_[sm(0, 6)] & 1) ||
          get16(&mem_[sm(1, 0)]) != m.tx_offset || get16(&mem_[sm(1, 2)]) != m.tx_size || !(mem_[sm(1, 6)] & 1))
        return fail(al_code::InvalidMailboxConfig);
      break;
    case AlState::SafeOp:
      if (state_ != AlState::PreOp) return fail(al_code::InvalidStateChange);
      if (!check_process_data_config(code)) return fail(code);
      pack_inputs();
      break;
    case AlState::Op:
      if (state_ != AlState::SafeOp) return fail(al_code::InvalidStateChange);
      last_outputs_t_ = last_t_;
      break;
    default: break;
  }
  state_ = want;
  set_al_status();
}

bool SoftSlave::check_process_data_config(std::uint16_t& code) const noexcept {
  auto resolve = [&](std::uint16_t assign, std::array<Mapped, 8>& out, int& n, std::uint16_t& bytes) {
    n = 0;
    bytes = 0;
    const OdEntry* count = drive_.od.find(assign, 0);
    for (std::uint8_t a = 1; count && a <= count->value; ++a) {
      const OdEntry* pdo = drive_.od.find(assign, a);
      const OdEntry* len = pdo ? drive_.od.find(static_cast<std::uint16_t>(pdo->value), 0) : nullptr;
      for (std::uint8_t s = 1; len && s <= len->value && n < 8; ++s) {
        const std::uint32_t e = drive_.od.find(static_cast<std::uint16_t>(pdo->value), s)->value;
        OdEntry* obj = const_cast<SimDrive&>(drive_).od.find(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8));
        if (!obj || !obj->mappable || obj->bits != (e & 0xff)) return false;
        out[static_cast<std::size_t>(n++)] = {obj, static_cast<std::uint8_t>(obj->bits / 8)};
        bytes = static_cast<std::uint16_t>(bytes + obj->bits / 8);
      }
    }
    return true;
  };
  auto& self = const_cast<SoftSlave&>(*this);
  if (!resolve(0x1C12, self.rx_, self.nrx_, self.rx_bytes_) || get16(&mem_[sm(2, 2)]) != rx_bytes_ ||
      (rx_bytes_ && !(mem_[sm(2, 6)] & 1))) {
    code = al_code::InvalidOutputConfig;
    return false;
  }
  if (!resolve(0x1C13, self.tx_, self.ntx_, self.tx_bytes_) || get16(&mem_[sm(3, 2)]) != tx_bytes_ ||
      (tx_bytes_ && !(mem_[sm(3, 6)] & 1))) {
    code = al_code::InvalidInputConfig;
    return false;
  }
  if ((mem_[reg::DcActivation] & 0x03) == 0x03 && get32(&mem_[reg::DcSync0CycleTime]) == 0) {
    code = al_code::SyncError;
    return false;
  }
  return true;
}

void SoftSlave::pack_inputs() noexcept {
  std::uint8_t* p = &mem_[get16(&mem_[sm(3, 0)])];
  for (int i = 0; i < ntx_; ++i) {
    for (std::uint8_t b = 0; b < tx_[i].bytes; ++b) p[b] = static_cast<std::uint8_t>(tx_[i].entry->value >> (8 * b));
    p += tx_[i].bytes;
  }
}

void SoftSlave::unpack_outputs() noexcept {
  const std::uint8_t* p = &mem_[get16(&mem_[sm(2, 0)])];
  for (int i = 0; i < nrx_; ++i) {
    std::uint32_t v = 0;
    for (std::uint8_t b = 0; b < rx_[i].bytes; ++b) v |= std::uint32_t(p[b]) << (8 * b);
    rx_[i].entry->value = v;
    p += rx_[i].bytes;
  }
}

void SoftSlave::mailbox_request(rt::Nanos) noexcept {
  const MailboxConfig& m = cfg_.mailbox;
  mem_[sm(0, 5)] &= static_cast<std::uint8_t>(~reg::SmStatusMailboxFull);  // consumed
  SdoMessage req, rsp;
  if (!decode_sdo({&mem_[m.rx_offset], m.rx_size}, req)) return;
  rsp.index = req.index;
  rsp.subindex = req.subindex;
  rsp.counter = req.counter;
  std::uint32_t abort = 0;
  const OdEntry* entry = drive_.od.find(req.index, req.subindex);
  const bool text = entry && entry->bits == 0;
  if (req.kind == SdoMessage::UploadRequest && text) {
    rsp.kind = SdoMessage::UploadResponse;
    rsp.bytes = reinterpret_cast<const std::uint8_t*>(entry->text.data());
    rsp.nbytes = static_cast<std::uint16_t>(std::min<std::size_t>(entry->text.size(), m.tx_size - kSdoFrame));
  } else if (req.kind == SdoMessage::DownloadRequest && text && req.bytes) {
    rsp.kind = SdoMessage::DownloadResponse;
    if (!entry->writable) abort = sdo_abort::ReadOnly;
    else drive_.od.find(req.index, req.subindex)->text.assign(reinterpret_cast<const char*>(req.bytes), req.nbytes);
  } else if (req.kind == SdoMessage::UploadRequest) {
    abort = drive_.od.read(req.index, req.subindex, rsp.data, rsp.size);
    rsp.kind = SdoMessage::UploadResponse;
  } else if (req.kind == SdoMessage::DownloadRequest) {
    const bool mapping = req.index == 0x1C12 || req.index == 0x1C13 || (req.index & 0xFE00) == 0x1600 ||
                         (req.index & 0xFE00) == 0x1A00;
    if (mapping && state_ != AlState::PreOp) abort = sdo_abort::StateRefused;
    if (!abort && ((req.index & 0xFE00) == 0x1600 || (req.index & 0xFE00) == 0x1A00) && req.subindex > 0) {
      const OdEntry* o = drive_.od.find(static_cast<std::uint16_t>(req.data >> 16), static_cast<std::uint8_t>(req.data >> 8));
      if (!o || !o->mappable || o->bits != (req.data & 0xff)) abort = sdo_abort::NotMappable;
    }
    if (!abort) abort = drive_.od.write(req.index, req.subindex, req.data, req.size);
    rsp.kind = SdoMessage::DownloadResponse;
  } else {
    abort = sdo_abort::UnknownCommand;
  }
  if (abort) {
    rsp.kind = SdoMessage::Abort;
    rsp.data = abort;
  }
  std::memset(&mem_[m.tx_offset], 0, m.tx_size);
  encode_sdo(rsp, {&mem_[m.tx_offset], m.tx_size});
  mem_[sm(1, 5)] |= reg::SmStatusMailboxFull;
}

}  // namespace sinew::fieldbus
