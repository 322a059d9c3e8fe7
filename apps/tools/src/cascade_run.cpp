// SPDX-License-Identifier: BSD-3-Clause
// The cascade of control/cascade.hpp closed around the motor and joint models (cascade_run.hpp).
#include "tools/cascade_run.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/control/foc.hpp"

namespace sinew::control {

CascadeRun run_cascade(const CascadeConfig& c, const Profile& ref, double duration, bool record) {
  Cascade ctl(c);
  Pmsm motor(c.motor);
  JointPlant joint(c.joint);
  joint.reset(ref.start());
  ctl.reset(ref.start());
  const double dt = 1.0 / c.current_rate, N = c.joint.N;
  const long ticks = std::lround(duration * c.current_rate);
  const long rec_div = std::lround(c.current_rate / c.position_rate);
  CascadeRun run;
  CascadeMetrics& mt = run.metrics;
  for (long k = 0; k <= ticks; ++k) {
    const double t = k * dt, theta_m = N * joint.q(), theta_e = c.motor.pole_pairs * theta_m;
    const TrajectoryPoint r = ref.sample(t);
    // sensors: two phase currents through the ADC (the third from their sum), the motor angle
    // through the encoder
    const Abc i_abc = inverse_clarke(inverse_park(motor.current(), theta_e));
    const double ia = quantize(i_abc.a, c.current_lsb), ib = quantize(i_abc.b, c.current_lsb);
    const Abc i_meas{ia, ib, -ia - ib};
    const Svpwm pwm = ctl.tick(r, i_meas, encoder_angle(theta_m, c.encoder_cpr));
    const Dq v = park(clarke(inverter_voltages(pwm.duty, c.v_dc)), theta_e);
    mt.peak_current = std::max(mt.peak_current, std::abs(motor.current().q));
    mt.max_abs_id = std::max(mt.max_abs_id, std::abs(motor.current().d));
    mt.max_tracking_error = std::max(mt.max_tracking_error, std::abs(r.q - joint.q()));
    if (k < ticks) {
      if (ctl.current_limited()) mt.time_current_limited += dt;
      if (ctl.voltage_limited()) mt.time_voltage_limited += dt;
    }
    if (record && k % rec_div == 0) {
      run.t.push_back(t), run.q_ref.push_back(r.q), run.q.push_back(joint.q()), run.v.push_back(joint.v());
      run.iq_ref.push_back(ctl.iq_ref()), run.iq.push_back(motor.current().q), run.id.push_back(motor.current().d);
    }
    if (k == ticks) break;
    motor.step(v, N * joint.v(), dt);
    joint.step(N * motor.torque(), dt);
  }
  mt.final_error = ref.goal() - joint.q();
  return run;
}

}  // namespace sinew::control
