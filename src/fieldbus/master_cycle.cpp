// SPDX-License-Identifier: BSD-3-Clause
// The master's cycle: one frame [FRMW DC sync][LRW process image][BRD AL status] (and, while a
// fault is being handled, per-slave FPRD AL status and FPWR AL control to acknowledge errors
// and request OP). Working counters expected: FRMW N, LRW sum of 2 (outputs) + 1 (inputs) per
// slave, BRD N. noexcept and allocation-free.
#include <algorithm>

#include "sinew/fieldbus/master.hpp"

namespace sinew::fieldbus {

namespace {
constexpr std::uint8_t kIdxCyclic = 0x80;  // cyclic frames: 0x80 | cycle mod 128 (bring-up: 1..0x7F)
constexpr std::size_t kFirstIndex = kEthHeader + kEcatHeader + 1;  // index byte of the first datagram
constexpr int kFixed = 3;                  // FRMW, LRW, BRD
}  // namespace

const char* to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::LostFrame: return "lost frame";
    case EventKind::WkcError: return "working counter error";
    case EventKind::SlaveState: return "slave left OP";
    case EventKind::DriveFault: return "drive fault";
    case EventKind::QuickStop: return "quick stop";
    case EventKind::Recovered: return "recovered";
    case EventKind::SendError: return "send error";
  }
  return "?";
}

const char* to_string(CycleStatus s) noexcept {
  switch (s) {
    case CycleStatus::Ok: return "ok";
    case CycleStatus::LostFrame: return "lost frame";
    case CycleStatus::WkcError: return "working counter error";
    case CycleStatus::SlaveNotOp: return "slave not in OP";
    case CycleStatus::DriveFault: return "drive fault";
    case CycleStatus::Recovering: return "recovering";
  }
  return "?";
}

std::string describe(const BusEvent& e) {
  std::string s = "cycle " + std::to_string(e.cycle) + ": " + to_string(e.kind);
  if (e.slave >= 0) s += ", slave " + std::to_string(e.slave);
  if (e.kind == EventKind::WkcError) s += ", working counter " + std::to_string(e.code) + " expected " + std::to_string(e.detail);
  if (e.kind == EventKind::SlaveState)
    s += std::string(", now ") + to_string(static_cast<AlState>(e.detail & 0x0F)) + ((e.detail & kAlError) ? " + error" : "") +
         ", AL status code " + std::to_string(e.code) + " (" + al_code_text(static_cast<std::uint16_t>(e.code)) + ")";
  if (e.kind == EventKind::DriveFault) s += ", statusword " + std::to_string(e.code);
  if (e.kind == EventKind::QuickStop) s += ": every drive to quick stop / torque off";
  return s;
}

int max_drives_per_frame(const DriveMapping& m) noexcept {
  std::size_t per = 0;  // bytes of one drive's outputs and inputs
  for (const auto* e : {&m.rx, &m.tx})
    for (auto x : *e) per += (x & 0xff) / 8;
  // and room in the diagnosis frame (the same datagrams) for one slave's AL status read and AL
  // control write
  const std::size_t fixed = kEthHeader + kEcatHeader + (kDatagramHeader + 8 + kWkcSize) + (kDatagramHeader + kWkcSize) +
                            (kDatagramHeader + 2 + kWkcSize) + (kDatagramHeader + 6 + kWkcSize) + (kDatagramHeader + 2 + kWkcSize);
  return per == 0 ? 65535 : static_cast<int>((kMaxFrame - fixed) / per);
}

