// SPDX-License-Identifier: BSD-3-Clause
// Closed-form IK of planar 2R / 3R arms; equations in include/sinew/ik/planar_analytic.hpp.
#include "sinew/ik/planar_analytic.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/kinematics/forward.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

static_assert(static_cast<int>(JointType::RevoluteX) == 0 && static_cast<int>(JointType::RevoluteZ) == 2,
              "the x, y, z revolute joints are 0, 1, 2 in JointType (axis index)");
namespace {

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

std::optional<PlanarArm> detect_planar_arm(const Model& model, int tip_frame) {
  if (tip_frame < 0 || tip_frame >= model.nframes()) return std::nullopt;
  const std::vector<int>& chain = model.supports[model.frames[tip_frame].parent_joint];
  if (chain.size() < 2 || chain.size() > 3) return std::nullopt;
  Data d(model);
  forward_kinematics(model, d, neutral(model));
  const SE3 tip = update_frame_placement(model, d, tip_frame);
  PlanarArm arm;
  arm.dof = static_cast<int>(chain.size());
  arm.tip_frame = tip_frame;
  Vector3 n = Vector3::Zero();
  for (int k = 0; k < arm.dof; ++k) {
    const JointModel& j = model.joints[chain[k]];
    if (!is_revolute(j.type) || j.nq != 1) return std::nullopt;
    const Vector3 axis = d.oMi[chain[k]].rotation * (j.type == JointType::Revolute ? j.axis : Vector3::Unit(static_cast<int>(j.type) & 3));
    if (k == 0) n = axis;
    else if (n.cross(axis).norm() > 1e-9) return std::nullopt;  // not parallel
    arm.joints[k] = chain[k];
    arm.sign[k] = axis.dot(n) > 0 ? 1.0 : -1.0;
  }
  // plane frame: origin at joint 1, z = n, x towards joint 2 (or the tip)
  const Vector3 o = d.oMi[chain[0]].translation;
  auto point = [&](int k) { return k < arm.dof ? Vector3(d.oMi[chain[k]].translation) : Vector3(tip.translation); };
  for (int k = 1; k <= arm.dof; ++k)
    if (std::abs((point(k) - o).dot(n)) > 1e-9) return std::nullopt;  // out of the plane
  Vector3 x = point(1) - o;
  if (x.norm() < 1e-12) return std::nullopt;
  x.normalize();
  arm.plane = SE3((Matrix3() << x, n.cross(x), n).finished(), o);
  const Matrix3 R0 = arm.plane.rotation.transpose() * tip.rotation;
  arm.tip_zero_heading = std::atan2(R0(1, 0), R0(0, 0));
  for (int k = 0; k < arm.dof; ++k) {
    const Vector3 link = arm.plane.rotation.transpose() * (point(k + 1) - point(k));
    arm.length[k] = link.head<2>().norm();
    if (arm.length[k] < 1e-12) return std::nullopt;
    arm.zero_angle[k] = std::atan2(link.y(), link.x());
  }
  return arm;
}

PlanarSolutions planar_ik(const Model& model, const PlanarArm& arm, const SE3& target, ConstVectorRef seed) {
  PlanarSolutions out;
  const Vector3 p = arm.plane.actInv(target.translation);
  if (std::abs(p.z()) > 1e-9) return out;
  double x = p.x(), y = p.y();
  double heading = 0.0;
  if (arm.dof == 3) {
    // heading of the last link: the tip's x axis in the plane, offset by its angle at q = 0
    const Matrix3 R = arm.plane.rotation.transpose() * target.rotation;
    heading = arm.zero_angle[2] + (std::atan2(R(1, 0), R(0, 0)) - arm.tip_zero_heading);  // absolute angle of link 3
    x -= arm.length[2] * std::cos(heading);
    y -= arm.length[2] * std::sin(heading);
  }
  const double l1 = arm.length[0], l2 = arm.length[1];
  const double c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c2 < -1.0 - 1e-12 || c2 > 1.0 + 1e-12) return out;
  const double g = std::acos(std::clamp(c2, -1.0, 1.0));
  std::array<VectorX, 2> cand;
  int nc = 0;
  for (double elbow : {g, -g}) {
    if (nc == 1 && g < 1e-12) break;  // one solution at the workspace boundary
    const double b1 = std::atan2(y, x) - std::atan2(l2 * std::sin(elbow), l1 + l2 * std::cos(elbow));
    const double b[3] = {b1, b1 + elbow, heading};
    VectorX q = seed;
    bool ok = true;
    double prev = 0.0;
    for (int k = 0; k < arm.dof; ++k) {
      const double rel = b[k] - arm.zero_angle[k];  // sum of the joint angles up to k (signed)
      const JointModel& j = model.joints[arm.joints[k]];
      double qk = arm.sign[k] * wrap(rel - prev);
      prev = rel;
      // the equivalent angle (2 pi multiples) nearest the seed that respects the limits
      const double lo = model.lower_position_limit[j.idx_q], hi = model.upper_position_limit[j.idx_q];
      qk += 2 * M_PI * std::round((seed[j.idx_q] - qk) / (2 * M_PI));
      while (qk > hi && qk - 2 * M_PI >= lo) qk -= 2 * M_PI;
      while (qk < lo && qk + 2 * M_PI <= hi) qk += 2 * M_PI;
      if (qk < lo - 1e-12 || qk > hi + 1e-12) ok = false;
      q[j.idx_q] = qk;
    }
    if (ok) cand[nc++] = q;
  }
  if (nc == 2 && (cand[1] - seed).norm() < (cand[0] - seed).norm()) std::swap(cand[0], cand[1]);
  out.count = nc;
  for (int k = 0; k < nc; ++k) out.q[k] = cand[k];
  return out;
}

}  // namespace sinew
