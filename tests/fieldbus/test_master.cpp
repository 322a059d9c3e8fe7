// SPDX-License-Identifier: BSD-3-Clause
// Master against the in-process simulated bus on a manual clock: bring-up, SDO, AL errors, PDO
// exchange and working counters, distributed clocks, and each fault with its reaction and recovery.
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/fieldbus/master.hpp"
#include "sinew/fieldbus/sim_bus.hpp"

using namespace sinew::fieldbus;
using namespace sinew;

namespace {
struct Rig {
  explicit Rig(int n, MasterConfig cfg = {}) : bus(n), tr(bus, true), m(tr, cfg) {}
  SimBus bus;
  SimTransport tr;
  Master m;
  CycleResult step() {
    tr.sleep(rt::kMilli);
    return m.cycle();
  }
  std::vector<BusEvent> drain() {
    std::vector<BusEvent> v;
    BusEvent e;
    while (m.events().try_pop(e)) v.push_back(e);
    return v;
  }
  bool has(const std::vector<BusEvent>& v, EventKind k, int slave = -2) {
    for (const auto& e : v)
      if (e.kind == k && (slave == -2 || e.slave == slave)) return true;
    return false;
  }
  // runs until healthy with every drive enabled; returns the cycles it took
  int recover(int limit = 300) {
    for (int k = 1; k <= limit; ++k) {
      step();
      if (m.healthy() && m.all_enabled() && m.cycle().status == CycleStatus::Ok) return k;
    }
    return -1;
  }
};
}  // namespace

TEST(Master, ScansAndReadsIdentity) {
  Rig r(3);
  EXPECT_EQ(r.m.scan(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.m.slaves()[static_cast<std::size_t>(i)].station, 0x1001 + i);
    EXPECT_EQ(r.bus.slaves[static_cast<std::size_t>(i)].station_address(), 0x1001 + i);
    EXPECT_EQ(r.m.slaves()[static_cast<std::size_t>(i)].identity.serial, 1000u + static_cast<unsigned>(i));
    EXPECT_EQ(r.m.slaves()[static_cast<std::size_t>(i)].identity.vendor, 0xAB5u);
    EXPECT_EQ(r.m.slaves()[static_cast<std::size_t>(i)].mailbox.rx_offset, 0x1000);
    EXPECT_EQ(r.m.slaves()[static_cast<std::size_t>(i)].name, "sinew simulated CiA 402 drive");
  }
  EXPECT_EQ(r.m.read_state(1), AlState::Init);
}

TEST(Sii, CategoriesNameTheDevice) {
  const auto w = make_sii({1, 2, 3, 4}, {}, "axis");
  EXPECT_EQ(w[sii::VendorId], 1);
  EXPECT_EQ(w[sii::Serial], 4);
  EXPECT_EQ(w[sii::MailboxProtocol], sii::ProtocolCoE);
  const std::span<const std::uint16_t> cat(w.data() + sii::CategoriesStart, w.size() - sii::CategoriesStart);
  EXPECT_EQ(cat[0], sii::CategoryStrings);
  // Strings: count 2, "sinew" (5), "axis" (4): 1 + 6 + 5 = 12 bytes, 6 words
  EXPECT_EQ(cat[1], 6);
  EXPECT_EQ(cat[2], 0x0502);  // count 2, then the first length 5
  EXPECT_EQ(sii_device_name(cat), "axis");
  EXPECT_EQ(w.back(), sii::CategoryEnd);
  const std::uint16_t none[] = {sii::CategoryEnd};
  EXPECT_EQ(sii_device_name(none), "");
}

TEST(Master, AlStateMachineRejectsSkippedStatesWithACode) {
  Rig r(2);
  r.m.scan();
  std::uint16_t code = 0;
  EXPECT_THROW(r.m.request_state(0, AlState::SafeOp), FieldbusError);  // INIT -> SAFE-OP is not allowed
  r.m.read_state(0, &code);
  EXPECT_EQ(code, al_code::InvalidStateChange);
  // PRE-OP without mailbox sync managers: invalid mailbox configuration
  try {
    r.m.request_state(1, AlState::PreOp);
    FAIL();
  } catch (const FieldbusError& e) {
    EXPECT_NE(std::string(e.what()).find("invalid mailbox configuration"), std::string::npos) << e.what();
  }
}

