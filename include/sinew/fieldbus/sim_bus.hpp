// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A line of soft slaves: a frame passes slave 0, 1, ..., N-1 on the way out and comes back
// through them (each hop `hop_ns` later), as on a real EtherCAT line. Faults are requested
// through atomics, so a test thread may inject them while another thread runs the bus.
#include <atomic>
#include <span>
#include <vector>

#include "sinew/fieldbus/soft_slave.hpp"

namespace sinew::fieldbus {

struct BusFaults {
  std::atomic<int> drop_frames{0};  ///< lose the next n frames
  std::atomic<int> corrupt_wkc{0};  ///< the next n frames come back with a logical WKC one short
  std::atomic<bool> link_down{false};  ///< cable pulled: every frame is lost
  std::atomic<int> safe_op_slave{-1};  ///< this slave drops to SAFE-OP (sync manager watchdog code)
  std::atomic<int> drive_fault_slave{-1};  ///< this slave's drive faults
};

class SimBus {
 public:
  /// N drives; slave i's clock drifts by (i % 5 - 2) * drift_step_ppm and starts at i * 1.1 ms.
  explicit SimBus(int drives, double drift_step_ppm = 20, rt::Nanos hop_ns = 300);

  /// Runs a frame through the line at host time t; false when the frame is lost.
  bool process(std::span<std::uint8_t> frame, rt::Nanos t) noexcept;
  /// Timers of every slave up to t (called when no frame comes).
  void advance(rt::Nanos t) noexcept;

  std::vector<SoftSlave> slaves;
  BusFaults faults;
  rt::Nanos hop_ns;
  std::int64_t frames = 0;
};

}  // namespace sinew::fieldbus
