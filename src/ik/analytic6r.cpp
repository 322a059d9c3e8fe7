// SPDX-License-Identifier: BSD-3-Clause
// Closed-form 6R IK (spherical wrist and UR family): detection from the Model's geometry and
// the solver; equations in include/sinew/ik/analytic6r.hpp.
#include "sinew/ik/analytic6r.hpp"

#include <algorithm>
#include <cmath>

#include "rotation_subproblems.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

static_assert(static_cast<int>(JointType::RevoluteX) == 0 && static_cast<int>(JointType::RevoluteZ) == 2,
              "the x, y, z revolute joints are 0, 1, 2 in JointType (axis index)");
namespace {

using namespace ik_detail;

constexpr double kParallel = 1e-9;  // |w_i x w_j| below this: parallel axes
constexpr double kMeet = 1e-9;      // m: axes closer than this meet

bool parallel(const Vector3& a, const Vector3& b) { return a.cross(b).norm() < kParallel; }

// Closest point of line (p1, w1) to line (p2, w2) (not parallel), and the lines' distance.
Vector3 closest_point(const Vector3& p1, const Vector3& w1, const Vector3& p2, const Vector3& w2, double& dist) {
  const Vector3 n = w1.cross(w2);
  const Vector3 d = p2 - p1;
  dist = std::abs(d.dot(n)) / n.norm();
  const double t1 = d.cross(w2).dot(n) / n.squaredNorm();
  return p1 + t1 * w1;
}

// The 6 revolute joints of the chain to the tip and their axes at q = 0, or nothing.
std::optional<Analytic6RArm> read_chain(const Model& model, int tip_frame) {
  if (tip_frame < 0 || tip_frame >= model.nframes()) return std::nullopt;
  const std::vector<int>& chain = model.supports[model.frames[tip_frame].parent_joint];
  if (chain.size() != 6) return std::nullopt;
  Data d(model);
  forward_kinematics(model, d, neutral(model));
  Analytic6RArm arm;
  arm.tip_frame = tip_frame;
  arm.nq = model.nq;
  arm.tip_zero = update_frame_placement(model, d, tip_frame);
  for (int k = 0; k < 6; ++k) {
    const JointModel& j = model.joints[chain[k]];
    if (!is_revolute(j.type) || j.nq != 1) return std::nullopt;
    const Vector3 local = j.type == JointType::Revolute ? j.axis : Vector3::Unit(static_cast<int>(j.type) & 3);
    arm.axis[k] = (d.oMi[chain[k]].rotation * local).normalized();
    arm.point[k] = d.oMi[chain[k]].translation;
    arm.idx_q[k] = j.idx_q;
    arm.lower[k] = model.lower_position_limit[j.idx_q];
    arm.upper[k] = model.upper_position_limit[j.idx_q];
  }
  return arm;
}

// Axes 2 and 3 parallel (u = w2), axis 1 not; the plane basis; the planar links to `end` non-zero.
bool shoulder_and_elbow(Analytic6RArm& arm, const Vector3& end) {
  const Vector3& u = arm.axis[1];
  if (!parallel(u, arm.axis[2]) || parallel(arm.axis[0], u)) return false;
  arm.s3 = u.dot(arm.axis[2]) > 0 ? 1.0 : -1.0;
  arm.plane_a = u.unitOrthogonal();
  arm.plane_b = u.cross(arm.plane_a);
  auto planar = [&](const Vector3& v) { return Eigen::Vector2d(arm.plane_a.dot(v), arm.plane_b.dot(v)); };
  arm.link2 = planar(arm.point[2] - arm.point[1]);
  arm.link3 = planar(end - arm.point[2]);
  arm.elbow_beta = std::atan2(arm.link3.y(), arm.link3.x()) - std::atan2(arm.link2.y(), arm.link2.x());
  arm.elbow_cos = std::cos(arm.elbow_beta);
  arm.elbow_sin = std::sin(arm.elbow_beta);
  return arm.link2.norm() > 1e-9 && arm.link3.norm() > 1e-9;
}

}  // namespace

const char* analytic_6r_kind_name(Analytic6RKind k) {
  return k == Analytic6RKind::SphericalWrist ? "spherical wrist" : "universal robots";
}

