// SPDX-License-Identifier: BSD-3-Clause
// Oracle: sinew Jacobians against central finite differences of its own forward kinematics, the
// configuration moving only through sinew::integrate (so free-flyer models are covered too).
//
// For dof k and q(+-) = integrate(q, +-eps e_k), with M = oMf(q):
//   LOCAL  column k ~ [log6(M^-1 oMf(q+)) - log6(M^-1 oMf(q-))] / 2 eps
//   WORLD  column k ~ [log6(oMf(q+) M^-1) - log6(oMf(q-) M^-1)] / 2 eps
//   LWA    column k ~ [p(q+) - p(q-);  log3(R(q+) R^T) - log3(R(q-) R^T)] / 2 eps
//   Jcom   column k ~ [com(q+) - com(q-)] / 2 eps
//   dJ(q, v)         ~ [J(integrate(q, eps v)) - J(integrate(q, -eps v))] / 2 eps
// The truncation error is O(eps^2) and the rounding error O(1e-16 / eps), about 1e-10 here.
#include <gtest/gtest.h>

#include <cstdint>

#include "oracle_common.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::oracle {
namespace {

constexpr int kConfigs = 10;
constexpr double kEps = 1e-6;
constexpr double kTol = 1e-7;  // absolute, on Jacobian entries of order 1

class FdOracle : public testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override { model_ = load_case(GetParam()); }
  Model model_;
};

void fk_frames(const Model& model, Data& d, const VectorX& q) {
  forward_kinematics(model, d, q);
  update_frame_placements(model, d);
}

TEST_P(FdOracle, FrameJacobiansMatchCentralDifferences) {
  const Model& m = model_;
  Data data(m), dp(m), dm(m);
  const int nf = m.nframes(), nv = m.nv;
  ASSERT_GT(nv, 0);
  std::vector<Matrix6X> fd_local(nf, Matrix6X(6, nv)), fd_world(nf, Matrix6X(6, nv)), fd_lwa(nf, Matrix6X(6, nv));
  Matrix3X fd_com(3, nv);
  Matrix6X J(6, nv);
  MaxError e_local{"frame Jacobian LOCAL vs FD"}, e_world{"frame Jacobian WORLD vs FD"},
      e_lwa{"frame Jacobian LWA vs FD"}, e_com{"Jcom vs FD"};
  std::uint64_t seed = 4242;
  VectorX q(m.nq), qp(m.nq), qm(m.nq), dv = VectorX::Zero(nv);
  for (int s = 0; s < kConfigs; ++s) {
    sample_configuration(m, seed, q);
    for (int k = 0; k < nv; ++k) {
      dv.setZero();
      dv[k] = kEps;
      integrate(m, q, dv, qp);
      integrate(m, q, -dv, qm);
      fk_frames(m, dp, qp);
      fk_frames(m, dm, qm);
      fk_frames(m, data, q);
      for (int f = 0; f < nf; ++f) {
        const SE3& M = data.oMf[f];
        const SE3& Mp = dp.oMf[f];
        const SE3& Mn = dm.oMf[f];
        fd_local[f].col(k) = (log6(M.actInv(Mp)).vector() - log6(M.actInv(Mn)).vector()) / (2 * kEps);
        fd_world[f].col(k) = (log6(Mp * M.inverse()).vector() - log6(Mn * M.inverse()).vector()) / (2 * kEps);
        fd_lwa[f].col(k).head<3>() = (Mp.translation - Mn.translation) / (2 * kEps);
        fd_lwa[f].col(k).tail<3>() =
            (log3(Mp.rotation * M.rotation.transpose()) - log3(Mn.rotation * M.rotation.transpose())) / (2 * kEps);
      }
      fd_com.col(k) = (center_of_mass(m, dp, qp) - center_of_mass(m, dm, qm)) / (2 * kEps);
    }
    compute_joint_jacobians(m, data, q);
    update_frame_placements(m, data);
    for (int f = 0; f < nf; ++f) {
      const std::string& name = m.frames[f].name;
      frame_jacobian(m, data, f, ReferenceFrame::Local, J);
      e_local.update(max_abs_diff(J, fd_local[f]));
      ASSERT_LE(max_abs_diff(J, fd_local[f]), kTol) << "LOCAL, frame '" << name << "', sample " << s << "\nsinew\n"
                                                    << J << "\nFD\n" << fd_local[f];
      frame_jacobian(m, data, f, ReferenceFrame::World, J);
      e_world.update(max_abs_diff(J, fd_world[f]));
      ASSERT_LE(max_abs_diff(J, fd_world[f]), kTol) << "WORLD, frame '" << name << "', sample " << s << "\nsinew\n"
                                                    << J << "\nFD\n" << fd_world[f];
      frame_jacobian(m, data, f, ReferenceFrame::LocalWorldAligned, J);
      e_lwa.update(max_abs_diff(J, fd_lwa[f]));
      ASSERT_LE(max_abs_diff(J, fd_lwa[f]), kTol) << "LWA, frame '" << name << "', sample " << s << "\nsinew\n"
                                                  << J << "\nFD\n" << fd_lwa[f];
    }
    const Matrix3X& Jc = jacobian_center_of_mass(m, data, q);
    e_com.update(max_abs_diff(Jc, fd_com));
    ASSERT_LE(max_abs_diff(Jc, fd_com), kTol) << "Jcom, sample " << s << "\nsinew\n" << Jc << "\nFD\n" << fd_com;
  }
  for (const MaxError* e : {&e_local, &e_world, &e_lwa, &e_com}) e->print(GetParam().label());
}

TEST_P(FdOracle, JacobianTimeVariationMatchesCentralDifferences) {
  const Model& m = model_;
  Data data(m), dp(m), dm(m);
  const int nv = m.nv;
  Matrix6X dJ(6, nv), Jp(6, nv), Jm(6, nv);
  MaxError err{"frame dJ/dt (all rf) vs FD"};
  std::uint64_t seed = 9191;
  VectorX q(m.nq), qp(m.nq), qm(m.nq), v(nv);
  for (int s = 0; s < kConfigs; ++s) {
    sample_configuration(m, seed, q);
    for (int k = 0; k < nv; ++k) v[k] = 2 * uniform01(seed) - 1;
    integrate(m, q, kEps * v, qp);
    integrate(m, q, -kEps * v, qm);
    compute_joint_jacobians_time_variation(m, data, q, v);
    compute_joint_jacobians(m, dp, qp);
    compute_joint_jacobians(m, dm, qm);
    for (int f = 0; f < m.nframes(); ++f) {
      if (m.frames[f].type != FrameType::Body) continue;
      for (ReferenceFrame rf : {ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned}) {
        frame_jacobian_time_variation(m, data, f, rf, dJ);
        frame_jacobian(m, dp, f, rf, Jp);
        frame_jacobian(m, dm, f, rf, Jm);
        const Matrix6X fd = (Jp - Jm) / (2 * kEps);
        const double e = max_abs_diff(dJ, fd);
        err.update(e);
        ASSERT_LE(e, kTol) << "frame '" << m.frames[f].name << "', rf " << static_cast<int>(rf) << ", sample " << s
                           << "\nsinew\n" << dJ << "\nFD\n" << fd;
      }
    }
  }
  err.print(GetParam().label());
}

INSTANTIATE_TEST_SUITE_P(oracle_fd, FdOracle, testing::ValuesIn(all_model_cases()),
                         [](const testing::TestParamInfo<ModelCase>& i) { return i.param.label(); });

}  // namespace
}  // namespace sinew::oracle