void Master::build_cyclic_frames() {
  const auto n = slaves_.size();
  FrameBuilder fb(cyc_);
  fb.add(cfg_.distributed_clocks ? Command::FRMW : Command::NOP, kIdxCyclic, slaves_[0].station, reg::DcSystemTime, 8);
  if (!fb.add_logical(Command::LRW, kIdxCyclic, 0, static_cast<std::uint16_t>(image_.size())) ||
      !fb.add(Command::BRD, kIdxCyclic, 0, reg::AlStatus, 2))
    throw FieldbusError("the process data of " + std::to_string(n) + " drives (" + std::to_string(image_.size()) +
                        " bytes) does not fit one Ethernet frame; several frames per cycle are not supported yet");
  cyclic_len_ = fb.size();
  // diagnosis frame: the same, plus AL status reads and AL control writes for a window of slaves
  // (all of them when they fit; otherwise the window moves on every cycle)
  constexpr std::size_t pair = (kDatagramHeader + 6 + kWkcSize) + (kDatagramHeader + 2 + kWkcSize);
  diag_window_ = std::min(n, (kMaxFrame - fb.payload()) / pair);
  if (diag_window_ == 0) throw FieldbusError("no room for the diagnosis datagrams in the cyclic frame");
  FrameBuilder db(diag_);
  db.add(cfg_.distributed_clocks ? Command::FRMW : Command::NOP, kIdxCyclic, slaves_[0].station, reg::DcSystemTime, 8);
  db.add_logical(Command::LRW, kIdxCyclic, 0, static_cast<std::uint16_t>(image_.size()));
  db.add(Command::BRD, kIdxCyclic, 0, reg::AlStatus, 2);
  for (std::size_t j = 0; j < diag_window_; ++j) db.add(Command::FPRD, kIdxCyclic, 0, reg::AlStatus, 6);
  for (std::size_t j = 0; j < diag_window_; ++j) db.add(Command::FPWR, kIdxCyclic, 0, reg::AlControl, 2);
  diag_len_ = db.size();
}

void Master::push(EventKind k, int slave, std::uint32_t code, std::uint32_t detail) noexcept {
  events_.try_push(BusEvent{counters_.cycles, k, slave, code, detail});  // a full log drops the newest
}

std::int32_t Master::position(int i) const noexcept {
  const SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
  return s.i_pos < 0 ? 0 : static_cast<std::int32_t>(get32(&image_[s.in_offset + std::size_t(s.i_pos)]));
}
std::int32_t Master::velocity(int i) const noexcept {
  const SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
  return s.i_vel < 0 ? 0 : static_cast<std::int32_t>(get32(&image_[s.in_offset + std::size_t(s.i_vel)]));
}
std::int16_t Master::torque(int i) const noexcept {
  const SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
  return s.i_trq < 0 ? 0 : static_cast<std::int16_t>(get16(&image_[s.in_offset + std::size_t(s.i_trq)]));
}
std::uint16_t Master::statusword(int i) const noexcept {
  const SlaveInfo& s = slaves_[static_cast<std::size_t>(i)];
  return get16(&image_[s.in_offset + std::size_t(s.i_sw)]);
}
bool Master::all_enabled() const noexcept {
  for (int i = 0; i < slave_count(); ++i)
    if (drive_state(i) != cia402::State::OperationEnabled) return false;
  return !slaves_.empty();
}

