// SPDX-License-Identifier: BSD-3-Clause
// Modal critical damping; equations in include/sinew/control/critical_damping.hpp.
#include "sinew/control/critical_damping.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "sinew/error.hpp"

namespace sinew::control {
namespace {

// Fixed-size matrices keep Eigen's decompositions on the stack.
template <class Mat>
bool modal_damping(const Mat& M, const Mat& K, double zeta, Mat& D) {
  if (!(zeta >= 0)) return false;
  const Eigen::LLT<Mat> llt(M);
  if (llt.info() != Eigen::Success) return false;
  const Mat L = llt.matrixL();
  // S = L^-1 K L^-T, symmetrised against rounding
  Mat S = llt.matrixL().solve(K);
  S = llt.matrixL().solve(Mat(S.transpose()));
  S = 0.5 * (S + S.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Mat> eig(S);
  if (eig.info() != Eigen::Success) return false;
  const auto w = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Mat LV = L * eig.eigenvectors();
  D.noalias() = (2.0 * zeta) * LV * w.asDiagonal() * LV.transpose();
  return true;
}

}  // namespace

bool critical_damping(const Matrix6& M, const Matrix6& K, double zeta, Matrix6& D) noexcept {
  return modal_damping(M, K, zeta, D);
}

MatrixX critical_damping(const MatrixX& M, const MatrixX& K, double zeta) {
  if (M.rows() != M.cols() || K.rows() != M.rows() || K.cols() != M.cols())
    throw ArgumentError("critical_damping: M and K must be square and of the same size");
  MatrixX D(M.rows(), M.cols());
  if (!modal_damping(M, K, zeta, D))
    throw ArgumentError("critical_damping: M must be symmetric positive definite and zeta >= 0");
  return D;
}

}  // namespace sinew::control
