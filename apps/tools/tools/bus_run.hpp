// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `sinew bus`: a simulated bus of N CiA 402 drives brought to OP and driven with a CSP sine on
// every axis from a real-time loop, over a veth pair (root) or in process; optionally with every
// fault injected once. Reports round trip and master CPU time per cycle, working-counter errors,
// transitions and each drive's tracking error.
#include <string>
#include <vector>

#include "sinew/rt/histogram.hpp"

namespace sinew::fieldbus {

struct BusRunOptions {
  int drives = 20;
  rt::Nanos period_ns = rt::kMilli;
  rt::Nanos duration_ns = 10 * rt::kSecond;
  int priority = 90;          ///< master loop; the slave side runs at priority - 1
  int master_cpu = -1, slave_cpu = -1;  ///< both -1 on a machine with 2+ CPUs: both on the last CPU
  std::string transport = "auto";  ///< "veth", "sim" (in process) or "auto" (veth when root)
  bool busy_poll = false;     ///< the slave side spins on its socket instead of sleeping in ppoll
  double amplitude_rad = 0.5, frequency_hz = 0.5;
  bool faults = false;        ///< inject a lost frame, a wrong WKC, SAFE-OP, a drive fault, a pulled cable
};

struct BusRunResult {
  std::string transport, note;
  std::string state;  ///< AL state of the bus at the end ("OP")
  bool healthy = false;
  std::int64_t cycles = 0, wkc_errors = 0, lost_frames = 0, faults = 0, recoveries = 0, overruns = 0;
  rt::Percentiles rtt_us, cpu_us, latency_us;
  std::size_t process_image_bytes = 0, frame_bytes = 0;
  std::int64_t dc_max_difference_ns = -1;
  std::vector<double> tracking_error_rad;  ///< max |target - actual| per drive while enabled
  std::vector<std::string> log;            ///< bring-up transitions, then the events of the run
  std::vector<std::string> warnings;       ///< RT settings the OS refused
};

/// Throws FieldbusError when the bus cannot be brought up.
BusRunResult run_bus(const BusRunOptions& opt);

}  // namespace sinew::fieldbus
