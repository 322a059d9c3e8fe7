// SPDX-License-Identifier: BSD-3-Clause
// The simulated line and the in-process transport.
#include "sinew/fieldbus/sim_bus.hpp"

#include "sinew/fieldbus/transport.hpp"

namespace sinew::fieldbus {

SimBus::SimBus(int drives, double drift_step_ppm, rt::Nanos hop) : hop_ns(hop) {
  slaves.reserve(static_cast<std::size_t>(drives));
  for (int i = 0; i < drives; ++i) {
    SoftSlaveConfig c;
    c.identity.serial = static_cast<std::uint32_t>(1000 + i);
    c.clock_drift_ppm = (i % 5 - 2) * drift_step_ppm;
    c.clock_start = i * 1100 * rt::kMicro;
    slaves.emplace_back(c);
  }
}

bool SimBus::process(std::span<std::uint8_t> frame, rt::Nanos t) noexcept {
  ++frames;
  if (int s = faults.safe_op_slave.exchange(-1); s >= 0 && s < static_cast<int>(slaves.size()))
    slaves[static_cast<std::size_t>(s)].force_state(AlState::SafeOp, al_code::SmWatchdog);
  if (int s = faults.drive_fault_slave.exchange(-1); s >= 0 && s < static_cast<int>(slaves.size()))
    slaves[static_cast<std::size_t>(s)].drive().inject_fault();
  if (faults.link_down.load()) return false;
  if (faults.drop_frames.load() > 0) {
    faults.drop_frames.fetch_sub(1);
    return false;
  }
  std::array<Datagram, 128> dgs;
  const int n = parse_frame(frame, dgs);
  if (n < 0) return false;
  const auto count = static_cast<rt::Nanos>(slaves.size());
  for (rt::Nanos i = 0; i < count; ++i) {
    const rt::Nanos t_in = t + i * hop_ns, t_back = t + (2 * count - 2 - i) * hop_ns;
    for (int k = 0; k < n; ++k) slaves[static_cast<std::size_t>(i)].process(dgs[static_cast<std::size_t>(k)], t_in, t_back, i == count - 1);
  }
  if (faults.corrupt_wkc.load() > 0) {
    faults.corrupt_wkc.fetch_sub(1);
    for (int k = 0; k < n; ++k)
      if (is_logical(dgs[static_cast<std::size_t>(k)].cmd)) {
        dgs[static_cast<std::size_t>(k)].set_wkc(static_cast<std::uint16_t>(dgs[static_cast<std::size_t>(k)].wkc - 1));
        break;
      }
  }
  return true;
}

void SimBus::advance(rt::Nanos t) noexcept {
  for (auto& s : slaves) s.advance(t);
}

bool SimTransport::send(std::span<const std::uint8_t> frame) noexcept {
  if (frame.size() > pending_.size()) return false;
  time_ += per_frame_;
  std::memcpy(pending_.data(), frame.data(), frame.size());
  len_ = bus_.process({pending_.data(), frame.size()}, now()) ? frame.size() : 0;
  return true;
}

int SimTransport::receive(std::span<std::uint8_t> buf, rt::Nanos) noexcept {
  if (len_ == 0 || buf.size() < len_) return 0;
  std::memcpy(buf.data(), pending_.data(), len_);
  const int n = static_cast<int>(len_);
  len_ = 0;
  return n;
}

void SimTransport::sleep(rt::Nanos dt) noexcept {
  if (manual_) {
    time_ += dt;
    bus_.advance(time_);
  } else {
    rt::sleep_until(rt::now_ns() + dt);
  }
}

}  // namespace sinew::fieldbus
