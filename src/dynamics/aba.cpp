// SPDX-License-Identifier: BSD-3-Clause
// Articulated-body algorithm; equations in include/sinew/dynamics/aba.hpp (Featherstone 2008, table 7.1).
#include "sinew/dynamics/aba.hpp"

#include <limits>

#include "../kinematics/joint_kernels.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "spatial_matrix.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {
namespace {

using Matrix6N = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using MatrixNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using VectorN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

Matrix6N subspace_matrix(const JointModel& j) {
  Matrix6N S(6, j.nv);
  for (int k = 0; k < j.nv; ++k) S.col(k) = detail::subspace_column(j, k).vector();
  return S;
}

template <bool kExt>
void aba_impl(const Model& model, Data& data, const double* q, const double* v, const double* tau,
              const std::vector<Force>* f_ext) noexcept {
  const int n = model.njoints();
  const OriginInertia* const inertias = model.origin_inertias.data();  // hoisted, as in rnea.cpp
  for (int i = 1; i < n; ++i) {
    const JointModel& j = model.joints[i];
    SE3& liMi = data.liMi[i];
    detail::joint_transform(j, q + j.idx_q, liMi);
    data.oMi[i] = j.parent == 0 ? liMi : data.oMi[j.parent] * liMi;
    Motion& vi = data.v[i];
    const Motion vJ = detail::velocity_step(j, liMi, j.parent == 0 ? nullptr : &data.v[j.parent], v, vi);
    data.c[i] = vi.cross(vJ);
    const OriginInertia& I = inertias[i];
    data.Yaba[i] = I.matrix();
    data.pA[i] = vi.cross(I * vi);
    if constexpr (kExt) data.pA[i] = data.pA[i] - (*f_ext)[i];
  }
  for (int i = n - 1; i >= 1; --i) {
    const JointModel& j = model.joints[i];
    const Matrix6& IA = data.Yaba[i];
    const Vector6 pA = data.pA[i].vector();
    const int iv = j.idx_v;
    Matrix6 Ia;
    Vector6 pa;
    const int k = detail::subspace_index(j.type);
    if (j.nv == 1) {
      Vector6 s;
      double u;
      if (k >= 0) {
        s.setZero();
        s[k] = 1.0;
        data.U.col(iv) = IA.col(k);
        u = tau[iv] - pA[k];
      } else {
        s = detail::subspace_column(j, 0).vector();
        data.U.col(iv).noalias() = IA * s;
        u = tau[iv] - s.dot(pA);
      }
      const auto Ucol = data.U.col(iv);
      const double D = s.dot(Ucol) + model.armature[iv];
      const double Dinv = 1.0 / D;
      data.Dinv[i](0, 0) = Dinv;
      data.u[iv] = u;
      if (j.parent == 0) continue;
      Ia.noalias() = IA - (Dinv * Ucol) * Ucol.transpose();
      pa.noalias() = pA + Ia * data.c[i].vector() + (Dinv * u) * Ucol;
    } else {
      const Matrix6N S = subspace_matrix(j);
      const Matrix6N Uj = IA * S;
      MatrixNN D = S.transpose() * Uj;
      D.diagonal() += model.armature.segment(iv, j.nv);
      const MatrixNN Dinv = D.inverse();
      const VectorN u = Eigen::Map<const VectorN>(tau + iv, j.nv) - S.transpose() * pA;
      data.U.middleCols(iv, j.nv) = Uj;
      data.Dinv[i].topLeftCorner(j.nv, j.nv) = Dinv;
      data.u.segment(iv, j.nv) = u;
      if (j.parent == 0) continue;
      Ia.noalias() = IA - Uj * Dinv * Uj.transpose();
      pa.noalias() = pA + Ia * data.c[i].vector() + Uj * (Dinv * u);
    }
    detail::add_transformed_inertia(data.liMi[i], Ia, data.Yaba[j.parent]);
    data.pA[j.parent] += data.liMi[i].act(Force(pa));
  }
  const Motion minus_g = -model.gravity;
  for (int i = 1; i < n; ++i) {
    const JointModel& j = model.joints[i];
    Motion& ai = data.a[i];
    ai = data.liMi[i].actInv(j.parent == 0 ? minus_g : data.a[j.parent]);
    ai += data.c[i];
    const Vector6 a6 = ai.vector();
    const int iv = j.idx_v;
    if (j.nv == 1) {
      data.ddq[iv] = data.Dinv[i](0, 0) * (data.u[iv] - data.U.col(iv).dot(a6));
    } else {
      const VectorN r = data.u.segment(iv, j.nv) - data.U.middleCols(iv, j.nv).transpose() * a6;
      data.ddq.segment(iv, j.nv).noalias() = data.Dinv[i].topLeftCorner(j.nv, j.nv) * r;
    }
    detail::add_subspace_motion(j, data.ddq.data() + iv, ai);
  }
}

}  // namespace

const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept {
  SINEW_CHECK_STATE(model, data, q, v, tau);
  aba_impl<false>(model, data, q.data(), v.data(), tau.data(), nullptr);
  return data.ddq;
}

const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   const std::vector<Force>& f_ext) noexcept {
  aba_impl<true>(model, data, q.data(), v.data(), tau.data(), &f_ext);
  return data.ddq;
}

bool forward_dynamics_crba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept {
  nonlinear_effects(model, data, q, v);
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) {
    data.ddq.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  data.ddq = tau - data.nle;
  solve_mass_matrix(model, data, data.ddq);
  return true;
}

}  // namespace sinew
