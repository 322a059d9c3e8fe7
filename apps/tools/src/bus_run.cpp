// SPDX-License-Identifier: BSD-3-Clause
// The `sinew bus` scenario: bring-up in the calling thread, then an rt::Loop thread that runs the
// master cycle and the CSP sine; the calling thread drains events and injects faults meanwhile.
#include "tools/bus_run.hpp"

#include <time.h>

#include <cmath>
#include <memory>
#include <thread>

#include "sinew/fieldbus/master.hpp"
#include "sinew/fieldbus/raw_socket.hpp"
#include "sinew/rt/loop.hpp"
#include "sinew/rt/setup.hpp"

namespace sinew::fieldbus {

namespace {
rt::Nanos thread_cpu_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return rt::Nanos(ts.tv_sec) * rt::kSecond + ts.tv_nsec;
}
}  // namespace

BusRunResult run_bus(const BusRunOptions& o) {
  // before the bus is scanned (seconds for a thousand slaves): its process data must fit one frame
  const int most = max_drives_per_frame(DriveMapping{});
  if (o.drives < 1 || o.drives > most)
    throw ArgumentError("bus --drives must be between 1 and " + std::to_string(most) +
                        " (the process data of one cyclic Ethernet frame), not " + std::to_string(o.drives));
  // before the loop divides by the period, and so that a run always ends
  if (o.period_ns < 50 * rt::kMicro || o.period_ns > rt::kSecond)
    throw ArgumentError("bus --period must be between 50 us and 1 s, not " + rt::format_duration(o.period_ns));
  if (o.duration_ns < o.period_ns || o.duration_ns > 24 * 3600 * rt::kSecond)
    throw ArgumentError("bus --duration must be between one period (" + rt::format_duration(o.period_ns) + ") and 24 h, not " +
                        rt::format_duration(o.duration_ns));
  BusRunResult res;
  std::string why;
  const bool veth = o.transport == "veth" || (o.transport == "auto" && veth_available(why));
  if (o.transport != "veth" && o.transport != "sim" && o.transport != "auto")
    throw ArgumentError("transport must be veth, sim or auto, not '" + o.transport + "'");
  if (o.transport == "veth" && !veth_available(why)) throw FieldbusError("veth bus: " + why);
  int master_cpu = o.master_cpu, slave_cpu = o.slave_cpu;
  if (master_cpu < 0 && slave_cpu < 0 && std::thread::hardware_concurrency() >= 2) {
    // master and simulated slaves share the last CPU: each hands the frame to the other by a
    // local wake-up, no inter-processor interrupt (on a VM those cost tens of us each way)
    master_cpu = slave_cpu = static_cast<int>(std::thread::hardware_concurrency()) - 1;
  }
  SimBus bus(o.drives);
  std::unique_ptr<VethPair> pair;
  std::unique_ptr<SlaveServer> server;
  std::unique_ptr<Transport> tr;
  if (veth) {
    pair = std::make_unique<VethPair>();
    server = std::make_unique<SlaveServer>(bus, pair->slave_if(), pair->netns(), std::max(0, o.priority - 1), slave_cpu,
                                           o.busy_poll);
    auto sock = std::make_unique<RawSocketTransport>(pair->master_if());
    sock->set_busy_poll(o.busy_poll);
    tr = std::move(sock);
    res.transport = "veth (AF_PACKET, " + pair->master_if() + " <-> " + pair->slave_if() + " in netns " + pair->netns() + ")";
  } else {
    tr = std::make_unique<SimTransport>(bus);
    res.transport = "in-process";
    res.note = why.empty() ? "" : "veth not used: " + why;
  }
  MasterConfig cfg;
  cfg.period_ns = o.period_ns;
  Master m(*tr, cfg);
  m.bring_up();
  res.log = m.log();
  res.process_image_bytes = m.process_image_bytes();
  res.frame_bytes = m.frame_bytes();
  for (auto& s : bus.slaves) s.drive().reset_tracking();

  const int n = m.slave_count();
  std::vector<std::int32_t> p0(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p0[static_cast<std::size_t>(i)] = m.position(i);
  const double cpr = MotorParams{}.counts_per_rad;
  rt::Histogram rtt(20000, 1000), cpu(20000, 1000);
  rt::Loop loop({.period_ns = o.period_ns, .cycles = o.duration_ns / o.period_ns, .watchdog_misses = 0});
  std::atomic<bool> done{false};
  std::thread rt_thread([&] {
    rt::RtSetup setup({.priority = o.priority, .cpu = master_cpu, .lock_memory = true, .dma_latency = true});
    res.warnings = setup.warnings();
    loop.run([&](rt::Cycle& c) noexcept {
      const double t = static_cast<double>(c.index) * static_cast<double>(o.period_ns) * 1e-9;
      const double s = o.amplitude_rad * (1 - std::cos(2 * M_PI * o.frequency_hz * t));  // a sine that starts at rest
      for (int i = 0; i < n; ++i) m.set_target_position(i, p0[static_cast<std::size_t>(i)] + static_cast<std::int32_t>(std::lround(s * cpr)));
      const rt::Nanos c0 = thread_cpu_ns();
      const CycleResult r = m.cycle();
      cpu.record(thread_cpu_ns() - c0);
      if (r.status != CycleStatus::LostFrame) rtt.record(r.rtt_ns);
      return true;
    });
    done = true;
  });
  auto drain = [&] {
    BusEvent e;
    while (m.events().try_pop(e)) res.log.push_back(describe(e));
  };
  const rt::Nanos t0 = rt::now_ns();
  int next_fault = 0;
  while (!done) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    drain();
    if (!o.faults || next_fault > 5) continue;
    const double f = static_cast<double>(rt::now_ns() - t0) / static_cast<double>(o.duration_ns);
    if (f < 0.15 + 0.14 * next_fault) continue;
    switch (next_fault++) {
      case 0: bus.faults.drop_frames = 1; break;
      case 1: bus.faults.corrupt_wkc = 1; break;
      case 2: bus.faults.safe_op_slave = n / 2; break;
      case 3: bus.faults.drive_fault_slave = n - 1; break;
      case 4: if (pair) pair->set_link(false); else bus.faults.link_down = true; break;
      case 5: if (pair) pair->set_link(true); else bus.faults.link_down = false; break;
    }
  }
  rt_thread.join();
  drain();
  const MasterCounters& k = m.counters();
  res.cycles = k.cycles;
  res.wkc_errors = k.wkc_errors;
  res.lost_frames = k.lost_frames;
  res.faults = k.faults;
  res.recoveries = k.recoveries;
  res.overruns = loop.stats().overruns;
  res.rtt_us = rtt.percentiles();
  res.cpu_us = cpu.percentiles();
  res.latency_us = loop.stats().latency.percentiles();
  res.state = to_string(m.bus_state());
  res.healthy = m.healthy() && m.all_enabled();
  try {
    res.dc_max_difference_ns = m.dc_max_difference();
  } catch (const FieldbusError&) {
  }
  for (const auto& s : bus.slaves) res.tracking_error_rad.push_back(s.drive().max_tracking_error());
  return res;
}

}  // namespace sinew::fieldbus
