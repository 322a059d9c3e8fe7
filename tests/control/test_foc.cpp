// SPDX-License-Identifier: BSD-3-Clause
// FOC transforms, SVPWM and the bus limit, the PMSM torque constant, sensor quantisation, and the
// multirate cascade on PMSM + geared joint (scenario: tracks the worked example's S-curve within
// I_max, loop separation checked).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/cascade_run.hpp"
#include "sinew/control/foc.hpp"
#include "sinew/control/pmsm.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::control;

TEST(Foc, TransformsRoundTripAndBalancedSet) {
  const double th = 0.7, amp = 3.0;
  const Abc x{amp * std::cos(th), amp * std::cos(th - 2 * std::numbers::pi / 3), amp * std::cos(th + 2 * std::numbers::pi / 3)};
  const AlphaBeta ab = clarke(x);
  EXPECT_NEAR(ab.alpha, amp * std::cos(th), 1e-12);  // amplitude invariant
  EXPECT_NEAR(ab.beta, amp * std::sin(th), 1e-12);
  const Dq dq = park(ab, th);  // a balanced set aligned with theta is pure d
  EXPECT_NEAR(dq.d, amp, 1e-12);
  EXPECT_NEAR(dq.q, 0.0, 1e-12);
  const AlphaBeta back = inverse_park(dq, th);
  EXPECT_NEAR(back.alpha, ab.alpha, 1e-12);
  EXPECT_NEAR(back.beta, ab.beta, 1e-12);
  const Abc y = inverse_clarke(ab);
  EXPECT_NEAR(y.a, x.a, 1e-12);
  EXPECT_NEAR(y.b, x.b, 1e-12);
  EXPECT_NEAR(y.c, x.c, 1e-12);
}

TEST(Foc, SvpwmReproducesTheVectorAndHonoursTheBus) {
  const double vdc = 60.0, r_max = vdc / std::sqrt(3.0);
  for (int k = 0; k < 360; ++k) {
    const double th = k * std::numbers::pi / 180.0;
    for (double r : {0.3 * r_max, 0.999 * r_max, 1.5 * r_max}) {
      const AlphaBeta v{r * std::cos(th), r * std::sin(th)};
      const Svpwm p = svpwm(v, vdc);
      for (double d : {p.duty.a, p.duty.b, p.duty.c}) {
        EXPECT_GE(d, 0.0);
        EXPECT_LE(d, 1.0);
      }
      const AlphaBeta out = clarke(inverter_voltages(p.duty, vdc));
      const double r_out = std::min(r, r_max);
      EXPECT_NEAR(out.alpha, r_out * std::cos(th), 1e-9);
      EXPECT_NEAR(out.beta, r_out * std::sin(th), 1e-9);
      EXPECT_EQ(p.limited, r > r_max);
    }
  }
}

TEST(Foc, PmsmTorqueConstantAndSteadyState) {
  PmsmParams p;
  EXPECT_NEAR(p.K_t(), 0.1, 1e-12);  // 3/2 * 4 * 0.1/6
  Pmsm m(p);
  // at standstill a constant v_q settles at i_q = v_q / R, torque K_t i_q
  for (int k = 0; k < 2000; ++k) m.step({0.0, 1.0}, 0.0, 5e-5);
  EXPECT_NEAR(m.current().q, 2.0, 1e-6);
  EXPECT_NEAR(m.torque(), 0.2, 1e-7);
  // spinning at omega, zero voltage: the back-EMF lambda w_e drives current against the motion
  m.reset();
  for (int k = 0; k < 4000; ++k) m.step({0.0, 0.0}, 100.0, 5e-5);
  EXPECT_LT(m.torque(), 0.0);
  p.R = 0.0;
  EXPECT_THROW(Pmsm{p}, ArgumentError);
}

TEST(Foc, SensorQuantisation) {
  EXPECT_DOUBLE_EQ(quantize(1.234, 0.01), 1.23);
  EXPECT_DOUBLE_EQ(quantize(-0.006, 0.01), -0.01);
  const double step = 2 * std::numbers::pi / 4096;
  EXPECT_DOUBLE_EQ(encoder_angle(10.5 * step, 4096), 10 * step);
  EXPECT_DOUBLE_EQ(encoder_angle(-0.5 * step, 4096), -step);
}