TEST(Master, SdoUploadDownloadAndAbort) {
  Rig r(2);
  r.m.scan();
  r.m.configure();
  EXPECT_EQ(r.m.sdo_read(0, 0x1000, 0), 0x00020192u);  // CiA 402 device type
  EXPECT_EQ(r.m.sdo_read(1, 0x1A00, 0), 5u);            // the mapping the master wrote
  EXPECT_EQ(r.m.sdo_read(1, 0x1600, 3), pdo_entry(0x607A, 0, 32));
  r.m.sdo_write(1, 0x60FF, 0, 1234, 4);
  EXPECT_EQ(r.m.sdo_read(1, 0x60FF, 0), 1234u);
  try {
    r.m.sdo_read(0, 0x2345, 0);
    FAIL();
  } catch (const FieldbusError& e) {
    EXPECT_NE(std::string(e.what()).find("0x06020000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.m.sdo_write(0, 0x6041, 0, 1, 2), FieldbusError);  // read-only
  EXPECT_EQ(r.m.sdo_read_bytes(1, 0x1008, 0), "sinew simulated CiA 402 drive");  // normal (not expedited) upload
  EXPECT_EQ(r.m.sdo_read_bytes(1, 0x6041, 0).size(), 2u);
  EXPECT_THROW(r.m.sdo_write_bytes(1, 0x1008, 0, "renamed"), FieldbusError);  // read-only string
  EXPECT_THROW(r.m.sdo_write_bytes(1, 0x1008, 0, std::string(200, 'x')), FieldbusError);  // needs segments
  EXPECT_THROW(r.m.sdo_write(0, 0x1600, 1, pdo_entry(0x6040, 0, 16), 4), FieldbusError);  // mapping only in PRE-OP
}

TEST(Master, BringsDrivesToOpAndTracksCsp) {
  Rig r(4);
  r.m.bring_up();
  EXPECT_EQ(r.m.bus_state(), AlState::Op);
  EXPECT_TRUE(r.m.all_enabled());
  EXPECT_EQ(r.m.expected_wkc(), 12);  // 4 x (write 2 + read 1)
  EXPECT_EQ(r.m.process_image_bytes(), 4u * 26);
  for (const auto& s : r.bus.slaves) EXPECT_EQ(s.state(), AlState::Op);
  const double cpr = MotorParams{}.counts_per_rad;
  std::vector<std::int32_t> p0;
  for (int i = 0; i < 4; ++i) p0.push_back(r.m.position(i));
  for (int k = 0; k < 1000; ++k) {
    for (int i = 0; i < 4; ++i)
      r.m.set_target_position(i, p0[static_cast<std::size_t>(i)] + static_cast<std::int32_t>(cpr * 0.25 * (1 - std::cos(2 * M_PI * k * 1e-3))));  // from rest
    ASSERT_EQ(r.step().status, CycleStatus::Ok) << k;
  }
  for (int i = 0; i < 4; ++i) EXPECT_LT(r.bus.slaves[static_cast<std::size_t>(i)].drive().max_tracking_error(), 0.05);
  EXPECT_EQ(r.m.counters().wkc_errors, 0);
  EXPECT_EQ(r.m.counters().lost_frames, 0);
  EXPECT_TRUE(r.drain().empty());
}

TEST(Master, DistributedClocksConvergeAndSync0IsShared) {
  Rig r(5);
  r.m.bring_up();
  for (int k = 0; k < 2000; ++k) r.step();
  EXPECT_LT(r.m.dc_max_difference(), 100);  // ns, with clocks drifting by -40..+40 ppm
  EXPECT_GT(r.m.slaves().back().dc_delay_ns, 0);
  EXPECT_EQ(r.m.slaves()[4].dc_delay_ns, 4 * r.bus.hop_ns);  // measured hop delays
  const rt::Nanos t = r.tr.now();
  rt::Nanos lo = INT64_MAX, hi = INT64_MIN;
  for (std::size_t i = 0; i < 5; ++i) {
    const rt::Nanos st = r.bus.slaves[i].system_time(t + static_cast<rt::Nanos>(i) * r.bus.hop_ns) - static_cast<rt::Nanos>(i) * r.bus.hop_ns;
    lo = std::min(lo, st), hi = std::max(hi, st);
  }
  EXPECT_LT(hi - lo, 200);
  const auto ev = r.bus.slaves[0].sync0_events();
  EXPECT_GT(ev, 1500);
  for (const auto& s : r.bus.slaves) EXPECT_NEAR(static_cast<double>(s.sync0_events()), static_cast<double>(ev), 1.0);
}

TEST(MasterFaults, LostFrame) {
  Rig r(3);
  r.m.bring_up();
  r.bus.faults.drop_frames = 1;
  EXPECT_EQ(r.step().status, CycleStatus::LostFrame);  // detected in the cycle it happens
  EXPECT_FALSE(r.m.healthy());
  auto ev = r.drain();
  EXPECT_TRUE(r.has(ev, EventKind::LostFrame));
  EXPECT_TRUE(r.has(ev, EventKind::QuickStop));
  r.step();
  r.step();  // the drive acts on its next SYNC0 and reports it in the following frame
  EXPECT_NE(r.m.drive_state(0), cia402::State::OperationEnabled);  // quick stop (done at once: it stood still)
  EXPECT_GT(r.recover(), 0);
  EXPECT_TRUE(r.has(r.drain(), EventKind::Recovered));
  EXPECT_EQ(r.m.counters().lost_frames, 1);
}

TEST(MasterFaults, WrongWorkingCounter) {
  Rig r(3);
  r.m.bring_up();
  r.bus.faults.corrupt_wkc = 1;
  EXPECT_EQ(r.step().status, CycleStatus::WkcError);
  auto ev = r.drain();
  ASSERT_TRUE(r.has(ev, EventKind::WkcError));
  EXPECT_EQ(ev[0].code, 8u);
  EXPECT_EQ(ev[0].detail, 9u);
  EXPECT_GT(r.recover(), 0);
  EXPECT_EQ(r.m.counters().wkc_errors, 1);
}

TEST(MasterFaults, SlaveDropsToSafeOp) {
  Rig r(4);
  r.m.bring_up();
  r.bus.faults.safe_op_slave = 2;
  const auto st = r.step().status;
  EXPECT_TRUE(st == CycleStatus::WkcError || st == CycleStatus::SlaveNotOp) << to_string(st);
  r.step();  // diagnosis frame names the slave
  auto ev = r.drain();
  ASSERT_TRUE(r.has(ev, EventKind::SlaveState, 2));
  for (const auto& e : ev)
    if (e.kind == EventKind::SlaveState) {
      EXPECT_EQ(e.code, al_code::SmWatchdog);
      EXPECT_EQ(e.detail & 0x0F, static_cast<std::uint32_t>(AlState::SafeOp));
    }
  r.step();
  EXPECT_NE(r.m.drive_state(0), cia402::State::OperationEnabled);  // the others stop
  EXPECT_EQ(r.m.drive_state(2), cia402::State::SwitchOnDisabled);  // torque off outside OP
  EXPECT_GT(r.recover(), 0);
  EXPECT_EQ(r.bus.slaves[2].state(), AlState::Op);
  EXPECT_EQ(r.bus.slaves[2].al_status_code(), 0);
}

TEST(MasterFaults, DriveFault) {
  Rig r(3);
  r.m.bring_up();
  r.bus.faults.drive_fault_slave = 1;
  CycleStatus st = CycleStatus::Ok;
  for (int k = 0; k < 3 && st == CycleStatus::Ok; ++k) st = r.step().status;  // the drive reacts on its next SYNC0
  EXPECT_EQ(st, CycleStatus::DriveFault);
  auto ev = r.drain();
  EXPECT_TRUE(r.has(ev, EventKind::DriveFault, 1));
  EXPECT_GT(r.recover(), 0);
  EXPECT_EQ(r.bus.slaves[1].drive().state(), cia402::State::OperationEnabled);
}

TEST(MasterFaults, CablePulled) {
  Rig r(3);
  r.m.bring_up();
  r.bus.faults.link_down = true;
  for (int k = 0; k < 200; ++k) EXPECT_EQ(r.step().status, CycleStatus::LostFrame);
  EXPECT_EQ(r.m.counters().lost_frames, 200);
  r.bus.faults.link_down = false;
  const int k = r.recover();
  EXPECT_GT(k, 0);
  auto ev = r.drain();
  EXPECT_TRUE(r.has(ev, EventKind::LostFrame));
  EXPECT_TRUE(r.has(ev, EventKind::SlaveState));  // the slaves' sync manager watchdogs had tripped
  EXPECT_TRUE(r.has(ev, EventKind::Recovered));
  for (const auto& s : r.bus.slaves) EXPECT_EQ(s.state(), AlState::Op);
}

TEST(MasterFaults, LargeBusDiagnosesInAMovingWindow) {
  Rig r(50);  // 1300 bytes of process data: the diagnosis datagrams of all 50 do not fit one frame
  r.m.bring_up();
  EXPECT_EQ(r.m.expected_wkc(), 150);
  r.bus.faults.safe_op_slave = 47;
  for (int k = 0; k < 20; ++k) r.step();  // 4 slaves per diagnosis frame: every slave within 13 cycles
  auto ev = r.drain();
  EXPECT_TRUE(r.has(ev, EventKind::SlaveState, 47));
  EXPECT_GT(r.recover(), 0);
  EXPECT_EQ(r.bus.slaves[47].state(), AlState::Op);
  Rig big(60);  // 1560 bytes: more than one Ethernet frame
  big.m.scan();
  EXPECT_THROW(big.m.configure(), FieldbusError);
}
