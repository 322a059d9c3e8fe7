// SPDX-License-Identifier: BSD-3-Clause
// Multirate position / velocity / current cascade with FOC; equations in
// include/sinew/control/cascade.hpp.
#include "sinew/control/cascade.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "sinew/error.hpp"

namespace sinew::control {

LoopSeparation loop_separation(double current_bw, double velocity_bw, double position_bw) noexcept {
  LoopSeparation s;
  s.current_to_velocity = current_bw / velocity_bw;
  s.velocity_to_position = velocity_bw / position_bw;
  const auto in = [](double r) { return r >= 5.0 && r <= 10.0; };
  s.separated = s.current_to_velocity >= 5.0 && s.velocity_to_position >= 5.0;
  s.in_band = in(s.current_to_velocity) && in(s.velocity_to_position);
  return s;
}

void CascadeConfig::check() const {
  joint.check();
  motor.check();
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!(pos(v_dc) && pos(current_rate) && pos(velocity_rate) && pos(position_rate) && pos(current_bw) &&
        pos(velocity_bw) && pos(position_bw) && pos(current_lsb) && encoder_cpr >= 4))
    throw ArgumentError("cascade: bus voltage, rates, bandwidths and the current lsb must be > 0, encoder cpr >= 4");
  if (std::abs(motor.K_t() - joint.K_t) > 1e-9 * joint.K_t)
    throw ArgumentError("cascade: motor K_t = 3/2 p lambda_m = " + std::to_string(motor.K_t()) + " differs from the joint's K_t " +
                        std::to_string(joint.K_t));
  const auto multiple = [](double fast, double slow) {
    const double r = fast / slow;
    return r >= 1.0 && std::abs(r - std::round(r)) < 1e-9 * r;
  };
  if (!(multiple(current_rate, velocity_rate) && multiple(velocity_rate, position_rate)))
    throw ArgumentError("cascade: the current rate must be an integer multiple of the velocity rate, and that of the position rate");
  const LoopSeparation s = loop_separation(current_bw, velocity_bw, position_bw);
  if (!s.separated)
    throw ArgumentError("cascade: each loop's bandwidth must be >= 5 times its outer loop's (current/velocity " +
                        std::to_string(s.current_to_velocity) + ", velocity/position " + std::to_string(s.velocity_to_position) + ")");
}

Cascade::Cascade(const CascadeConfig& c) : c_(c) {
  c_.check();
  const double v_max = c_.v_dc / std::sqrt(3.0);
  PidGains g;
  g.anti_windup = AntiWindup::BackCalc, g.u_min = -v_max, g.u_max = v_max;
  g.Kp = c_.motor.Ld * c_.current_bw, g.Ki = c_.motor.R * c_.current_bw;
  id_.configure(g, 1.0 / c_.current_rate);
  g.Kp = c_.motor.Lq * c_.current_bw;
  iq_.configure(g, 1.0 / c_.current_rate);
  const double J = c_.joint.J_total(), tau_max = c_.joint.torque_for(c_.joint.I_max);
  PidGains gv;
  gv.anti_windup = AntiWindup::BackCalc, gv.u_min = -tau_max, gv.u_max = tau_max;
  gv.Kp = J * c_.velocity_bw, gv.Ki = gv.Kp * c_.velocity_bw / 5.0;
  vel_.configure(gv, 1.0 / c_.velocity_rate);
  Kp_pos_ = c_.position_bw;
  vel_div_ = static_cast<int>(std::lround(c_.current_rate / c_.velocity_rate));
  pos_div_ = static_cast<int>(std::lround(c_.velocity_rate / c_.position_rate));
  reset();
}

void Cascade::reset(double q0) noexcept {
  id_.reset(), iq_.reset(), vel_.reset();
  k_ = 0, q_prev_ = q0, v_est_ = 0.0, v_ref_ = 0.0, iq_ref_ = 0.0;
  last_ = {};
}

Svpwm Cascade::tick(const TrajectoryPoint& ref, const Abc& i_measured, double theta_m) noexcept {
  const JointParams& j = c_.joint;
  const PmsmParams& m = c_.motor;
  if (k_ % vel_div_ == 0) {
    const double q = theta_m / j.N;
    if (k_ > 0) v_est_ = (q - q_prev_) * c_.velocity_rate;
    q_prev_ = q;
    if ((k_ / vel_div_) % pos_div_ == 0) v_ref_ = Kp_pos_ * (ref.q - q) + (c_.feedforward ? ref.v : 0.0);
    const double ff = c_.feedforward ? j.J_total() * ref.a + j.b * ref.v : 0.0;
    iq_ref_ = j.current_for(vel_.tick(v_ref_, v_est_, ff));
  }
  ++k_;
  const double theta_e = m.pole_pairs * theta_m, we = m.pole_pairs * v_est_ * j.N;
  const Dq i = park(clarke(i_measured), theta_e);
  Dq v;
  v.d = id_.tick(0.0, i.d, -we * m.Lq * i.q);
  v.q = iq_.tick(iq_ref_, i.q, we * (m.Ld * i.d + m.lambda_m));
  last_ = svpwm(inverse_park(v, theta_e), c_.v_dc);
  return last_;
}

}  // namespace sinew::control
