// SPDX-License-Identifier: BSD-3-Clause
// Configuration-space operations, joint by joint; equations in include/sinew/model/configuration.hpp.
#include "sinew/model/configuration.hpp"

#include "sinew/detail/check.hpp"

#include <cmath>
#include <numbers>

#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew {

namespace {
constexpr double kPi = std::numbers::pi;

double wrap_angle(double x) {
  x = std::remainder(x, 2.0 * kPi);  // in [-pi, pi]
  return x == -kPi ? kPi : x;
}

Quaternion quat_at(ConstVectorRef q, int i) { return Quaternion(q[i + 3], q[i], q[i + 1], q[i + 2]); }
void set_quat(VectorRef q, int i, const Quaternion& Q) { q.segment<4>(i) = Q.coeffs(); }  // Eigen coeffs are (x, y, z, w)

// SE(2) exponential in the moving frame: returns the displacement in the start frame.
Eigen::Vector2d se2_exp_translation(double vx, double vy, double w) {
  if (std::abs(w) < 1e-6) {
    // V = I + (w/2) [[0, -1], [1, 0]] + O(w^2)
    return {vx - 0.5 * w * vy, vy + 0.5 * w * vx};
  }
  const double s = std::sin(w), c = std::cos(w);
  return {(s * vx - (1 - c) * vy) / w, ((1 - c) * vx + s * vy) / w};
}
// Planar joint (x, y, yaw) with v = (vx, vy, wz) in the moving frame: SE(2) exponential and logarithm.
void planar_integrate(const double* q, const double* v, double* out) {
  const double th = q[2];
  const Eigen::Vector2d d = se2_exp_translation(v[0], v[1], v[2]);
  const double c = std::cos(th), s = std::sin(th);
  out[0] = q[0] + c * d.x() - s * d.y();
  out[1] = q[1] + s * d.x() + c * d.y();
  out[2] = th + v[2];
}

Eigen::Vector3d planar_difference(const double* q0, const double* q1) {
  const double th = q0[2], w = wrap_angle(q1[2] - th);
  const double c = std::cos(th), s = std::sin(th);
  const double dx = c * (q1[0] - q0[0]) + s * (q1[1] - q0[1]);
  const double dy = -s * (q1[0] - q0[0]) + c * (q1[1] - q0[1]);
  // V(w)^-1 = [[k, w/2], [-w/2, k]],  k = (w/2) cot(w/2)
  const double k = std::abs(w) < 1e-6 ? 1.0 - w * w / 12.0 : 0.5 * w / std::tan(0.5 * w);
  return {k * dx + 0.5 * w * dy, -0.5 * w * dx + k * dy, w};
}
}  // namespace

void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, VectorRef out) noexcept {
  SINEW_CHECK_SIZES(model, q, v);
  SINEW_DEBUG_CHECK(out.size() == model.nq, "%s: out must have nq entries", __func__);
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    const int iq = j.idx_q, iv = j.idx_v;
    switch (j.type) {
      case JointType::Spherical: {
        const Quaternion Q = quat_at(q, iq) * quat_exp(v.segment<3>(iv));
        set_quat(out, iq, Q.normalized());
        break;
      }
      case JointType::FreeFlyer: {
        const Quaternion Q0 = quat_at(q, iq + 3);
        const Vector3 w = v.segment<3>(iv + 3);
        const Vector3 dp = Q0.normalized().toRotationMatrix() * (Jl3(w) * v.segment<3>(iv));
        out.segment<3>(iq) = q.segment<3>(iq) + dp;
        set_quat(out, iq + 3, (Q0 * quat_exp(w)).normalized());
        break;
      }
      case JointType::Planar: planar_integrate(q.data() + iq, v.data() + iv, out.data() + iq); break;
      case JointType::Universe: break;
      default: out[iq] = q[iq] + v[iv];
    }
  }
}

void difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1, VectorRef out) noexcept {
  SINEW_CHECK_SIZES(model, q0, out);
  SINEW_DEBUG_CHECK(q1.size() == model.nq, "%s: q1 must have nq entries", __func__);
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    const int iq = j.idx_q, iv = j.idx_v;
    switch (j.type) {
      case JointType::Spherical:
        out.segment<3>(iv) = quat_log(quat_at(q0, iq).conjugate() * quat_at(q1, iq));
        break;
      case JointType::FreeFlyer: {
        const SE3 M0(quat_at(q0, iq + 3).normalized().toRotationMatrix(), q0.segment<3>(iq));
        const SE3 M1(quat_at(q1, iq + 3).normalized().toRotationMatrix(), q1.segment<3>(iq));
        out.segment<6>(iv) = log6(M0.actInv(M1)).vector();
        break;
      }
      case JointType::Planar: out.segment<3>(iv) = planar_difference(q0.data() + iq, q1.data() + iq); break;
      case JointType::Universe: break;
      default: out[iv] = j.unbounded ? wrap_angle(q1[iq] - q0[iq]) : q1[iq] - q0[iq];
    }
  }
}