void Master::write_outputs(bool diag) noexcept {
  using cia402::State;
  std::memcpy(tx_.data(), diag ? diag_.data() : cyc_.data(), diag ? diag_len_ : cyclic_len_);
  for (std::size_t i = 0; i < slaves_.size(); ++i) {
    const SlaveInfo& s = slaves_[i];
    const State st = drive_state(static_cast<int>(i));
    std::uint16_t c;
    if (!started_) c = bus_state_ == AlState::Op ? cia402::controlword_toward_enabled(st, cw_[i]) : 0;
    else if (faulted_ && st == State::Fault) c = cia402::controlword_toward_enabled(st, cw_[i]);  // reset it
    else if (faulted_ || (recovering_ && !stopped_[i]))  // hold quick stop until the drive has taken it
      c = (st == State::OperationEnabled || st == State::QuickStopActive) ? cia402::cw::QuickStop : cia402::cw::DisableVoltage;
    else c = cia402::controlword_toward_enabled(st, cw_[i]);
    cw_[i] = c;
    const bool follow = !faulted_ && !recovering_ && started_ && st == State::OperationEnabled;
    std::uint8_t* o = &image_[s.out_offset];
    put16(o + s.o_cw, c);
    if (s.o_mode >= 0) o[s.o_mode] = static_cast<std::uint8_t>(cfg_.mode);
    if (s.o_tpos >= 0) put32(o + s.o_tpos, static_cast<std::uint32_t>(follow ? target_pos_[i] : position(static_cast<int>(i))));
    if (s.o_tvel >= 0) put32(o + s.o_tvel, static_cast<std::uint32_t>(follow ? target_vel_[i] : 0));
    if (s.o_ttrq >= 0) put16(o + s.o_ttrq, static_cast<std::uint16_t>(follow ? target_trq_[i] : 0));
  }
  // the LRW data is the 2nd datagram: after Ethernet + EtherCAT headers, the 8-byte FRMW, its header
  const std::size_t lrw = kEthHeader + kEcatHeader + (kDatagramHeader + 8 + kWkcSize) + kDatagramHeader;
  std::memcpy(&tx_[lrw], image_.data(), out_total_);
  if (diag) {
    std::size_t rd = lrw + image_.size() + kWkcSize + kDatagramHeader + 2 + kWkcSize;  // first FPRD header
    std::size_t wr = rd + diag_window_ * (kDatagramHeader + 6 + kWkcSize);              // first FPWR header
    for (std::size_t j = 0; j < diag_window_; ++j, rd += kDatagramHeader + 6 + kWkcSize, wr += kDatagramHeader + 2 + kWkcSize) {
      const std::size_t i = (diag_first_ + j) % slaves_.size();
      put16(&tx_[rd + 2], slaves_[i].station);
      if (slave_bad_[i]) put16(&tx_[wr + 2], slaves_[i].station);  // addressed: acknowledge and request OP
      tx_[wr + kDatagramHeader] = static_cast<std::uint8_t>(AlState::Op) | kAlError;
    }
  }
}

void Master::enter_fault() noexcept {
  std::fill(stopped_.begin(), stopped_.end(), 0);  // recovery waits until each drive has left operation enabled
  if (!faulted_) {
    faulted_ = true;
    ++counters_.faults;
    push(EventKind::QuickStop, -1, 0, 0);
  }
  recovering_ = false;
}