const char* to_string(Analytic6RStatus s) {
  switch (s) {
    case Analytic6RStatus::Solved: return "solved";
    case Analytic6RStatus::Singular: return "singular";
    case Analytic6RStatus::OutOfLimits: return "out of limits";
    case Analytic6RStatus::Unreachable: return "unreachable";
    case Analytic6RStatus::InvalidTarget: return "invalid target";
  }
  return "?";
}

std::optional<Analytic6RArm> detect_spherical_wrist_arm(const Model& model, int tip_frame) {
  auto arm = read_chain(model, tip_frame);
  if (!arm) return std::nullopt;
  const auto& w = arm->axis;
  const auto& p = arm->point;
  if (parallel(w[3], w[4]) || parallel(w[4], w[5])) return std::nullopt;
  double dist = 0;
  const Vector3 c = closest_point(p[3], w[3], p[4], w[4], dist);
  if (dist > kMeet || (c - p[5]).cross(w[5]).norm() > kMeet) return std::nullopt;  // axes 4, 5, 6 do not meet
  if (!shoulder_and_elbow(*arm, c)) return std::nullopt;
  arm->kind = Analytic6RKind::SphericalWrist;
  arm->centre = c;
  arm->centre_tip = arm->tip_zero.actInv(c);
  arm->normal6 = w[5].unitOrthogonal();
  return arm;
}

std::optional<Analytic6RArm> detect_ur_arm(const Model& model, int tip_frame) {
  auto arm = read_chain(model, tip_frame);
  if (!arm) return std::nullopt;
  const auto& w = arm->axis;
  const auto& p = arm->point;
  if (!parallel(w[1], w[3]) || parallel(w[4], w[1]) || parallel(w[4], w[5])) return std::nullopt;
  double dist = 0;
  const Vector3 c = closest_point(p[4], w[4], p[5], w[5], dist);
  if (dist > kMeet) return std::nullopt;  // axes 5 and 6 do not meet
  if (!shoulder_and_elbow(*arm, p[3])) return std::nullopt;
  arm->kind = Analytic6RKind::UniversalRobots;
  arm->s4 = w[1].dot(w[3]) > 0 ? 1.0 : -1.0;
  arm->centre = c;
  arm->centre_tip = arm->tip_zero.actInv(c);
  arm->normal6 = w[5].unitOrthogonal();
  return arm;
}

std::optional<Analytic6RArm> detect_analytic_6r(const Model& model, int tip_frame) {
  if (auto arm = detect_spherical_wrist_arm(model, tip_frame)) return arm;
  return detect_ur_arm(model, tip_frame);
}

void set_chain_configuration(const Analytic6RArm& arm, const Vector6& chain, VectorRef q) noexcept {
  for (int k = 0; k < 6; ++k) q[arm.idx_q[k]] = chain[k];
}

namespace {

// Collects candidate solutions: limits, duplicates, order.
struct Collector {
  const Analytic6RArm& arm;
  const Vector6& seed;
  Analytic6RSolutions& out;
  bool any = false;  // a geometric solution existed (before the limits)

