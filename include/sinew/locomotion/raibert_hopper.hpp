// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Raibert's three-part controller of a planar one-legged hopper (Raibert, Brown and Chepponis,
// "Experiments in Balance with a 3D One-Legged Hopping Machine", IJRR 3(2) 1984; Raibert, Legged
// Robots That Balance, MIT Press 1986, ch. 2). The hopper: a body (mass M, pitch phi) with the hip
// at its centre of mass; a telescoping leg (mass m, its centre of mass r1 above the foot) with a
// spring of stiffness k about the rest length L0, a hip torque tau and a thrust force F along the
// leg. Angles in the x-z plane about +y; the leg's angle from the vertical, positive with the
// foot ahead of the hip (+x), is theta = -(phi + hip), so the foot is at hip + L (sin theta, -cos theta).
//
// A state machine on the measured leg length and foot contact:
//   Flight       -> Compression  the foot touches the ground again, min_flight after it left it
//   Compression  -> Thrust       the leg stops shortening (L' >= 0, compressed by min_compression)
//   Thrust       -> Flight       the leg is back at its rest length, or the foot has left the ground
//                                for min_flight; the stance ends, and the leg servo starts, when the
//                                foot leaves the ground
// 1. Hop height (thrust, in Thrust): at the bottom of the stance the thrust F, held until the leg
//    is back at L0, is the one whose work F delta_b (delta_b = L0 - L_b, the compression) brings
//    the body's energy to the apex wanted:
//      W = 1/2 M v_lo^2 + M g (z_lo - z_b) - 1/2 k delta_b^2 - 1/2 M zdot_b^2,   F = W / delta_b
//    with z_lo = z_b + delta_b cos theta_b the body's height at lift-off, and v_lo the lift-off speed
//    that, after the leg (unsprung, at rest on the ground) is jerked off it (momentum M v_lo =
//    (M + m) v'), rises the body to h + c above its touch-down height z_td:
//      v' = sqrt(2 g (h + c + z_td - z_lo)),   v_lo = (M + m) / M v'.
//    c corrects the losses the law ignores (the contact's damping, the leg's impacts): at each
//    apex c += height_adaptation (h - (z_apex - z_td)). With continuous_thrust the law is applied
//    again at every tick of Thrust to the current state (delta_b the remaining travel L0 - L, at
//    least min_thrust_travel): the vertical energy the stance gives to the horizontal motion after
//    the bottom (a speed change) is made up as it is lost.
// 2. Forward speed (foot placement, in Flight): the foot is placed ahead of the hip by
//      x_f = xdot T_s / 2 + k_x (xdot - xdot_d) + x_i
//    (the neutral point of the last measured stance time T_s plus a correction), with xdot the
//    forward speed of the whole hopper's centre of mass (constant in flight), by a PD servo of the
//    leg's angle to theta_d = asin(x_f / L) (clamped to max_leg_angle). x_i is the neutral point's
//    error, which xdot T_s / 2 does not see: the body slows in the compression and the 1 kg leg is
//    stopped at each touch-down, so a placement at xdot T_s / 2 decelerates, and k_x alone leaves a
//    speed error proportional to the speed (0.2 m/s at 1 m/s on Raibert's machine). At each
//    touch-down x_i += k_i (xdot - xdot_d), while the error is within speed_band (an integral
//    with conditional integration: a speed step is the proportional term's).
// 3. Attitude (hip torque, in Compression and Thrust): tau = kp_a (phi - phi_d) + kd_a phidot, the
//    body's pitch servoed through the leg (the reaction of tau on the body is -tau), limited to what
//    the foot's friction holds: |tau| <= mu L (k delta + F).
// No allocation, no exception in update(); the constructor and the setters check their input.
#include <cstdint>

