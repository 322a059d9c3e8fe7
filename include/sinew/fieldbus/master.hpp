// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// EtherCAT master for CiA 402 drives. Bring-up (throws FieldbusError): bus scan by BRD, station
// addresses by APWR, identity from SII, INIT -> PRE-OP with the mailbox sync managers, PDO
// assignment and mapping over CoE SDO, logical process image with SM2 / SM3 and FMMUs,
// distributed clocks (propagation delays from latched receive times, offsets, drift
// compensation, SYNC0), SAFE-OP, OP, drives enabled. Cycle (noexcept, no allocation): one frame
// with the DC sync (FRMW), the process data (LRW) and the AL states (BRD); the expected working
// counter is checked every cycle; any fault puts every drive into quick stop / torque off, is
// reported as an event, and the master recovers (acknowledges AL errors, requests OP, resets
// drive faults, re-enables) when the fault has cleared.
#include <string>
#include <vector>

#include "sinew/error.hpp"
#include "sinew/fieldbus/cia402.hpp"
#include "sinew/fieldbus/object_dictionary.hpp"
#include "sinew/fieldbus/registers.hpp"
#include "sinew/fieldbus/sii.hpp"
#include "sinew/fieldbus/transport.hpp"
#include "sinew/rt/spsc_ring.hpp"

namespace sinew::fieldbus {

class FieldbusError : public Error {
 public:
  using Error::Error;
};

/// The process data of one drive: RxPDO 0x1600 (outputs) and TxPDO 0x1A00 (inputs).
/// The most drives whose process data (LRW) fits the cyclic frame beside its DC (FRMW) and AL
/// status (BRD) datagrams, leaving the diagnosis frame room for one slave's AL datagrams, for
/// this mapping: a bus is refused before it is scanned if it has more.
struct DriveMapping;
int max_drives_per_frame(const DriveMapping& mapping) noexcept;

struct DriveMapping {
  std::vector<std::uint32_t> rx = {pdo_entry(cia402::obj::Controlword, 0, 16), pdo_entry(cia402::obj::ModesOfOperation, 0, 8),
                                   pdo_entry(cia402::obj::TargetPosition, 0, 32), pdo_entry(cia402::obj::TargetVelocity, 0, 32),
                                   pdo_entry(cia402::obj::TargetTorque, 0, 16)};
  std::vector<std::uint32_t> tx = {pdo_entry(cia402::obj::Statusword, 0, 16), pdo_entry(cia402::obj::ModesDisplay, 0, 8),
                                   pdo_entry(cia402::obj::PositionActual, 0, 32), pdo_entry(cia402::obj::VelocityActual, 0, 32),
                                   pdo_entry(cia402::obj::TorqueActual, 0, 16)};
};

struct MasterConfig {
  rt::Nanos period_ns = rt::kMilli;
  rt::Nanos receive_timeout_ns = 500 * rt::kMicro;  ///< a frame not back by then is lost
  bool distributed_clocks = true;
  cia402::Mode mode = cia402::Mode::CSP;
  DriveMapping mapping;
  int dc_settle_frames = 200;
};

struct SlaveInfo {
  std::uint16_t station = 0;
  Identity identity;
  std::string name;  ///< from the SII General / Strings categories
  MailboxConfig mailbox;
  std::uint16_t out_offset = 0, out_bytes = 0, in_offset = 0, in_bytes = 0;  ///< in the process image
  rt::Nanos dc_delay_ns = 0;
  // byte offsets of the CiA 402 objects inside the slave's outputs / inputs (-1: not mapped)
  int o_cw = -1, o_mode = -1, o_tpos = -1, o_tvel = -1, o_ttrq = -1;
  int i_sw = -1, i_mode = -1, i_pos = -1, i_vel = -1, i_trq = -1;
};

enum class EventKind : std::uint8_t { LostFrame, WkcError, SlaveState, DriveFault, QuickStop, Recovered, SendError };
const char* to_string(EventKind k) noexcept;

struct BusEvent {
  std::int64_t cycle = 0;
  EventKind kind = EventKind::LostFrame;
  int slave = -1;             ///< -1: the bus
  std::uint32_t code = 0;     ///< AL status code, drive error code, or the WKC received
  std::uint32_t detail = 0;   ///< AL status, or the WKC expected
};
std::string describe(const BusEvent& e);

enum class CycleStatus : std::uint8_t { Ok, LostFrame, WkcError, SlaveNotOp, DriveFault, Recovering };
const char* to_string(CycleStatus s) noexcept;

struct CycleResult {
  CycleStatus status = CycleStatus::Ok;
  rt::Nanos rtt_ns = 0;  ///< send to receive
};

struct MasterCounters {
  std::int64_t cycles = 0, lost_frames = 0, wkc_errors = 0, faults = 0, recoveries = 0, send_errors = 0;
};

class Master {
 public:
  explicit Master(Transport& t, MasterConfig cfg = {});

