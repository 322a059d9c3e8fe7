// SPDX-License-Identifier: BSD-3-Clause
// The master and the simulated slaves over real Linux Ethernet: a veth pair whose slave end is in
// a network namespace this test creates, AF_PACKET raw sockets on both ends. Skips without root.
#include <gtest/gtest.h>

#include "sinew/fieldbus/master.hpp"
#include "sinew/fieldbus/raw_socket.hpp"

using namespace sinew::fieldbus;
using namespace sinew;

namespace {
bool skip_without_veth() {
  std::string why;
  if (veth_available(why)) return false;
  std::cout << "[  SKIPPED ] veth bus: " << why << "\n";
  return true;
}
}  // namespace

TEST(Veth, BringUpRunAndCablePull) {
  if (skip_without_veth()) GTEST_SKIP() << "needs root, network namespaces and iproute2";
  VethPair pair;
  SimBus bus(4);
  SlaveServer server(bus, pair.slave_if(), pair.netns(), 80);  // SCHED_FIFO: a busy CI machine loses fewer frames
  RawSocketTransport tr(pair.master_if());
  MasterConfig cfg;
  cfg.receive_timeout_ns = 900 * rt::kMicro;
  Master m(tr, cfg);
  m.bring_up();
  EXPECT_EQ(m.slave_count(), 4);
  EXPECT_EQ(m.bus_state(), AlState::Op);
  int ok = 0;
  for (int k = 0; k < 300; ++k) {
    tr.sleep(rt::kMilli);
    ok += m.cycle().status == CycleStatus::Ok;
  }
  EXPECT_GE(ok, 150);  // frames lost to late wake-ups on a loaded machine are handled as faults, not asserted on
  EXPECT_EQ(m.counters().wkc_errors, 0);
  EXPECT_GT(server.frames(), 300);

  pair.set_link(false);  // cable pulled
  for (int k = 0; k < 150; ++k) {
    tr.sleep(rt::kMilli);
    EXPECT_NE(m.cycle().status, CycleStatus::Ok);
  }
  EXPECT_FALSE(m.healthy());
  pair.set_link(true);
  bool recovered = false;
  for (int k = 0; k < 3000 && !recovered; ++k) {
    tr.sleep(rt::kMilli);
    m.cycle();
    recovered = m.healthy() && m.all_enabled();
  }
  EXPECT_TRUE(recovered);
  bool lost = false, slave_state = false, back = false;
  BusEvent e;
  while (m.events().try_pop(e)) {
    lost |= e.kind == EventKind::LostFrame || e.kind == EventKind::SendError;
    slave_state |= e.kind == EventKind::SlaveState;
    back |= e.kind == EventKind::Recovered;
  }
  EXPECT_TRUE(lost);
  EXPECT_TRUE(slave_state);  // the slaves' sync manager watchdogs tripped while the link was down
  EXPECT_TRUE(back);
}

TEST(Veth, RawSocketNeedsAnInterface) {
  if (skip_without_veth()) GTEST_SKIP() << "needs root";
  EXPECT_THROW(RawSocketTransport("sinew-no-such-if"), FieldbusError);
}