TEST(Cascade, LoopSeparation) {
  const LoopSeparation s = loop_separation(2000.0, 200.0, 30.0);
  EXPECT_DOUBLE_EQ(s.current_to_velocity, 10.0);
  EXPECT_NEAR(s.velocity_to_position, 6.667, 1e-3);
  EXPECT_TRUE(s.separated);
  EXPECT_TRUE(s.in_band);
  EXPECT_FALSE(loop_separation(2000.0, 500.0, 30.0).separated);  // current only 4x velocity
  EXPECT_FALSE(loop_separation(4000.0, 200.0, 30.0).in_band);    // 20x: separated, not 5-10x
  CascadeConfig c;
  c.velocity_bw = 500.0;
  EXPECT_THROW(Cascade{c}, ArgumentError);
  c = {};
  c.velocity_rate = 3000.0;  // 20 kHz / 3 kHz is not an integer
  EXPECT_THROW(Cascade{c}, ArgumentError);
  c = {};
  c.motor.lambda_m = 0.02;  // K_t 0.12 != the joint's 0.1
  EXPECT_THROW(Cascade{c}, ArgumentError);
}

// The worked example through the full cascade: 20 kHz current PI with FOC on the PMSM,
// 2 kHz velocity PI, 200 Hz position P, feed-forward, trapezoid and S-curve of 1 rad.
TEST(Cascade, TracksTheWorkedExampleWithinTheCurrentLimit) {
  const CascadeConfig c;
  {
    const CascadeMetrics t = run_cascade(c, Profile::trapezoid(0.0, 1.0, 3.0, 50.0), 0.8, false).metrics;
    EXPECT_LT(t.peak_current, c.joint.I_max);
    EXPECT_EQ(t.time_current_limited, 0.0);
    EXPECT_LT(t.max_tracking_error, 0.01);
    EXPECT_LT(std::abs(t.final_error), 1e-3);
  }
  const Profile ref = Profile::scurve(0.0, 1.0, 3.0, 50.0, 2000.0);
  const CascadeRun r = run_cascade(c, ref, 0.8);
  const CascadeMetrics& m = r.metrics;
  EXPECT_LT(m.peak_current, c.joint.I_max);
  EXPECT_GT(m.peak_current, 4.5);  // J a_max / (N K_t) = 5 A of feed-forward
  EXPECT_EQ(m.time_current_limited, 0.0);
  EXPECT_EQ(m.time_voltage_limited, 0.0);
  EXPECT_LT(m.max_tracking_error, 0.01);
  EXPECT_LT(std::abs(m.final_error), 1e-3);
  EXPECT_LT(m.max_abs_id, 0.5);  // field orientation keeps i_d near 0
  EXPECT_EQ(r.t.size(), r.iq.size());
  // without feed-forward the error is larger (the loops must produce the acceleration torque)
  CascadeConfig nf = c;
  nf.feedforward = false;
  const CascadeMetrics m2 = run_cascade(nf, ref, 0.8, false).metrics;
  EXPECT_GT(m2.max_tracking_error, 2.0 * m.max_tracking_error);
}

TEST(Cascade, CurrentLoopHasItsBandwidth) {
  // step of i_q* at standstill, rotor held (huge inertia): 63 % at about 1 / w_c
  CascadeConfig c;
  c.joint.J_L = 1e6;
  Cascade ctl(c);
  Pmsm motor(c.motor);
  const double dt = 1.0 / c.current_rate;
  double t63 = -1.0;
  TrajectoryPoint ref;
  // a 0.1 rad position error asks the velocity loop for 3 rad/s, saturating i_q* at I_max
  ref.q = 0.1;
  for (int k = 0; k < 400; ++k) {
    const Abc i = inverse_clarke(inverse_park(motor.current(), 0.0));
    const Svpwm p = ctl.tick(ref, i, 0.0);
    motor.step(park(clarke(inverter_voltages(p.duty, c.v_dc)), 0.0), 0.0, dt);
    if (t63 < 0 && k > 10 && motor.current().q >= 0.632 * ctl.iq_ref()) t63 = (k + 1) * dt;
  }
  EXPECT_NEAR(ctl.iq_ref(), c.joint.I_max, 1e-9);
  EXPECT_TRUE(ctl.current_limited());
  EXPECT_NEAR(motor.current().q, c.joint.I_max, 0.05);
  EXPECT_NEAR(t63, 1.0 / c.current_bw, 0.3 / c.current_bw + 2 * dt);
}
