// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Per-joint kernels shared by the kinematics algorithms (internal header): the joint transform
// liMi = placement * X_J(q), the joint velocity S qd and the columns of S. One switch per call.
#include <algorithm>
#include <cmath>

#include "sincos.hpp"
#include "sinew/model/model.hpp"

namespace sinew::detail {

#define SINEW_ALWAYS_INLINE inline __attribute__((always_inline))

SINEW_ALWAYS_INLINE void sin_cos(double x, double& s, double& c) { fast_sincos(x, s, c); }

// The kernels index an axis by the joint type: RevoluteX, Y, Z are 0, 1, 2 and PrismaticX, Y, Z
// are 4, 5, 6 (axis_of gives 0, 1, 2 for both).
static_assert(static_cast<int>(JointType::RevoluteX) == 0 && static_cast<int>(JointType::RevoluteY) == 1 &&
              static_cast<int>(JointType::RevoluteZ) == 2 && static_cast<int>(JointType::PrismaticX) == 4 &&
              static_cast<int>(JointType::PrismaticY) == 5 && static_cast<int>(JointType::PrismaticZ) == 6,
              "joint_kernels.hpp computes axis indices from the JointType order");
/// 0, 1, 2 for the x, y, z variants of a revolute or prismatic joint.
constexpr int axis_of(JointType t) { return static_cast<int>(t) & 3; }

/// Sets a Jacobian-shaped output to zero (Eigen zeroes a Ref<MatrixX> column by column).
template <class Mat>
inline void set_zero(Mat& J) {
  if (J.outerStride() == J.rows()) std::fill(J.data(), J.data() + J.size(), 0.0);
  else J.setZero();
}

/// R = P * Rot(axis k, angle) for k in {x, y, z}, writing only what changes.
inline void rotate_columns(const Matrix3& P, int k, double s, double c, Matrix3& R) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  R.col(k) = P.col(k);
  R.col(a) = c * P.col(a) + s * P.col(b);
  R.col(b) = c * P.col(b) - s * P.col(a);
}

