// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A soft EtherCAT slave: the ESC's address space (registers and process RAM), datagram handling
// with working counters (ETG.1000.4 section 5.4: read +1, write +1, read-write +3 / LRW read +1,
// write +2), the AL state machine (ETG.1000.6 section 6.4), SII EEPROM access, a CoE mailbox
// (SM0 / SM1), process data through FMMUs and SM2 / SM3, a sync manager watchdog, and a
// distributed clock (local clock with drift, offset, delay, drift control, SYNC0). The
// application is a SimDrive.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "sinew/fieldbus/frame.hpp"
#include "sinew/fieldbus/registers.hpp"
#include "sinew/fieldbus/sii.hpp"
#include "sinew/fieldbus/sim_drive.hpp"
#include "sinew/rt/clock.hpp"

namespace sinew::fieldbus {

struct SoftSlaveConfig {
  Identity identity{0x00000AB5, 0x00000402, 1, 0};
  std::string name = "sinew simulated CiA 402 drive";  ///< in the SII Strings category
  MailboxConfig mailbox;
  double clock_drift_ppm = 0;  ///< the local clock runs this much fast
  rt::Nanos clock_start = 0;   ///< local time at host time 0
  rt::Nanos sm_watchdog_ns = 100 * rt::kMilli;
  MotorParams motor;
};

class SoftSlave {
 public:
  explicit SoftSlave(const SoftSlaveConfig& cfg = {});

  /// Handles one datagram passing through (t_in: when it reaches this slave on the way out,
  /// t_back: when it passes again on the way back, host time in ns).
  void process(Datagram& d, rt::Nanos t_in, rt::Nanos t_back, bool last_in_line) noexcept;
  /// Runs the application and timers up to host time t (SYNC0 events, SM watchdog).
  void advance(rt::Nanos t) noexcept;

  AlState state() const noexcept { return state_; }
  std::uint16_t al_status_code() const noexcept { return al_code_; }
  /// Fault injection: drop to `s` with the error indicator and `code`.
  void force_state(AlState s, std::uint16_t code) noexcept;
  SimDrive& drive() noexcept { return drive_; }
  const SimDrive& drive() const noexcept { return drive_; }
  rt::Nanos system_time(rt::Nanos t) const noexcept;
  std::int64_t sync0_events() const noexcept { return sync0_events_; }
  std::uint16_t station_address() const noexcept { return get16(&mem_[reg::StationAddress]); }

 private:
  void read_mem(std::uint16_t ado, std::uint8_t* dst, std::uint16_t n, bool merge, rt::Nanos t) noexcept;
  void write_mem(std::uint16_t ado, const std::uint8_t* src, std::uint16_t n, rt::Nanos t_in, rt::Nanos t_back,
                 bool last) noexcept;
  bool logical(Datagram& d, rt::Nanos t) noexcept;  // returns whether anything was written
  void al_request(std::uint8_t control) noexcept;
  void mailbox_request(rt::Nanos t) noexcept;
  bool check_process_data_config(std::uint16_t& code) const noexcept;
  void pack_inputs() noexcept;
  void unpack_outputs() noexcept;
  rt::Nanos local_time(rt::Nanos t) const noexcept;
  void set_al_status() noexcept;

  SoftSlaveConfig cfg_;
  std::vector<std::uint8_t> mem_;
  std::vector<std::uint16_t> sii_;
  SimDrive drive_;
  AlState state_ = AlState::Init;
  bool al_error_ = false;
  std::uint16_t al_code_ = 0;
  std::uint8_t mbx_counter_ = 0;
  // distributed clock
  rt::Nanos dc_adjust_ = 0, dc_update_t_ = 0, dc_last_sync_ = 0;
  double dc_rate_ = 0;
  rt::Nanos next_sync0_ = 0;
  std::int64_t sync0_events_ = 0;
  rt::Nanos last_t_ = 0, last_outputs_t_ = 0;
  bool outputs_fresh_ = false;
  // PDO layout resolved at SAFE-OP
  struct Mapped {
    OdEntry* entry;
    std::uint8_t bytes;
  };
  std::array<Mapped, 8> rx_{}, tx_{};
  int nrx_ = 0, ntx_ = 0;
  std::uint16_t rx_bytes_ = 0, tx_bytes_ = 0;
};

}  // namespace sinew::fieldbus
