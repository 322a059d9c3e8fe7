// SPDX-License-Identifier: BSD-3-Clause
// Trapezoidal and S-curve profiles, polynomials and time synchronisation; equations in
// include/sinew/control/trajectory.hpp.
#include "sinew/control/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinew/error.hpp"

namespace sinew::control {

namespace {
void check_limit(double x, const char* name) {
  if (!(std::isfinite(x) && x > 0.0)) throw ArgumentError(std::string("trajectory: ") + name + " must be finite and > 0");
}
void check_point(double q0, double q1) {
  if (!(std::isfinite(q0) && std::isfinite(q1))) throw ArgumentError("trajectory: start and goal must be finite");
}
}  // namespace

void Profile::add(double T, double a0, double j) {
  if (!(T > 0.0)) return;
  Segment s{T, q0_, 0.0, a0, j};
  if (n_ > 0) {
    const Segment& p = seg_[n_ - 1];
    s.q = p.q + p.v * p.T + p.a * p.T * p.T / 2.0 + p.j * p.T * p.T * p.T / 6.0;
    s.v = p.v + p.a * p.T + p.j * p.T * p.T / 2.0;
  }
  seg_[n_++] = s;
  T_ += T;
}

Profile Profile::trapezoid(double q0, double q1, double v_max, double a_max) {
  check_point(q0, q1), check_limit(v_max, "v_max"), check_limit(a_max, "a_max");
  Profile p;
  p.q0_ = q0, p.q1_ = q1;
  const double d = std::abs(q1 - q0), sg = q1 >= q0 ? 1.0 : -1.0;
  if (d == 0.0) return p;
  const double vp = std::min(v_max, std::sqrt(a_max * d)), Ta = vp / a_max;
  const double Tv = std::max(0.0, (d - vp * Ta) / vp);
  p.add(Ta, sg * a_max, 0.0);
  p.add(Tv, 0.0, 0.0);
  p.add(Ta, -sg * a_max, 0.0);
  return p;
}

Profile Profile::scurve(double q0, double q1, double v_max, double a_max, double j_max) {
  check_point(q0, q1), check_limit(v_max, "v_max"), check_limit(a_max, "a_max"), check_limit(j_max, "j_max");
  Profile p;
  p.q0_ = q0, p.q1_ = q1;
  const double d = std::abs(q1 - q0), sg = q1 >= q0 ? 1.0 : -1.0, A = a_max, J = j_max;
  if (d == 0.0) return p;
  // Duration of a rest-to-rest acceleration phase up to velocity v.
  const auto accel_time = [&](double v) { return v * J >= A * A ? v / A + A / J : 2.0 * std::sqrt(v / J); };
  double vp = v_max;
  if (vp * accel_time(vp) > d) {
    vp = A / 2.0 * (-A / J + std::sqrt(A * A / (J * J) + 4.0 * d / A));
    if (vp * J < A * A) vp = std::cbrt(d * d * J / 4.0);  // (d sqrt(J) / 2)^(2/3)
  }
  const double ap = std::min(A, std::sqrt(vp * J)), Tj = ap / J;
  const double Tca = std::max(0.0, vp / ap - Tj), Ta = 2.0 * Tj + Tca;
  const double Tv = std::max(0.0, (d - vp * Ta) / vp);
  p.add(Tj, 0.0, sg * J);
  p.add(Tca, sg * ap, 0.0);
  p.add(Tj, sg * ap, -sg * J);
  p.add(Tv, 0.0, 0.0);
  p.add(Tj, 0.0, -sg * J);
  p.add(Tca, -sg * ap, 0.0);
  p.add(Tj, -sg * ap, sg * J);
  return p;
}

Profile Profile::stretched(double duration) const {
  if (!(std::isfinite(duration) && duration >= this->duration() * (1.0 - 1e-12)))
    throw ArgumentError("trajectory: a profile can only be stretched to a duration >= its own (" +
                        std::to_string(this->duration()) + " s)");
  Profile p = *this;
  if (T_ > 0.0 && duration > 0.0) p.s_ = std::min(1.0, T_ / duration);
  return p;
}

TrajectoryPoint Profile::sample(double t) const noexcept {
  double tau = std::max(0.0, t) * s_;
  if (n_ == 0) return {q0_, 0.0, 0.0, 0.0};
  if (tau >= T_) return {q1_, 0.0, 0.0, 0.0};
  int k = 0;
  while (k < n_ - 1 && tau >= seg_[k].T) tau -= seg_[k++].T;
  const Segment& s = seg_[k];
  const double dt = std::min(tau, s.T);
  TrajectoryPoint r;
  r.q = s.q + s.v * dt + s.a * dt * dt / 2.0 + s.j * dt * dt * dt / 6.0;
  r.v = (s.v + s.a * dt + s.j * dt * dt / 2.0) * s_;
  r.a = (s.a + s.j * dt) * s_ * s_;
  r.j = s.j * s_ * s_ * s_;
  return r;
}

double Profile::peak_velocity() const noexcept {
  double v = 0.0;
  for (int k = 0; k < n_; ++k) v = std::max(v, std::abs(seg_[k].v));
  return v * s_;
}

double Profile::peak_acceleration() const noexcept {
  double a = 0.0;
  for (int k = 0; k < n_; ++k) a = std::max({a, std::abs(seg_[k].a), std::abs(seg_[k].a + seg_[k].j * seg_[k].T)});
  return a * s_ * s_;
}

Polynomial Polynomial::cubic(double q0, double v0, double q1, double v1, double T) {
  if (!(std::isfinite(T) && T > 0.0)) throw ArgumentError("cubic: duration T must be finite and > 0");
  Polynomial p;
  const double h = q1 - q0;
  p.T_ = T;
  p.c_ = {q0, v0, (3.0 * h - (2.0 * v0 + v1) * T) / (T * T), (-2.0 * h + (v0 + v1) * T) / (T * T * T), 0.0, 0.0};
  return p;
}

Polynomial Polynomial::quintic(double q0, double v0, double a0, double q1, double v1, double a1, double T) {
  if (!(std::isfinite(T) && T > 0.0)) throw ArgumentError("quintic: duration T must be finite and > 0");
  Polynomial p;
  const double h = q1 - q0, T2 = T * T, T3 = T2 * T;
  p.T_ = T;
  p.c_ = {q0,
          v0,
          a0 / 2.0,
          (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3),
          (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T),
          (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T3 * T2)};
  return p;
}

TrajectoryPoint Polynomial::sample(double t) const noexcept {
  const double x = std::clamp(t, 0.0, T_);
  const auto& c = c_;
  TrajectoryPoint r;
  r.q = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
  r.v = c[1] + x * (2.0 * c[2] + x * (3.0 * c[3] + x * (4.0 * c[4] + x * 5.0 * c[5])));
  r.a = 2.0 * c[2] + x * (6.0 * c[3] + x * (12.0 * c[4] + x * 20.0 * c[5]));
  r.j = 6.0 * c[3] + x * (24.0 * c[4] + x * 60.0 * c[5]);
  return r;
}

double min_duration_cubic(double d, double v_max, double a_max) {
  check_limit(v_max, "v_max"), check_limit(a_max, "a_max");
  d = std::abs(d);
  return std::max(1.5 * d / v_max, std::sqrt(6.0 * d / a_max));
}

double min_duration_quintic(double d, double v_max, double a_max, double j_max) {
  check_limit(v_max, "v_max"), check_limit(a_max, "a_max"), check_limit(j_max, "j_max");
  d = std::abs(d);
  return std::max({1.875 * d / v_max, std::sqrt(10.0 / std::sqrt(3.0) * d / a_max), std::cbrt(60.0 * d / j_max)});
}

std::vector<Profile> synchronize(const std::vector<double>& q0, const std::vector<double>& q1,
                                 const std::vector<double>& v_max, const std::vector<double>& a_max,
                                 const std::vector<double>& j_max) {
  const std::size_t n = q0.size();
  if (q1.size() != n || v_max.size() != n || a_max.size() != n || (!j_max.empty() && j_max.size() != n))
    throw ArgumentError("synchronize: q0, q1, v_max, a_max (and j_max when given) need one entry per axis (" +
                        std::to_string(n) + ")");
  std::vector<Profile> out;
  double T = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back(j_max.empty() ? Profile::trapezoid(q0[k], q1[k], v_max[k], a_max[k])
                                : Profile::scurve(q0[k], q1[k], v_max[k], a_max[k], j_max[k]));
    T = std::max(T, out.back().duration());
  }
  for (Profile& p : out) p = p.stretched(T);
  return out;
}

}  // namespace sinew::control
