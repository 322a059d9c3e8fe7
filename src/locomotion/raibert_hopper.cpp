// SPDX-License-Identifier: BSD-3-Clause
// Raibert's hopper controller: the state machine, the thrust from the energy wanted at the apex,
// the foot placement and the stance attitude servo (locomotion/raibert_hopper.hpp).
#include "sinew/locomotion/raibert_hopper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "sinew/error.hpp"

namespace sinew::locomotion {
namespace {

// A finite option inside [lo, hi]; the message names it and the range.
void check(const char* name, double v, double lo, double hi, const char* unit) {
  if (std::isfinite(v) && v >= lo && v <= hi) return;
  auto num = [](double x) {
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  throw ArgumentError(std::string("HopperOptions::") + name + " must be in [" + num(lo) + ", " + (std::isinf(hi) ? "inf" : num(hi)) +
                      "] " + unit + ", not " + std::to_string(v));
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxSpeed = 10.0, kMaxHeight = 2.0;

}  // namespace

const char* to_string(HopperPhase p) {
  switch (p) {
    case HopperPhase::Flight: return "flight";
    case HopperPhase::Compression: return "compression";
    case HopperPhase::Thrust: return "thrust";
  }
  return "?";
}

double spring_mass_stance_time(double mass, double stiffness, double gravity, double touchdown_speed) {
  const double w = std::sqrt(stiffness / mass), xs = mass * gravity / stiffness;
  const double a = std::hypot(xs, touchdown_speed / w);
  return (std::numbers::pi + 2.0 * std::asin(xs / a)) / w;
}

RaibertHopper::RaibertHopper(const HopperOptions& o) : o_(o) {
  check("body_mass", o.body_mass, 1e-6, kInf, "kg");
  check("leg_mass", o.leg_mass, 0.0, kInf, "kg");
  check("rest_length", o.rest_length, 1e-3, kInf, "m");
  check("leg_com", o.leg_com, 0.0, o.rest_length, "m (from the foot, at most the rest length)");
  check("spring_stiffness", o.spring_stiffness, 1e-6, kInf, "N/m");
  check("gravity", o.gravity, 1e-6, kInf, "m/s^2");
  check("height", o.height, 1e-6, kMaxHeight, "m");
  check("speed", o.speed, -kMaxSpeed, kMaxSpeed, "m/s");
  check("pitch", o.pitch, -1.0, 1.0, "rad");
  check("speed_gain", o.speed_gain, 0.0, 10.0, "s");
  check("speed_integral", o.speed_integral, 0.0, 10.0, "s");
  check("speed_band", o.speed_band, 0.0, kInf, "m/s");
  check("speed_step", o.speed_step, 1e-6, kInf, "m/s per hop");
  check("max_offset", o.max_offset, 0.0, kInf, "m");
  check("max_leg_angle", o.max_leg_angle, 1e-3, 1.2, "rad");
  check("leg_kp", o.leg_kp, 0.0, kInf, "N m/rad");
  check("leg_kd", o.leg_kd, 0.0, kInf, "N m s/rad");
  check("attitude_kp", o.attitude_kp, 0.0, kInf, "N m/rad");
  check("attitude_kd", o.attitude_kd, 0.0, kInf, "N m s/rad");
  check("friction", o.friction, 0.0, kInf, "");
  check("hip_torque_max", o.hip_torque_max, 0.0, kInf, "N m");
  check("thrust_max", o.thrust_max, 0.0, kInf, "N");
  check("min_thrust_travel", o.min_thrust_travel, 1e-4, o.rest_length, "m");
  check("height_adaptation", o.height_adaptation, 0.0, 2.0, "");
  check("max_correction", o.max_correction, 0.0, kInf, "m");
  check("min_flight", o.min_flight, 0.0, 10.0, "s");
  check("min_compression", o.min_compression, 0.0, o.rest_length, "m");
  check("lift_margin", o.lift_margin, 0.0, 0.5 * o.rest_length, "m");
  if (!(o.stance_time < 0.0)) check("stance_time", o.stance_time, 1e-3, 10.0, "s (or < 0: the spring-mass closed form)");
  reset();
}

bool RaibertHopper::set_speed(double xdot_d) noexcept {
  if (!(std::abs(xdot_d) <= kMaxSpeed)) return false;  // also false for NaN
  o_.speed = xdot_d;
  return true;
}

bool RaibertHopper::set_height(double h) noexcept {
  if (!(h > 0.0 && h <= kMaxHeight)) return false;
  o_.height = h;
  return true;
}

void RaibertHopper::reset() noexcept {
  phase_ = HopperPhase::Flight;
  phase_start_ = -kInf, touchdown_time_ = 0, z_td_ = 0, z_apex_ = 0, correction_ = 0;
  x_f_ = 0, theta_d_ = 0, thrust_ = 0, xdot_c_ = 0, offset_ = 0, speed_ref_ = o_.speed;
  rising_ = false, started_ = false, airborne_ = false, touchdowns_ = 0;
  lift_time_ = -kInf, contact_time_ = -kInf;
  // before a stance is measured: the spring-mass stance of the body landing from the height wanted
  stance_time_ = o_.stance_time > 0.0 ? o_.stance_time
                                      : spring_mass_stance_time(o_.body_mass, o_.spring_stiffness, o_.gravity,
                                                                std::sqrt(2.0 * o_.gravity * o_.height));
}

double RaibertHopper::thrust_for_apex(const HopperState& s, double delta, double cos_theta) const noexcept {
  const double M = o_.body_mass, m = o_.leg_mass, g = o_.gravity;
  const double compression = std::max(0.0, o_.rest_length - s.leg_length);
  const double z_lo = s.z + compression * cos_theta;
  const double rise = std::max(0.0, o_.height + correction_ + z_td_ - z_lo);
  const double v_lo = (M + m) / M * std::sqrt(2.0 * g * rise);
  const double work = 0.5 * M * v_lo * v_lo + M * g * (z_lo - s.z) - 0.5 * o_.spring_stiffness * compression * compression -
                      0.5 * M * s.zdot * s.zdot;
  return std::clamp(work / delta, 0.0, o_.thrust_max);
}

HopperCommand RaibertHopper::update(const HopperState& s) noexcept {
  const double M = o_.body_mass, m = o_.leg_mass, L0 = o_.rest_length;
  const double theta = leg_angle(s), theta_rate = -(s.pitch_rate + s.hip_rate);
  const double st = std::sin(theta), ct = std::cos(theta);
  // forward speed of the whole hopper's centre of mass (the leg's is r1 above the foot)
  const double arm = s.leg_length - o_.leg_com;
  xdot_c_ = s.xdot + m / (M + m) * (s.leg_rate * st + arm * ct * theta_rate);
  const double delta = L0 - s.leg_length;

  if (s.contact) contact_time_ = s.t;
  // transitions
  switch (phase_) {
    case HopperPhase::Flight:
      // the foot leaves the ground some time after the thrust ends (the leg is jerked off it at the
      // stop): that ends the stance; a touch-down is a new contact min_flight after it
      if (!s.contact && !airborne_) {
        airborne_ = true, lift_time_ = s.t;
        if (started_) stance_time_ = s.t - touchdown_time_;
      }
      if (s.contact && airborne_ && s.t - lift_time_ >= o_.min_flight) {
        phase_ = HopperPhase::Compression, phase_start_ = touchdown_time_ = s.t;
        z_td_ = s.z, started_ = true, rising_ = false, airborne_ = false;
        // the neutral point's offset, from the speed the flight brought
        speed_ref_ += std::clamp(o_.speed - speed_ref_, -o_.speed_step, o_.speed_step);
        const double e = xdot_c_ - speed_ref_;
        if (std::abs(e) < o_.speed_band)
          offset_ = std::clamp(offset_ + o_.speed_integral * e, -o_.max_offset, o_.max_offset);
        ++touchdowns_;
      }
      break;
    case HopperPhase::Compression:
      if (!s.contact && delta <= o_.lift_margin) {  // bounced off before compressing
        phase_ = HopperPhase::Flight, phase_start_ = s.t, rising_ = s.zdot > 0.0, z_apex_ = s.z;
        airborne_ = true, lift_time_ = s.t;
      } else if (s.leg_rate >= 0.0 && delta >= o_.min_compression) {
        // the bottom: the thrust whose work gives the apex wanted
        thrust_ = thrust_for_apex(s, delta, ct);
        phase_ = HopperPhase::Thrust, phase_start_ = s.t;
      }
      break;
    case HopperPhase::Thrust:
      // the leg back at its rest length, or the foot off the ground for min_flight (a one-tick
      // gap in the contact switch of a sliding foot is no lift-off)
      if (delta <= o_.lift_margin || s.t - contact_time_ >= o_.min_flight) {
        phase_ = HopperPhase::Flight, phase_start_ = s.t;
        rising_ = true, z_apex_ = s.z;
      }
      break;
  }

  // the thrust re-aimed every tick at the vertical energy still missing: what the stance trades
  // between the horizontal and the vertical motion after the bottom is met as it happens
  if (phase_ == HopperPhase::Thrust && o_.continuous_thrust) thrust_ = thrust_for_apex(s, std::max(delta, o_.min_thrust_travel), ct);

  HopperCommand u;
  if (phase_ == HopperPhase::Flight) {
    // the apex: correct the energy target by the height missed
    if (rising_) {
      z_apex_ = std::max(z_apex_, s.z);
      if (s.zdot <= 0.0) {
        rising_ = false;
        if (started_) {
          correction_ += o_.height_adaptation * (o_.height - (z_apex_ - z_td_));
          correction_ = std::clamp(correction_, -o_.max_correction, o_.max_correction);
        }
      }
    }
    // foot placement: the neutral point plus the speed correction, as a leg angle
    x_f_ = xdot_c_ * stance_time_ / 2.0 + o_.speed_gain * (xdot_c_ - speed_ref_) + offset_;
    const double smax = std::sin(o_.max_leg_angle);
    theta_d_ = std::asin(std::clamp(x_f_ / std::max(s.leg_length, 1e-3), -smax, smax));
    // the leg servo once the foot is off the ground (before, the torque would push on the ground)
    u.hip_torque = airborne_ ? -o_.leg_kp * (theta_d_ - theta) + o_.leg_kd * theta_rate : 0.0;
    u.leg_force = 0.0;
  } else {
    // stance: the body's pitch through the hip, within what the foot's friction holds
    const double f_normal = std::max(0.0, o_.spring_stiffness * delta + (phase_ == HopperPhase::Thrust ? thrust_ : 0.0));
    const double limit = std::min(o_.hip_torque_max, o_.friction * s.leg_length * f_normal);
    u.hip_torque = std::clamp(o_.attitude_kp * (s.pitch - o_.pitch) + o_.attitude_kd * s.pitch_rate, -limit, limit);
    u.leg_force = phase_ == HopperPhase::Thrust ? thrust_ : 0.0;
  }
  u.hip_torque = std::clamp(u.hip_torque, -o_.hip_torque_max, o_.hip_torque_max);
  return u;
}

}  // namespace sinew::locomotion
