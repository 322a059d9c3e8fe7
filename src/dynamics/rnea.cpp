// SPDX-License-Identifier: BSD-3-Clause
// Recursive Newton-Euler algorithm; equations in include/sinew/dynamics/rnea.hpp
// (Featherstone 2008, table 5.1). One forward and one backward pass over the tree.
#include "sinew/dynamics/rnea.hpp"

#include "../kinematics/joint_kernels.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {
namespace {

enum Terms : unsigned { kVel = 1, kAcc = 2, kExt = 4 };

// The recursion, with the terms known to be zero left out at compile time.
template <unsigned T>
void rnea_impl(const Model& model, Data& data, const double* q, const double* v, const double* a,
               const std::vector<Force>* f_ext, VectorX& tau) noexcept {
  const int n = model.njoints();
  const Motion minus_g = -model.gravity;
  // Read through a local pointer: the stores into Data below could alias the vector's own pointer
  // for all the compiler knows, and reloading it for every body made nonlinear_effects 1.2-1.4x slower.
  const OriginInertia* const inertias = model.origin_inertias.data();
  for (int i = 1; i < n; ++i) {
    const JointModel& j = model.joints[i];
    SE3& liMi = data.liMi[i];
    detail::joint_transform(j, q + j.idx_q, liMi);
    data.oMi[i] = j.parent == 0 ? liMi : data.oMi[j.parent] * liMi;
    Motion& ai = data.a[i];
    ai = liMi.actInv(j.parent == 0 ? minus_g : data.a[j.parent]);
    if constexpr ((T & kAcc) != 0) detail::add_subspace_motion(j, a + j.idx_v, ai);
    const OriginInertia& I = inertias[i];
    if constexpr ((T & kVel) != 0) {
      Motion& vi = data.v[i];
      const Motion vJ = detail::velocity_step(j, liMi, j.parent == 0 ? nullptr : &data.v[j.parent], v, vi);
      ai += vi.cross(vJ);
      data.f[i] = I * ai;
      data.f[i] += vi.cross(I * vi);
    } else {
      data.v[i] = Motion();
      data.f[i] = I * ai;
    }
    if constexpr ((T & kExt) != 0) data.f[i] = data.f[i] - (*f_ext)[i];
  }
  for (int i = n - 1; i >= 1; --i) {
    const JointModel& j = model.joints[i];
    detail::subspace_transpose(j, data.f[i], tau.data() + j.idx_v);
    if (j.parent != 0) data.f[j.parent] += data.liMi[i].act(data.f[i]);
  }
  if constexpr ((T & kAcc) != 0) {
    for (int k = 0; k < model.nv; ++k) tau[k] += model.armature[k] * a[k];
  }
}

}  // namespace

const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) noexcept {
  SINEW_CHECK_STATE(model, data, q, v, a);
  rnea_impl<kVel | kAcc>(model, data, q.data(), v.data(), a.data(), nullptr, data.tau);
  return data.tau;
}

const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const std::vector<Force>& f_ext) noexcept {
  SINEW_CHECK_STATE(model, data, q, v, a);
  SINEW_DEBUG_CHECK(static_cast<int>(f_ext.size()) == model.njoints(), "rnea: f_ext needs njoints entries");
  rnea_impl<kVel | kAcc | kExt>(model, data, q.data(), v.data(), a.data(), &f_ext, data.tau);
  return data.tau;
}

const VectorX& nonlinear_effects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  SINEW_CHECK_STATE(model, data, q, v);
  rnea_impl<kVel>(model, data, q.data(), v.data(), nullptr, nullptr, data.nle);
  return data.nle;
}

const VectorX& generalized_gravity(const Model& model, Data& data, ConstVectorRef q) noexcept {
  SINEW_CHECK_STATE(model, data, q);
  rnea_impl<0>(model, data, q.data(), nullptr, nullptr, nullptr, data.g);
  return data.g;
}

const VectorX& static_torque(const Model& model, Data& data, ConstVectorRef q, const std::vector<Force>& f_ext) noexcept {
  rnea_impl<kExt>(model, data, q.data(), nullptr, nullptr, &f_ext, data.tau);
  return data.tau;
}

}  // namespace sinew
