// SPDX-License-Identifier: BSD-3-Clause
// The single-rigid-body model of the convex MPC, continuous and discretised (locomotion/convex_mpc.hpp;
// Di Carlo et al., IROS 2018, eqs. 16-17):
//   x = [Theta, p, omega, v],   x' = A x + B u + c,
//   A = [0 0 Rz^T 0; 0 0 0 I; 0 0 0 0; 0 0 0 0],   B_i = [0; 0; I_w^-1 [r_i]x; I / m],   c = [0; 0; 0; g]
// with Rz = Rz(psi) and I_w = Rz I Rz^T. A^2 = 0, so exp(A t) = I + A t and the zero-order hold is
//   Ad = I + dt A,   [Bd d] = int_0^dt exp(A s) ds [B c] = (dt I + dt^2/2 A) [B c].
#include <Eigen/Cholesky>

#include "sinew/locomotion/convex_mpc.hpp"

namespace sinew::locomotion {

namespace {
Matrix3 skew(const Vector3& r) {
  Matrix3 S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}
}  // namespace

void srb_continuous_model(double mass, const Matrix3& inertia, double yaw, const Matrix3X& r, double gravity, Matrix12& A,
                          Matrix12X& B, Vector12& c) {
  const Matrix3 Rz = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  const Matrix3 Iw_inv = Rz * inertia.inverse() * Rz.transpose();
  A.setZero();
  A.block<3, 3>(0, 6) = Rz.transpose();
  A.block<3, 3>(3, 9).setIdentity();
  const int nf = static_cast<int>(r.cols());
  B.setZero(12, 3 * nf);
  for (int i = 0; i < nf; ++i) {
    B.block<3, 3>(6, 3 * i) = Iw_inv * skew(r.col(i));
    B.block<3, 3>(9, 3 * i) = Matrix3::Identity() / mass;
  }
  c.setZero();
  c(11) = -gravity;
}

void srb_discrete_model(double mass, const Matrix3& inertia, double yaw, const Matrix3X& r, double gravity, double dt,
                        Matrix12& Ad, Matrix12X& Bd, Vector12& d) {
  Matrix12 A;
  Matrix12X B;
  Vector12 c;
  srb_continuous_model(mass, inertia, yaw, r, gravity, A, B, c);
  const Matrix12 Phi = dt * Matrix12::Identity() + 0.5 * dt * dt * A;  // int_0^dt (I + A s) ds
  Ad = Matrix12::Identity() + dt * A;
  Bd = Phi * B;
  d = Phi * c;
}

}  // namespace sinew::locomotion