  void add(const Vector6& q_raw) noexcept {
    any = true;
    Vector6 q;
    for (int k = 0; k < 6; ++k) {
      // the 2 pi-equivalent nearest the seed, moved inside the limits when one is
      double a = q_raw[k];
      if (std::abs(seed[k] - a) > M_PI) a += 2 * M_PI * std::round((seed[k] - a) / (2 * M_PI));
      const double lo = arm.lower[k], hi = arm.upper[k];
      while (a > hi && a - 2 * M_PI >= lo - 1e-12) a -= 2 * M_PI;
      while (a < lo && a + 2 * M_PI <= hi + 1e-12) a += 2 * M_PI;
      if (a < lo - 1e-12 || a > hi + 1e-12) return;
      q[k] = std::clamp(a, lo, hi);
    }
    for (int i = 0; i < out.count; ++i)
      if ((out.q[i] - q).cwiseAbs().maxCoeff() < 1e-9) return;  // a double root
    if (out.count == 8) return;
    // insertion by distance to the seed
    const double dist = (q - seed).norm();
    int i = out.count++;
    for (; i > 0 && out.distance[i - 1] > dist; --i) {
      out.q[i] = out.q[i - 1];
      out.distance[i] = out.distance[i - 1];
    }
    out.q[i] = q;
    out.distance[i] = dist;
  }
};

// Roots of u . Rot(w, a) v = k; a free angle takes `free_value` and flags `singular`.
int angle_roots(const Vector3& u, const Vector3& w, const Vector3& v, double k, double free_value, bool& singular,
                Angle a[2]) noexcept {
  const int n = dot_rotation_roots(u, w, v, k, a);
  if (n >= 0) return n;
  singular = true;
  a[0] = Angle::of(free_value);
  return 1;
}

// Subproblem 1, or the free value (flagging `singular`) when every angle fits.
Angle angle_or_free(const Vector3& w, const Vector3& p, const Vector3& q, double free_value, bool& singular) noexcept {
  Angle a;
  if (subproblem1(w, p, q, a)) return a;
  singular = true;
  return Angle::of(free_value);
}

// Joints 2 and 3 as a planar 2R arm bring the arm's planar end point to `to` (same u-component):
// up to 2 pairs (q2, phi), phi the angle of joint 3 about +u.
int planar_2r(const Analytic6RArm& arm, const Vector3& to, Angle q2[2], Angle phi[2]) noexcept {
  const Vector3 d = to - arm.point[1];
  const Eigen::Vector2d dv(arm.plane_a.dot(d), arm.plane_b.dot(d));
  const Eigen::Vector2d &l2 = arm.link2, &l3 = arm.link3;
  const double n2 = l2.norm(), n3 = l3.norm(), nd = dv.norm();
  double c = (nd * nd - n2 * n2 - n3 * n3) / (2 * n2 * n3);
  if (std::abs(c) > 1.0 + 1e-9 || nd < 1e-12) return 0;
  c = std::clamp(c, -1.0, 1.0);
  const Angle g{std::acos(c), c, std::sqrt(1 - c * c)};
  const Angle beta{arm.elbow_beta, arm.elbow_cos, arm.elbow_sin};
  for (int k = 0; k < 2; ++k) {
    phi[k] = (k == 0 ? g : -g) + (-beta);
    const Eigen::Vector2d v(l2.x() + phi[k].c * l3.x() - phi[k].s * l3.y(), l2.y() + phi[k].s * l3.x() + phi[k].c * l3.y());
    const double n = v.norm() * nd;
    q2[k].c = v.dot(dv) / n;
    q2[k].s = (v.x() * dv.y() - v.y() * dv.x()) / n;
    q2[k].t = std::atan2(q2[k].s, q2[k].c);
  }
  return 2;
}

// Roots t1 = -q1 of  u . Rot(w1, -q1)(x_t - p1) = u . (x0 - p1): the point x (at x0 for q = 0, the
// wrist centre or Q) keeps its u-component under joints 2 to 6.
int joint1_roots(const Analytic6RArm& arm, const Vector3& xt, double seed_q1, bool& singular, Angle t1[2]) noexcept {
  const Vector3& u = arm.axis[1];
  return angle_roots(u, arm.axis[0], xt - arm.point[0], u.dot(arm.centre - arm.point[0]), -seed_q1, singular, t1);
}

void solve_spherical_wrist(const Analytic6RArm& arm, const SE3& target, Collector& col, bool& singular) noexcept {
  const auto& w = arm.axis;
  const auto& p = arm.point;
  const Vector3& u = w[1];
  const Vector3 wt = target.act(arm.centre_tip);
  const Matrix3 Rg = target.rotation * arm.tip_zero.rotation.transpose();
  const Vector3 Rg_n6 = Rg * arm.normal6;
  Angle t1[2];
  const int n1 = joint1_roots(arm, wt, col.seed[0], singular, t1);
  for (int i1 = 0; i1 < n1; ++i1) {
    const Angle q1 = -t1[i1];
    const Vector3 wb = p[0] + rotate(w[0], t1[i1], wt - p[0]);  // wrist centre with joint 1 undone
    Angle q2[2], phi[2];
    const int n2 = planar_2r(arm, wb, q2, phi);
    for (int i2 = 0; i2 < n2; ++i2) {
      const Matrix3 R123 = rotation(w[0], q1) * rotation(u, q2[i2] + phi[i2]);  // axes 2 and 3 parallel
      const Vector3 Rw6 = R123.transpose() * (Rg * w[5]), Rw_n6 = R123.transpose() * Rg_n6;
      Angle q5[2];
      const int n5 = angle_roots(w[3], w[4], w[5], w[3].dot(Rw6), col.seed[4], singular, q5);
      for (int i5 = 0; i5 < n5; ++i5) {
        // q4 from Rot(w4, q4) Rot(w5, q5) w6 = Rw w6 (free when axes 4 and 6 are aligned)
        const Angle q4 = angle_or_free(w[3], rotate(w[4], q5[i5], w[5]), Rw6, col.seed[3], singular);
        // q6 from Rot(w6, q6) n6 = R5^T R4^T Rw n6
        Angle q6;
        subproblem1(w[5], arm.normal6, rotate(w[4], -q5[i5], rotate(w[3], -q4, Rw_n6)), q6);
        Vector6 q;
        q << q1.t, q2[i2].t, arm.s3 * phi[i2].t, q4.t, q5[i5].t, q6.t;
        col.add(q);
      }
    }
  }
}

void solve_ur(const Analytic6RArm& arm, const SE3& target, Collector& col, bool& singular) noexcept {
  const auto& w = arm.axis;
  const auto& p = arm.point;
  const Vector3& u = w[1];
  const Vector3 qt = target.act(arm.centre_tip);
  const Matrix3 Rg = target.rotation * arm.tip_zero.rotation.transpose();
  Angle t1[2];
  const int n1 = joint1_roots(arm, qt, col.seed[0], singular, t1);
  for (int i1 = 0; i1 < n1; ++i1) {
    const Angle q1 = -t1[i1];
    const Matrix3 N = rotation(w[0], t1[i1]) * Rg;  // R1^T Rg = Rot(u, q234) R5 R6
    const Vector3 qb = p[0] + rotate(w[0], t1[i1], qt - p[0]);  // Q with joint 1 undone
    Angle q5[2];
    const int n5 = angle_roots(u, w[4], w[5], u.dot(N * w[5]), col.seed[4], singular, q5);
    for (int i5 = 0; i5 < n5; ++i5) {
      // q6 from Rot(w6, q6) N^T u = R5^T u (free when axis 6 is parallel to u)
      const Angle q6 = angle_or_free(w[5], N.transpose() * u, rotate(w[4], -q5[i5], u), col.seed[5], singular);
      // q234 from Rot(u, q234) a = N R6^T R5^T a
      Angle q234;
      subproblem1(u, arm.plane_a, N * rotate(w[5], -q6, rotate(w[4], -q5[i5], arm.plane_a)), q234);
      const Vector3 p4 = qb - rotate(u, q234, arm.centre - p[3]);
      Angle q2[2], phi[2];
      const int n2 = planar_2r(arm, p4, q2, phi);
      for (int i2 = 0; i2 < n2; ++i2) {
        Vector6 q;
        q << q1.t, q2[i2].t, arm.s3 * phi[i2].t, arm.s4 * (q234.t - q2[i2].t - phi[i2].t), q5[i5].t, q6.t;
        col.add(q);
      }
    }
  }
}

}  // namespace

void analytic_6r_ik(const Analytic6RArm& arm, const SE3& target, ConstVectorRef seed, Analytic6RSolutions& out) noexcept {
  out.count = 0;
  if (seed.size() != arm.nq || !seed.allFinite() || !target.rotation.allFinite() || !target.translation.allFinite()) {
    out.status = Analytic6RStatus::InvalidTarget;
    return;
  }
  Vector6 s;
  for (int k = 0; k < 6; ++k) s[k] = seed[arm.idx_q[k]];
  Collector col{arm, s, out};
  bool singular = false;
  if (arm.kind == Analytic6RKind::SphericalWrist) solve_spherical_wrist(arm, target, col, singular);
  else solve_ur(arm, target, col, singular);
  if (out.count > 0) out.status = singular ? Analytic6RStatus::Singular : Analytic6RStatus::Solved;
  else out.status = col.any ? Analytic6RStatus::OutOfLimits : Analytic6RStatus::Unreachable;
}

}  // namespace sinew