CycleResult Master::cycle() noexcept {
  CycleResult r;
  ++counters_.cycles;
  const bool diag = faulted_;
  write_outputs(diag);
  const std::size_t len = diag ? diag_len_ : cyclic_len_;
  const auto idx = static_cast<std::uint8_t>(kIdxCyclic | (counters_.cycles & 0x7F));
  tx_[kFirstIndex] = idx;  // a late answer to an earlier cycle is not taken for this one
  const rt::Nanos t0 = t_.now();
  if (!t_.send({tx_.data(), len})) {
    ++counters_.send_errors;
    if (!last_lost_) push(EventKind::SendError, -1, 0, 0);
  }
  std::array<Datagram, kFixed + 2 * 64> d;
  int nd = -1;
  for (;;) {
    const rt::Nanos left = cfg_.receive_timeout_ns - (t_.now() - t0);
    const int n = left > 0 ? t_.receive(rx_, left) : 0;
    if (n <= 0) break;
    nd = parse_frame({rx_.data(), static_cast<std::size_t>(n)}, d);
    if (nd >= kFixed && d[0].index == idx && d[1].cmd == Command::LRW) break;
    nd = -1;  // a stale or foreign frame
  }
  r.rtt_ns = t_.now() - t0;
  if (nd < kFixed) {
    ++counters_.lost_frames;
    if (!last_lost_) push(EventKind::LostFrame, -1, 0, 0);
    last_lost_ = true;
    if (started_) enter_fault();
    r.status = CycleStatus::LostFrame;
    return r;
  }
  last_lost_ = false;
  std::memcpy(&image_[out_total_], d[1].data + out_total_, image_.size() - out_total_);
  const auto n = static_cast<std::uint16_t>(slaves_.size());
  const bool wkc_ok = d[1].wkc == expected_lrw_ && d[2].wkc == n && (!cfg_.distributed_clocks || d[0].wkc == n);
  bus_state_ = static_cast<AlState>(d[2].data[0] & 0x0F);
  const bool al_ok = bus_state_ == AlState::Op && !(d[2].data[0] & kAlError);
  if (!wkc_ok) {
    ++counters_.wkc_errors;
    if (!last_wkc_bad_) push(EventKind::WkcError, -1, d[1].wkc, expected_lrw_);
    r.status = CycleStatus::WkcError;
  }
  last_wkc_bad_ = !wkc_ok;
  if (!al_ok && r.status == CycleStatus::Ok) r.status = CycleStatus::SlaveNotOp;
  bool drive_fault = false;
  for (int i = 0; i < n; ++i) {
    const auto st = drive_state(i);
    if (st != cia402::State::OperationEnabled) stopped_[static_cast<std::size_t>(i)] = 1;
    const bool f = st == cia402::State::Fault || st == cia402::State::FaultReactionActive;
    if (f && !drive_faulted_[static_cast<std::size_t>(i)]) push(EventKind::DriveFault, i, statusword(i), 0);
    drive_faulted_[static_cast<std::size_t>(i)] = f;
    drive_fault = drive_fault || f;
  }
  if (drive_fault && r.status == CycleStatus::Ok) r.status = CycleStatus::DriveFault;
  if (diag && nd == kFixed + 2 * static_cast<int>(diag_window_)) {
    for (std::size_t j = 0; j < diag_window_; ++j) {
      const std::size_t i = (diag_first_ + j) % slaves_.size();
      const std::uint8_t* st = d[kFixed + j].data;
      const bool bad = (st[0] & 0x0F) != static_cast<std::uint8_t>(AlState::Op) || (st[0] & kAlError);
      if (bad && !slave_bad_[i]) push(EventKind::SlaveState, static_cast<int>(i), get16(st + 4), st[0]);
      slave_bad_[i] = bad;
    }
    diag_first_ = (diag_first_ + diag_window_) % slaves_.size();
  }
  if (!started_) return r;
  if (r.status != CycleStatus::Ok) {
    enter_fault();
    return r;
  }
  if (faulted_) {  // the cause is gone: re-enable the drives
    faulted_ = false;
    recovering_ = true;
  }
  if (recovering_) {
    if (all_enabled() && std::all_of(stopped_.begin(), stopped_.end(), [](std::uint8_t x) { return x != 0; })) {
      recovering_ = false;
      ++counters_.recoveries;
      push(EventKind::Recovered, -1, 0, 0);
    } else {
      r.status = CycleStatus::Recovering;
    }
  }
  return r;
}

void Master::start(int max_cycles) {
  if (cyclic_len_ == 0) throw FieldbusError("start before configure");
  started_ = false;
  for (int k = 0; k < 10; ++k) {  // valid outputs before OP (ETG.1020: SAFE-OP -> OP needs them)
    cycle();
    t_.sleep(cfg_.period_ns);
  }
  std::uint8_t c[2] = {static_cast<std::uint8_t>(AlState::Op), 0};
  exchange(Command::BWR, 0, reg::AlControl, c, 2);
  for (int k = 0; k < max_cycles; ++k) {
    cycle();
    if (bus_state_ == AlState::Op && all_enabled()) {
      started_ = true;
      counters_ = MasterCounters{};  // bring-up cycles (SAFE-OP, enabling) are not counted
      log_.push_back("bus: OP, " + std::to_string(slave_count()) + " drives in operation enabled after " +
                     std::to_string(k + 1) + " cycles");
      BusEvent e;
      while (events_.try_pop(e)) {
      }
      return;
    }
    t_.sleep(cfg_.period_ns);
  }
  std::string why;
  for (int i = 0; i < slave_count(); ++i) {
    std::uint16_t code = 0;
    const AlState s = read_state(i, &code);
    if (s != AlState::Op || code) why += " slave " + std::to_string(i) + " " + to_string(s) + " code " + std::to_string(code) + ";";
    if (drive_state(i) != cia402::State::OperationEnabled)
      why += std::string(" drive ") + std::to_string(i) + " " + cia402::to_string(drive_state(i)) + ";";
  }
  throw FieldbusError("bus did not reach OP with every drive enabled:" + why);
}

}  // namespace sinew::fieldbus
