// SPDX-License-Identifier: BSD-3-Clause
// The LIP, the DCM reference of a piecewise-linear ZMP plan and the DCM tracking law
// (locomotion/dcm.hpp; Englsberger, Ott and Albu-Schaeffer, IEEE T-RO 31(2), 2015).
#include "sinew/locomotion/dcm.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinew/error.hpp"

namespace sinew::locomotion {

double lip_omega(double height, double gravity) {
  if (!(height > 0.0) || !std::isfinite(height))
    throw ArgumentError("LIP height must be a finite number > 0 m, not " + std::to_string(height));
  if (!(gravity > 0.0) || !std::isfinite(gravity))
    throw ArgumentError("gravity must be a finite number > 0 m/s^2, not " + std::to_string(gravity));
  return std::sqrt(gravity / height);
}

LipState lip_step(const LipState& s, const Vector2& p, double omega, double dt, const Vector2& accel) noexcept {
  // x'' = omega^2 (x - p) + a  =  omega^2 (x - p*),  p* = p - a / omega^2; exact solution
  const Vector2 ps = p - accel / (omega * omega);
  const double c = std::cosh(omega * dt), sh = std::sinh(omega * dt);
  LipState o;
  o.x = ps + c * (s.x - ps) + sh / omega * s.v;
  o.v = omega * sh * (s.x - ps) + c * s.v;
  return o;
}

DcmPlanner::DcmPlanner(double omega, int capacity) : omega_(omega) {
  set_omega(omega);
  if (capacity < 1) throw ArgumentError("DcmPlanner capacity must be >= 1, not " + std::to_string(capacity));
  t_.reserve(static_cast<std::size_t>(capacity) + 1);
  p_.reserve(static_cast<std::size_t>(capacity) + 1);
  xi_.reserve(static_cast<std::size_t>(capacity) + 1);
  reset(0.0, Vector2::Zero());
}

void DcmPlanner::set_omega(double omega) {
  if (!(omega > 0.0) || !std::isfinite(omega)) throw ArgumentError("omega must be a finite number > 0 (1/s), not " + std::to_string(omega));
  omega_ = omega;
}

void DcmPlanner::reset(double t0, const Vector2& p0) noexcept {
  t_.clear(), p_.clear(), xi_.clear();
  t_.push_back(t0), p_.push_back(p0), xi_.push_back(p0);  // within capacity: no allocation
  n_ = 0;
}

bool DcmPlanner::append(double duration, const Vector2& p_end) noexcept {
  if (!(duration >= 0.0) || !std::isfinite(duration) || !p_end.allFinite()) return false;
  if (t_.size() == t_.capacity()) return false;
  t_.push_back(t_.back() + duration), p_.push_back(p_end), xi_.push_back(p_end);
  ++n_;
  return true;
}

void DcmPlanner::plan() noexcept {
  // at the end the ZMP stays: xi = p there; backwards over each segment
  xi_[static_cast<std::size_t>(n_)] = p_[static_cast<std::size_t>(n_)];
  for (int i = n_ - 1; i >= 0; --i) {
    const std::size_t a = static_cast<std::size_t>(i), b = a + 1;
    const double T = t_[b] - t_[a];
    const Vector2 slope = T > 0 ? Vector2((p_[b] - p_[a]) / T) : Vector2::Zero();
    const Vector2 off = slope / omega_;
    xi_[a] = p_[a] + off + std::exp(-omega_ * T) * (xi_[b] - p_[b] - off);
  }
}

DcmPlanner::Sample DcmPlanner::sample(double t) const noexcept {
  Sample s;
  if (t <= t_.front() || n_ == 0) {
    s.zmp = p_.front(), s.dcm = xi_.front();
    s.dcm_velocity = omega_ * (s.dcm - s.zmp);
    if (n_ == 0) s.dcm_velocity.setZero();
    return s;
  }
  if (t >= t_.back()) {
    s.zmp = s.dcm = p_.back();
    return s;
  }
  // the segment holding t (binary search on the knots)
  const auto it = std::upper_bound(t_.begin(), t_.begin() + n_ + 1, t);
  const std::size_t b = static_cast<std::size_t>(it - t_.begin()), a = b - 1;
  const double T = t_[b] - t_[a];
  const Vector2 slope = T > 0 ? Vector2((p_[b] - p_[a]) / T) : Vector2::Zero();
  const Vector2 off = slope / omega_;
  s.zmp = p_[a] + slope * (t - t_[a]);
  s.dcm = s.zmp + off + std::exp(omega_ * (t - t_[b])) * (xi_[b] - p_[b] - off);
  s.dcm_velocity = omega_ * (s.dcm - s.zmp);
  return s;
}

DcmTracker::DcmTracker(double omega, const DcmGains& g) : omega_(omega), g_(g) {
  if (!(omega > 0.0) || !std::isfinite(omega)) throw ArgumentError("omega must be a finite number > 0 (1/s), not " + std::to_string(omega));
  for (const auto& [name, x] : {std::pair{"kp", g.kp}, {"ki", g.ki}, {"kd", g.kd}})
    if (!(x >= 0.0) || !std::isfinite(x))
      throw ArgumentError(std::string("DCM gain ") + name + " must be a finite number >= 0, not " + std::to_string(x));
  if (!(g.integrator_time_constant > 0.0))
    throw ArgumentError("DCM integrator time constant must be > 0 s, not " + std::to_string(g.integrator_time_constant));
}

void DcmTracker::reset() noexcept {
  integral_.setZero(), last_error_.setZero(), raw_.setZero();
  have_last_ = saturated_ = false;
}

Vector2 DcmTracker::compute(const Vector2& dcm, const Vector2& dcm_ref, const Vector2& zmp_ref, const SupportPolygon& limits,
                            double dt) noexcept {
  const Vector2 e = dcm - dcm_ref;
  const Vector2 de = have_last_ && dt > 0 ? Vector2((e - last_error_) / dt) : Vector2::Zero();
  last_error_ = e, have_last_ = true;
  raw_ = zmp_ref + (1.0 + g_.kp / omega_) * e + (g_.ki / omega_) * integral_ + (g_.kd / omega_) * de;
  Vector2 p = raw_;
  saturated_ = false;
  if (limits.size() > 0) {
    p = limits.project(raw_);
    saturated_ = (p - raw_).squaredNorm() > 1e-18;
  }
  // leaky integral, held while the command is clipped (anti-windup)
  if (!saturated_ && dt > 0) integral_ += dt * (e - integral_ / g_.integrator_time_constant);
  return p;
}

}  // namespace sinew::locomotion