SINEW_ALWAYS_INLINE void joint_transform(const JointModel& j, const double* q, SE3& liMi) {
  const Matrix3& P = j.placement.rotation;
  const Vector3& t = j.placement.translation;
  switch (j.type) {
    case JointType::RevoluteX:
    case JointType::RevoluteY:
    case JointType::RevoluteZ: {
      double s, c;
      sin_cos(q[0], s, c);
      rotate_columns(P, axis_of(j.type), s, c, liMi.rotation);
      liMi.translation = t;
      break;
    }
    case JointType::Revolute: {
      double s, c;
      sin_cos(q[0], s, c);
      const Vector3& u = j.axis;
      Matrix3 K;
      K << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
      liMi.rotation.noalias() = P * (Matrix3::Identity() + s * K + (1 - c) * K * K);
      liMi.translation = t;
      break;
    }
    case JointType::PrismaticX:
    case JointType::PrismaticY:
    case JointType::PrismaticZ:
      liMi.rotation = P;
      liMi.translation = t + q[0] * P.col(axis_of(j.type));
      break;
    case JointType::Prismatic:
      liMi.rotation = P;
      liMi.translation = t + q[0] * (P * j.axis);
      break;
    case JointType::Spherical:
      liMi.rotation.noalias() = P * Quaternion(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
      liMi.translation = t;
      break;
    case JointType::FreeFlyer:
      liMi.rotation.noalias() = P * Quaternion(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
      liMi.translation = t + P * Vector3(q[0], q[1], q[2]);
      break;
    case JointType::Planar: {
      double s, c;
      sin_cos(q[2], s, c);
      rotate_columns(P, 2, s, c, liMi.rotation);
      liMi.translation = t + q[0] * P.col(0) + q[1] * P.col(1);
      break;
    }
    case JointType::Universe: liMi = SE3::Identity(); break;
  }
}

/// Adds S * x (x has nv_j entries) to the motion m, in the joint frame.
SINEW_ALWAYS_INLINE void add_subspace_motion(const JointModel& j, const double* x, Motion& m) {
  switch (j.type) {
    case JointType::RevoluteX:
    case JointType::RevoluteY:
    case JointType::RevoluteZ: m.angular[axis_of(j.type)] += x[0]; break;
    case JointType::Revolute: m.angular += x[0] * j.axis; break;
    case JointType::PrismaticX:
    case JointType::PrismaticY:
    case JointType::PrismaticZ: m.linear[axis_of(j.type)] += x[0]; break;
    case JointType::Prismatic: m.linear += x[0] * j.axis; break;
    case JointType::Spherical: m.angular += Vector3(x[0], x[1], x[2]); break;
    case JointType::FreeFlyer:
      m.linear += Vector3(x[0], x[1], x[2]);
      m.angular += Vector3(x[3], x[4], x[5]);
      break;
    case JointType::Planar:
      m.linear.x() += x[0];
      m.linear.y() += x[1];
      m.angular.z() += x[2];
      break;
    case JointType::Universe: break;
  }
}

/// out = S^T f (nv_j entries): the part of a joint-frame force the joint's motion works against.
SINEW_ALWAYS_INLINE void subspace_transpose(const JointModel& j, const Force& f, double* out) {
  switch (j.type) {
    case JointType::RevoluteX:
    case JointType::RevoluteY:
    case JointType::RevoluteZ: out[0] = f.angular[axis_of(j.type)]; break;
    case JointType::Revolute: out[0] = j.axis.dot(f.angular); break;
    case JointType::PrismaticX:
    case JointType::PrismaticY:
    case JointType::PrismaticZ: out[0] = f.linear[axis_of(j.type)]; break;
    case JointType::Prismatic: out[0] = j.axis.dot(f.linear); break;
    case JointType::Spherical:
      out[0] = f.angular.x();
      out[1] = f.angular.y();
      out[2] = f.angular.z();
      break;
    case JointType::FreeFlyer:
      for (int k = 0; k < 3; ++k) {
        out[k] = f.linear[k];
        out[k + 3] = f.angular[k];
      }
      break;
    case JointType::Planar:
      out[0] = f.linear.x();
      out[1] = f.linear.y();
      out[2] = f.angular.z();
      break;
    case JointType::Universe: break;
  }
}

/// Row index in a [linear; angular] 6-vector of the single nonzero of S for axis-aligned 1-dof
/// joints, -1 otherwise.
inline int subspace_index(JointType t) {
  switch (t) {
    case JointType::RevoluteX:
    case JointType::RevoluteY:
    case JointType::RevoluteZ: return 3 + static_cast<int>(t);
    case JointType::PrismaticX:
    case JointType::PrismaticY:
    case JointType::PrismaticZ: return static_cast<int>(t) - 4;
    default: return -1;
  }
}

/// S * x as a motion.
inline Motion subspace_motion(const JointModel& j, const double* x) {
  Motion m;
  add_subspace_motion(j, x, m);
  return m;
}

/// Velocity recursion of one joint: v_i = liMi^-1 v_parent + S qd_i (v_parent null at a root).
/// Returns the joint velocity S qd_i, which the acceleration terms need.
SINEW_ALWAYS_INLINE Motion velocity_step(const JointModel& j, const SE3& liMi, const Motion* v_parent, const double* v,
                                         Motion& vi) {
  const Motion vJ = subspace_motion(j, v + j.idx_v);
  if (v_parent == nullptr) vi = vJ;
  else {
    vi = liMi.actInv(*v_parent);
    vi += vJ;
  }
  return vJ;
}

/// Column k of S in the joint frame.
inline Motion subspace_column(const JointModel& j, int k) {
  double e[6] = {0, 0, 0, 0, 0, 0};
  e[k] = 1.0;
  return subspace_motion(j, e);
}

/// WORLD Jacobian columns of joint j placed at oMi, written to J(:, idx_v .. idx_v + nv).
template <class Mat>
inline void world_columns(const JointModel& j, const SE3& oMi, Mat& J) {
  if (is_revolute(j.type)) {
    const Vector3 w = j.type == JointType::Revolute ? Vector3(oMi.rotation * j.axis)
                                                    : Vector3(oMi.rotation.col(axis_of(j.type)));
    J.template block<3, 1>(0, j.idx_v) = oMi.translation.cross(w);
    J.template block<3, 1>(3, j.idx_v) = w;
    return;
  }
  for (int k = 0; k < j.nv; ++k) {
    const Motion m = oMi.act(subspace_column(j, k));
    J.template block<3, 1>(0, j.idx_v + k) = m.linear;
    J.template block<3, 1>(3, j.idx_v + k) = m.angular;
  }
}

/// Converts one WORLD Jacobian column (in place) to the frame convention for a frame at oMf.
template <class Col>
inline void world_column_to(ReferenceFrame rf, const SE3& oMf, Col&& col) {
  if (rf == ReferenceFrame::World) return;
  const Vector3 w = col.template tail<3>();
  Vector3 v = col.template head<3>() - oMf.translation.cross(w);  // velocity of the frame origin
  if (rf == ReferenceFrame::Local) {
    col.template head<3>() = oMf.rotation.transpose() * v;
    col.template tail<3>() = oMf.rotation.transpose() * w;
  } else {
    col.template head<3>() = v;
  }
}

}  // namespace sinew::detail