  // ---- bring-up (throws FieldbusError) ----
  int scan();              ///< counts slaves, resets them to INIT, assigns 0x1001.., reads identities
  void configure();        ///< PRE-OP, PDO mapping, process image, DC, SAFE-OP
  void start(int max_cycles = 3000);  ///< OP and every drive in operation enabled
  void bring_up() { scan(), configure(), start(); }

  std::uint32_t sdo_read(int slave, std::uint16_t index, std::uint8_t sub);
  void sdo_write(int slave, std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size);
  /// Strings and other byte objects up to one mailbox (normal transfer).
  std::string sdo_read_bytes(int slave, std::uint16_t index, std::uint8_t sub);
  void sdo_write_bytes(int slave, std::uint16_t index, std::uint8_t sub, const std::string& bytes);
  AlState read_state(int slave, std::uint16_t* code = nullptr);
  void request_state(int slave, AlState s);  ///< and waits for it; throws with the AL status code
  /// Largest |system time difference| (0x092C) over the slaves, ns.
  std::int64_t dc_max_difference();
  rt::Nanos system_time(int slave);

  // ---- cycle (noexcept, no allocation) ----
  CycleResult cycle() noexcept;
  void set_target_position(int i, std::int32_t counts) noexcept { target_pos_[static_cast<std::size_t>(i)] = counts; }
  void set_target_velocity(int i, std::int32_t v) noexcept { target_vel_[static_cast<std::size_t>(i)] = v; }
  void set_target_torque(int i, std::int16_t t) noexcept { target_trq_[static_cast<std::size_t>(i)] = t; }
  std::int32_t position(int i) const noexcept;
  std::int32_t velocity(int i) const noexcept;
  std::int16_t torque(int i) const noexcept;
  std::uint16_t statusword(int i) const noexcept;
  cia402::State drive_state(int i) const noexcept { return cia402::state_from_statusword(statusword(i)); }
  bool healthy() const noexcept { return !faulted_; }
  bool all_enabled() const noexcept;
  AlState bus_state() const noexcept { return bus_state_; }

  int slave_count() const noexcept { return static_cast<int>(slaves_.size()); }
  const std::vector<SlaveInfo>& slaves() const noexcept { return slaves_; }
  std::size_t process_image_bytes() const noexcept { return image_.size(); }
  std::size_t frame_bytes() const noexcept { return cyclic_len_; }
  std::uint16_t expected_wkc() const noexcept { return expected_lrw_; }
  const MasterCounters& counters() const noexcept { return counters_; }
  rt::SpscRing<BusEvent, 1024>& events() noexcept { return events_; }
  /// Bring-up log: one line per state transition and configuration step.
  const std::vector<std::string>& log() const noexcept { return log_; }
  Transport& transport() noexcept { return t_; }

 private:
  // one-datagram exchange (bring-up): returns the WKC, -1 when no answer
  int exchange(Command cmd, std::uint16_t adp, std::uint16_t ado, void* data, std::uint16_t len);
  std::uint32_t sii_read32(int slave, std::uint16_t word);
  // rsp.bytes points into `buf` (the slave's answer)
  void mailbox_exchange(int slave, const struct SdoMessage& req, struct SdoMessage& rsp, std::array<std::uint8_t, 1024>& buf);
  void configure_process_data();
  void configure_dc();
  void build_cyclic_frames();
  void push(EventKind k, int slave, std::uint32_t code, std::uint32_t detail) noexcept;
  void write_outputs(bool diag) noexcept;
  void enter_fault() noexcept;

  Transport& t_;
  MasterConfig cfg_;
  std::vector<SlaveInfo> slaves_;
  std::vector<std::uint8_t> image_;  // outputs then inputs
  std::size_t out_total_ = 0;
  std::uint8_t seq_ = 0;
  std::array<std::uint8_t, kMaxFrame> tx_{}, rx_{};
  // cyclic frame templates: normal and with per-slave AL status / control (diagnosis)
  std::array<std::uint8_t, kMaxFrame> cyc_{}, diag_{};
  std::size_t cyclic_len_ = 0, diag_len_ = 0;
  std::size_t diag_window_ = 0, diag_first_ = 0;  // slaves diagnosed per cycle, and the first of them
  std::uint16_t expected_lrw_ = 0;
  std::vector<std::int32_t> target_pos_, target_vel_;
  std::vector<std::int16_t> target_trq_;
  std::vector<std::uint16_t> cw_;
  std::vector<std::uint8_t> drive_faulted_, slave_bad_, stopped_;
  bool faulted_ = false, recovering_ = false, started_ = false, last_lost_ = false, last_wkc_bad_ = false;
  AlState bus_state_ = AlState::None;
  MasterCounters counters_;
  rt::SpscRing<BusEvent, 1024> events_;
  std::vector<std::string> log_;
};

}  // namespace sinew::fieldbus
