// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Point-to-point trajectories of one axis, and their time synchronisation.
//
// Trapezoid: constant acceleration a_max, cruise at v_max, constant deceleration (a triangle
// with peak sqrt(a_max |d|) when the distance is too short to reach v_max).
// S-curve (jerk-limited, "double S", Biagiotti and Melchiorri 2008, "Trajectory Planning for
// Automatic Machines and Robots", section 3.4): seven segments of constant jerk +-j_max or 0;
// the peak acceleration is min(a_max, sqrt(v_p j_max)) and the peak velocity v_p is v_max or,
// for short moves, the root of  v_p (v_p / a_max + a_max / j_max) = |d|  (when v_p j_max >=
// a_max^2) or  2 v_p sqrt(v_p / j_max) = |d|  (otherwise).
// Both start and end at rest and are stored as segments of constant jerk, so sampling is exact
// (a cubic in t within a segment) and allocation-free.
//
// Polynomials (Biagiotti and Melchiorri 2008, section 2.1): cubic through (q0, v0) and (q1, v1)
// in time T; quintic adds a0, a1. For rest-to-rest moves the peaks are
//   cubic:   v = 1.5 d / T,      a = 6 d / T^2
//   quintic: v = 1.875 d / T,    a = (10 / sqrt 3) d / T^2,    j = 60 d / T^3,
// which min_duration_cubic / min_duration_quintic invert to honour limits.
//
// Time synchronisation of several axes: each axis is planned with its own limits, T is the
// longest duration, and every axis is time-scaled, q_k(t) = p_k(t T_k / T), which divides its
// velocity by T / T_k, its acceleration by (T / T_k)^2 and its jerk by (T / T_k)^3: every limit
// still holds and all axes start and stop together.
#include <array>
#include <vector>

namespace sinew::control {

struct TrajectoryPoint {
  double q = 0.0, v = 0.0, a = 0.0, j = 0.0;
};

/// A rest-to-rest profile made of up to seven constant-jerk segments.
class Profile {
 public:
  Profile() = default;
  /// Throws ArgumentError unless v_max > 0, a_max > 0 (finite).
  static Profile trapezoid(double q0, double q1, double v_max, double a_max);
  /// Throws ArgumentError unless v_max, a_max, j_max > 0 (finite).
  static Profile scurve(double q0, double q1, double v_max, double a_max, double j_max);
  /// The same path traversed in `duration` >= this->duration() (time scaling).
  Profile stretched(double duration) const;

  TrajectoryPoint sample(double t) const noexcept;  ///< clamped to [0, duration]
  double duration() const noexcept { return T_ / s_; }
  double start() const noexcept { return q0_; }
  double goal() const noexcept { return q1_; }
  double peak_velocity() const noexcept;      ///< |v| of the cruise (scaled)
  double peak_acceleration() const noexcept;  ///< |a| max (scaled)

 private:
  struct Segment {
    double T = 0.0, q = 0.0, v = 0.0, a = 0.0, j = 0.0;  ///< duration and state at its start
  };
  void add(double T, double a0, double j);
  std::array<Segment, 7> seg_{};
  int n_ = 0;
  double q0_ = 0.0, q1_ = 0.0, T_ = 0.0, s_ = 1.0;  ///< s_: time scale (<= 1 slows down)
};

/// q(t) = sum c_k t^k, k = 0..5, on [0, T].
class Polynomial {
 public:
  Polynomial() = default;
  /// Throws ArgumentError unless T > 0.
  static Polynomial cubic(double q0, double v0, double q1, double v1, double T);
  static Polynomial quintic(double q0, double v0, double a0, double q1, double v1, double a1, double T);
  TrajectoryPoint sample(double t) const noexcept;  ///< clamped to [0, T]
  double duration() const noexcept { return T_; }

 private:
  std::array<double, 6> c_{};
  double T_ = 0.0;
};

/// Shortest T of a rest-to-rest cubic (quintic) over |d| within the limits (formulas above).
double min_duration_cubic(double d, double v_max, double a_max);
double min_duration_quintic(double d, double v_max, double a_max, double j_max);

/// Time-synchronised multi-axis move: every axis a trapezoid (j_max empty) or an S-curve.
/// All vectors have one entry per axis; throws ArgumentError on size mismatch or bad limits.
std::vector<Profile> synchronize(const std::vector<double>& q0, const std::vector<double>& q1,
                                 const std::vector<double>& v_max, const std::vector<double>& a_max,
                                 const std::vector<double>& j_max = {});

}  // namespace sinew::control
