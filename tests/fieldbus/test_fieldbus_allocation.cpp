// SPDX-License-Identifier: BSD-3-Clause
// No allocation in a bus cycle: the master's cycle (healthy, and while detecting and recovering
// from faults) and the simulated slaves run under a counting global operator new.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "sinew/fieldbus/master.hpp"
#include "sinew/fieldbus/sim_bus.hpp"

using namespace sinew::fieldbus;
using namespace sinew;

TEST(FieldbusAllocation, CycleDoesNotAllocate) {
  SimBus bus(6);
  SimTransport tr(bus, true);
  Master m(tr);
  m.bring_up();
  BusEvent e;
  int events = 0;
  sinew::test::Counter c;
  for (int k = 0; k < 1500; ++k) {
    if (k == 100) bus.faults.drop_frames = 1;
    if (k == 400) bus.faults.corrupt_wkc = 1;
    if (k == 700) bus.faults.safe_op_slave = 3;
    if (k == 1000) bus.faults.drive_fault_slave = 2;
    for (int i = 0; i < m.slave_count(); ++i) m.set_target_position(i, k * 10);
    tr.sleep(rt::kMilli);
    m.cycle();
    while (m.events().try_pop(e)) ++events;
  }
  EXPECT_EQ(c.count(), 0);
  EXPECT_GT(events, 8);
  EXPECT_TRUE(m.healthy());
  EXPECT_EQ(m.counters().recoveries, 4);
}