void interpolate(const Model& model, ConstVectorRef q0, ConstVectorRef q1, double u, VectorRef out) noexcept {
  SINEW_CHECK_SIZES(model, q0);
  SINEW_DEBUG_CHECK(q1.size() == model.nq && out.size() == model.nq, "%s: q1 and out must have nq entries", __func__);
  // Joint by joint, so no buffer of size nv is needed (and nothing allocates).
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    const int iq = j.idx_q;
    switch (j.type) {
      case JointType::Spherical: {
        const Quaternion Q0 = quat_at(q0, iq);
        set_quat(out, iq, (Q0 * quat_exp(u * quat_log(Q0.conjugate() * quat_at(q1, iq)))).normalized());
        break;
      }
      case JointType::FreeFlyer: {
        const SE3 M0(quat_at(q0, iq + 3).normalized().toRotationMatrix(), q0.segment<3>(iq));
        const SE3 M1(quat_at(q1, iq + 3).normalized().toRotationMatrix(), q1.segment<3>(iq));
        const SE3 M = interpolate(M0, M1, u);
        out.segment<3>(iq) = M.translation;
        // Slerp keeps the quaternion on the same hemisphere as q0.
        set_quat(out, iq + 3, quat_at(q0, iq + 3).normalized().slerp(u, quat_at(q1, iq + 3).normalized()));
        break;
      }
      case JointType::Planar: {
        const Eigen::Vector3d d = u * planar_difference(q0.data() + iq, q1.data() + iq);
        planar_integrate(q0.data() + iq, d.data(), out.data() + iq);
        break;
      }
      case JointType::Universe: break;
      default: {
        const double dq = j.unbounded ? wrap_angle(q1[iq] - q0[iq]) : q1[iq] - q0[iq];
        out[iq] = q0[iq] + u * dq;
      }
    }
  }
}

void neutral(const Model& model, VectorRef out) noexcept {
  out.setZero();
  for (const JointModel& j : model.joints) {
    if (j.type == JointType::Spherical) out[j.idx_q + 3] = 1.0;
    if (j.type == JointType::FreeFlyer) out[j.idx_q + 6] = 1.0;
  }
}

void normalize(const Model& model, VectorRef q) noexcept {
  SINEW_CHECK_SIZES(model, q);
  for (const JointModel& j : model.joints) {
    const int k = j.type == JointType::Spherical ? j.idx_q : j.type == JointType::FreeFlyer ? j.idx_q + 3 : -1;
    if (k < 0) continue;
    const double n = q.segment<4>(k).norm();
    if (n > 0) q.segment<4>(k) /= n;
    else q.segment<4>(k) << 0, 0, 0, 1;
  }
}

bool is_normalized(const Model& model, ConstVectorRef q, double tol) noexcept {
  for (const JointModel& j : model.joints) {
    const int k = j.type == JointType::Spherical ? j.idx_q : j.type == JointType::FreeFlyer ? j.idx_q + 3 : -1;
    if (k >= 0 && std::abs(q.segment<4>(k).norm() - 1.0) > tol) return false;
  }
  return true;
}

std::uint64_t splitmix64(std::uint64_t& s) noexcept {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t& s) noexcept { return static_cast<double>(splitmix64(s) >> 11) * 0x1.0p-53; }

namespace {
double uniform_in(std::uint64_t& s, double lo, double hi, double lo_default, double hi_default) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = lo_default;
    hi = hi_default;
  }
  return lo + (hi - lo) * uniform01(s);
}

Quaternion uniform_quaternion(std::uint64_t& s) {
  // Shoemake, "Uniform random rotations", Graphics Gems III, 1992.
  const double u1 = uniform01(s), u2 = 2 * kPi * uniform01(s), u3 = 2 * kPi * uniform01(s);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Quaternion(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}
}  // namespace

void random_configuration(const Model& model, std::uint64_t& seed, VectorRef out) noexcept {
  const VectorX& lo = model.lower_position_limit;
  const VectorX& hi = model.upper_position_limit;
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    const int iq = j.idx_q;
    switch (j.type) {
      case JointType::Spherical: set_quat(out, iq, uniform_quaternion(seed)); break;
      case JointType::FreeFlyer:
        for (int k = 0; k < 3; ++k) out[iq + k] = uniform_in(seed, lo[iq + k], hi[iq + k], -1, 1);
        set_quat(out, iq + 3, uniform_quaternion(seed));
        break;
      case JointType::Planar:
        for (int k = 0; k < 2; ++k) out[iq + k] = uniform_in(seed, lo[iq + k], hi[iq + k], -1, 1);
        out[iq + 2] = uniform_in(seed, lo[iq + 2], hi[iq + 2], -kPi, kPi);
        break;
      case JointType::Universe: break;
      default: out[iq] = uniform_in(seed, lo[iq], hi[iq], -kPi, kPi);
    }
  }
}

void apply_mimic(const Model& model, VectorRef q) noexcept {
  for (const Mimic& m : model.mimics)
    q[model.joints[m.joint].idx_q] = m.multiplier * q[model.joints[m.mimicked].idx_q] + m.offset;
}

VectorX integrate(const Model& model, ConstVectorRef q, ConstVectorRef v) {
  VectorX out(model.nq);
  integrate(model, q, v, out);
  return out;
}
VectorX difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1) {
  VectorX out(model.nv);
  difference(model, q0, q1, out);
  return out;
}
VectorX interpolate(const Model& model, ConstVectorRef q0, ConstVectorRef q1, double u) {
  VectorX out(model.nq);
  interpolate(model, q0, q1, u, out);
  return out;
}
VectorX neutral(const Model& model) {
  VectorX out(model.nq);
  neutral(model, out);
  return out;
}
VectorX random_configuration(const Model& model, std::uint64_t seed) {
  VectorX out(model.nq);
  random_configuration(model, seed, out);
  return out;
}

}  // namespace sinew
