// SPDX-License-Identifier: BSD-3-Clause
// No allocation on a control path: every tick of the control layer under the counting
// operator new of tests/common.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/control/cascade.hpp"
#include "sinew/control/joint_plant.hpp"
#include "sinew/control/pid.hpp"
#include "sinew/control/trajectory.hpp"
#include "sinew/control/tuning.hpp"

using namespace sinew::control;
using sinew::test::Counter;

TEST(ControlAllocation, CounterSeesAllocations) {
  Counter c;  // planning a multi-axis move returns a vector: the counter sees it
  const std::vector<Profile> ps = synchronize({0.0, 1.0}, {1.0, 0.0}, {1.0, 1.0}, {1.0, 1.0});
  EXPECT_GT(c.count(), 0);
  EXPECT_EQ(ps.size(), 2u);
}

TEST(ControlAllocation, TicksAreAllocationFree) {
  PidGains g;
  g.Kp = 900, g.Ki = 100, g.Kd = 50, g.Tf = 1e-3, g.u_min = -100, g.u_max = 100, g.rate_max = 1e5;
  Pid pos(g, 1e-3), inc(g, 1e-3, PidForm::Incremental);
  JointPlant plant{JointParams{}};
  const Profile trap = Profile::trapezoid(0, 1, 3, 50), sc = Profile::scurve(0, 1, 3, 50, 2000);
  const Polynomial quint = Polynomial::quintic(0, 0, 0, 1, 0, 0, 1.0);
  RelayTuner relay(1.0, 0.01, 1e-3);
  double sink = 0.0;
  Counter c;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 1e-3;
    const TrajectoryPoint r = sc.sample(t);
    sink += trap.sample(t).q + quint.sample(t).a;
    const double u = pos.tick(r.q, plant.q(), r.v, plant.v(), 0.0) + inc.tick(r.q, plant.q());
    plant.step(u, 1e-3);
    plant.step_current(1.0, 1e-4);
    sink += relay.tick(0.0, plant.q());
  }
  // the cascade's current-loop tick (with its velocity and position ticks), the motor, the inverter
  Cascade ctl{CascadeConfig{}};
  Pmsm motor{PmsmParams{}};
  for (int k = 0; k < 2000; ++k) {
    const double th = 400.0 * plant.q();
    const Abc i = inverse_clarke(inverse_park(motor.current(), th));
    const Svpwm p = ctl.tick(sc.sample(k * 5e-5), {quantize(i.a, 0.01), quantize(i.b, 0.01), quantize(i.c, 0.01)},
                             encoder_angle(100.0 * plant.q(), 4096));
    motor.step(park(clarke(inverter_voltages(p.duty, 60.0)), th), 100.0 * plant.v(), 5e-5);
    plant.step(100.0 * motor.torque(), 5e-5);
  }
  ctl.reset(), motor.reset();
  pos.reset(), inc.reset(1.0), relay.reset(), plant.reset();
  EXPECT_EQ(c.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}
