// SPDX-License-Identifier: BSD-3-Clause
// Distributed clocks on the master side (ETG.1000.4 section 9.1.3; ETG.1020 section 21):
// 1. BWR to 0x0900 latches every slave's port receive times as the frame passes out and back;
// 2. the loop time behind slave i is t1 - t0 (port 1 minus port 0), so its propagation delay
//    from the reference (slave 0) is ((t1 - t0)_ref - (t1 - t0)_i) / 2 on a line;
// 3. offset_i = master time + delay_i - local receive time_i (0x0920), delay_i to 0x0928;
// 4. static drift compensation: repeated FRMW of the reference's system time (0x0910);
// 5. SYNC0: cycle time 0x09A0, start time 0x0990 a whole number of periods ahead, 0x0981 = 3.
#include <algorithm>

#include "sinew/fieldbus/master.hpp"

namespace sinew::fieldbus {

void Master::configure_dc() {
  std::uint8_t z[4] = {};
  exchange(Command::BWR, 0, reg::DcReceiveTime, z, 4);
  const rt::Nanos master_t = t_.now();
  std::vector<std::int64_t> loop(slaves_.size()), ecat(slaves_.size());
  for (std::size_t i = 0; i < slaves_.size(); ++i) {
    std::uint8_t r[8], e[8];
    if (exchange(Command::FPRD, slaves_[i].station, reg::DcReceiveTime, r, 8) != 1 ||
        exchange(Command::FPRD, slaves_[i].station, reg::DcReceiveTimeEcat, e, 8) != 1)
      throw FieldbusError("slave " + std::to_string(i) + ": DC receive times not readable");
    loop[i] = static_cast<std::int32_t>(get32(r + 4) - get32(r));
    ecat[i] = static_cast<std::int64_t>(get64(e));
  }
  for (std::size_t i = 0; i < slaves_.size(); ++i) {
    const rt::Nanos delay = (loop[0] - loop[i]) / 2;
    slaves_[i].dc_delay_ns = delay;
    std::uint8_t off[8], d[4];
    put64(off, static_cast<std::uint64_t>(master_t + delay - ecat[i]));
    put32(d, static_cast<std::uint32_t>(delay));
    exchange(Command::FPWR, slaves_[i].station, reg::DcSystemTimeOffset, off, 8);
    exchange(Command::FPWR, slaves_[i].station, reg::DcSystemTimeDelay, d, 4);
  }
  for (int k = 0; k < cfg_.dc_settle_frames; ++k) {
    std::uint8_t st[8] = {};
    exchange(Command::FRMW, slaves_[0].station, reg::DcSystemTime, st, 8);
    t_.sleep(cfg_.period_ns);
  }
  const rt::Nanos now = system_time(0), T = cfg_.period_ns;
  const rt::Nanos start = (now / T + 50) * T;  // 50 periods ahead, on the period grid
  for (const SlaveInfo& s : slaves_) {
    std::uint8_t c[4], st[8], act = 0x03;
    put32(c, static_cast<std::uint32_t>(T));
    put64(st, static_cast<std::uint64_t>(start));
    exchange(Command::FPWR, s.station, reg::DcSync0CycleTime, c, 4);
    exchange(Command::FPWR, s.station, reg::DcSync0StartTime, st, 8);
    exchange(Command::FPWR, s.station, reg::DcActivation, &act, 1);
  }
  log_.push_back("distributed clocks: reference slave 0, delays up to " + std::to_string(slaves_.back().dc_delay_ns) +
                 " ns, max system time difference " + std::to_string(dc_max_difference()) + " ns, SYNC0 every " +
                 std::to_string(T / 1000) + " us");
}

rt::Nanos Master::system_time(int i) {
  std::uint8_t st[8] = {};
  exchange(Command::FPRD, slaves_[static_cast<std::size_t>(i)].station, reg::DcSystemTime, st, 8);
  return static_cast<rt::Nanos>(get64(st));
}

std::int64_t Master::dc_max_difference() {
  std::int64_t worst = 0;
  for (std::size_t i = 1; i < slaves_.size(); ++i) {
    std::uint8_t d[4] = {};
    exchange(Command::FPRD, slaves_[i].station, reg::DcSystemTimeDifference, d, 4);
    worst = std::max<std::int64_t>(worst, get32(d) & 0x7FFFFFFF);
  }
  return worst;
}

}  // namespace sinew::fieldbus