namespace sinew::locomotion {

struct HopperOptions {
  // the machine
  double body_mass = 10.0;         ///< M (kg)
  double leg_mass = 1.0;           ///< m (kg), below the spring
  double leg_com = 0.5;            ///< r1 (m): the leg's centre of mass above the foot
  double spring_stiffness = 1000;  ///< k (N/m)
  double rest_length = 1.0;        ///< L0 (m), hip to foot
  double gravity = 9.81;           ///< m/s^2
  // commands
  double height = 0.15;            ///< h (m): apex of the body above its touch-down height
  double speed = 0.0;              ///< xdot_d (m/s)
  double pitch = 0.0;              ///< phi_d (rad)
  // foot placement
  double speed_gain = 0.05;        ///< k_x (s)
  /// k_i (s per hop) of the neutral point's offset x_i, adapted at each touch-down by
  /// k_i (xdot - xdot_d) while |xdot - xdot_d| < speed_band (0: the placement of Raibert's formula alone)
  double speed_integral = 0.03;
  double speed_band = 0.6;         ///< m/s
  /// the placement's xdot_d moves to the command by at most this much per hop (m/s; a speed step
  /// becomes a ramp of a few hops, which the thrust's energy law, blind to the horizontal energy the
  /// stance trades, follows without losing the height)
  double speed_step = 0.3;
  double max_offset = 0.1;         ///< |x_i| bound (m)
  double max_leg_angle = 0.5;      ///< rad from the vertical
  double leg_kp = 400.0, leg_kd = 25.0;  ///< flight leg-angle servo (N m / rad, N m s / rad)
  // attitude
  double attitude_kp = 600.0, attitude_kd = 100.0;  ///< stance pitch servo (N m / rad, N m s / rad)
  double friction = 0.6;           ///< mu of the torque limit (below the ground's)
  double hip_torque_max = 300.0;   ///< N m
  // thrust
  double thrust_max = 1000.0;      ///< N
  /// re-aim the thrust every tick of Thrust at the vertical energy still missing (the law below with
  /// the current state and the remaining travel, at least min_thrust_travel); false: held from the bottom
  bool continuous_thrust = true;
  double min_thrust_travel = 0.03;  ///< m
  double height_adaptation = 0.5;  ///< gain of c per hop
  double max_correction = 0.5;     ///< |c| bound (m)
  // state machine
  double min_flight = 0.03;        ///< s in the air before a contact counts as a touch-down
  double min_compression = 0.005;  ///< m of compression before the bottom counts
  double lift_margin = 0.002;      ///< m short of L0 where the thrust ends
  double stance_time = -1.0;       ///< T_s before the first stance is measured; < 0: the spring-mass closed form at h
};

enum class HopperPhase : std::uint8_t { Flight, Compression, Thrust };
const char* to_string(HopperPhase p);

/// What the controller measures (world frame; the hip is the body's centre of mass).
struct HopperState {
  double t = 0;                    ///< s
  double x = 0, z = 0, pitch = 0;  ///< body position (m) and pitch (rad)
  double xdot = 0, zdot = 0, pitch_rate = 0;
  double hip = 0, hip_rate = 0;    ///< hip angle (rad; leg relative to the body)
  double leg_length = 1.0, leg_rate = 0;  ///< hip to foot (m)
  bool contact = false;            ///< the foot's contact switch
};

struct HopperCommand {
  double hip_torque = 0;  ///< N m on the leg (-tau on the body)
  double leg_force = 0;   ///< N along the leg, positive lengthening
};

/// Closed-form stance time of a mass on a massless vertical spring landing at touchdown_speed
/// (m/s, downwards): the compression x obeys M x'' = M g - k x from x = 0, x' = v, and returns to
/// x = 0 at t = (pi + 2 asin(x_s / A)) / w, w = sqrt(k / M), x_s = M g / k, A = sqrt(x_s^2 + (v / w)^2).
double spring_mass_stance_time(double mass, double stiffness, double gravity, double touchdown_speed);

class RaibertHopper {
 public:
  /// Throws ArgumentError naming the option and its range for a bad one.
  explicit RaibertHopper(const HopperOptions& options = {});

  /// Commands, between ticks: false (and nothing changed) for a non-finite or out-of-range value
  /// (speed |xdot_d| <= 10 m/s, height in (0, 2] m).
  bool set_speed(double xdot_d) noexcept;
  bool set_height(double h) noexcept;
  /// Back to Flight with nothing measured.
  void reset() noexcept;

  /// One tick: the phase transition the measure calls for, then the phase's torque and force.
  HopperCommand update(const HopperState& s) noexcept;

  const HopperOptions& options() const { return o_; }
  HopperPhase phase() const { return phase_; }
  /// T_s used for the placement (s): the last touch-down to the foot leaving the ground.
  double stance_time() const { return stance_time_; }
  double foot_placement() const { return x_f_; }               ///< x_f of the last flight tick (m)
  double leg_angle_target() const { return theta_d_; }         ///< theta_d of the last flight tick (rad)
  double thrust() const { return thrust_; }                    ///< F of this (or the last) thrust (N)
  double placement_offset() const { return offset_; }          ///< x_i (m)
  double speed_reference() const { return speed_ref_; }        ///< the placement's xdot_d (m/s)
  double height_correction() const { return correction_; }     ///< c (m)
  double touchdown_height() const { return z_td_; }            ///< body height at the last touch-down (m)
  double forward_speed() const { return xdot_c_; }             ///< the centre of mass's xdot (m/s)
  int touchdowns() const { return touchdowns_; }
  /// The leg's angle from the vertical (positive: foot ahead) of a measured state.
  static double leg_angle(const HopperState& s) { return -(s.pitch + s.hip); }

 private:
  double thrust_for_apex(const HopperState& s, double travel, double cos_theta) const noexcept;

  HopperOptions o_;
  HopperPhase phase_ = HopperPhase::Flight;
  double phase_start_ = 0, touchdown_time_ = 0, stance_time_ = 0;
  double z_td_ = 0, z_apex_ = 0, correction_ = 0;
  double x_f_ = 0, theta_d_ = 0, thrust_ = 0, xdot_c_ = 0, offset_ = 0, speed_ref_ = 0;
  double lift_time_ = 0, contact_time_ = 0;
  bool rising_ = false, started_ = false, airborne_ = false;
  int touchdowns_ = 0;
};

}  // namespace sinew::locomotion
