// SPDX-License-Identifier: BSD-3-Clause
// sinew's timed calls for the kinematics benchmark (rows in kin_bench.hpp).
#include "kin_sinew.hpp"

#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/data.hpp"

namespace sinew::bench {
namespace {

struct State {
  std::shared_ptr<const Model> model;
  Data data;
  int ee = 0;
  std::vector<VectorX> q, v, a;
  Matrix6X J;
  std::size_t i = 0;

  State(std::shared_ptr<const Model> m, int frame, const Samples& s) : model(std::move(m)), data(*model), ee(frame) {
    for (int k = 0; k < s.count; ++k) {
      q.push_back(Eigen::Map<const VectorX>(s.q.data() + std::size_t(k) * s.nq, s.nq));
      v.push_back(Eigen::Map<const VectorX>(s.v.data() + std::size_t(k) * s.nv, s.nv));
      a.push_back(Eigen::Map<const VectorX>(s.a.data() + std::size_t(k) * s.nv, s.nv));
    }
    J = Matrix6X::Zero(6, model->nv);
  }
};

// ---- the timed calls: one noinline wrapper each, the sample by reference --------------------

SINEW_BENCH_NOINLINE void call_fk_placements(const Model& m, Data& d, const VectorX& q, int ee) {
  forward_kinematics(m, d, q);
  update_frame_placement(m, d, ee);
}
SINEW_BENCH_NOINLINE void call_fk_vel_acc(const Model& m, Data& d, const VectorX& q, const VectorX& v,
                                          const VectorX& a) {
  forward_kinematics(m, d, q, v, a);
}
SINEW_BENCH_NOINLINE void call_joint_jacobians(const Model& m, Data& d, const VectorX& q) {
  compute_joint_jacobians(m, d, q);
}
SINEW_BENCH_NOINLINE void call_frame_jacobian(const Model& m, Data& d, const VectorX& q, int ee, Matrix6X& J) {
  compute_joint_jacobians(m, d, q);
  frame_jacobian(m, d, ee, ReferenceFrame::LocalWorldAligned, J);
}
SINEW_BENCH_NOINLINE void call_frame_jacobian_chain(const Model& m, Data& d, const VectorX& q, int ee, Matrix6X& J) {
  compute_frame_jacobian(m, d, q, ee, ReferenceFrame::LocalWorldAligned, J);
}
SINEW_BENCH_NOINLINE void call_com_jacobian(const Model& m, Data& d, const VectorX& q) {
  jacobian_center_of_mass(m, d, q);
}

}  // namespace

LibraryCases make_sinew_cases(std::shared_ptr<const Model> model, int ee, std::shared_ptr<const Samples> samples) {
  LibraryCases out;
  auto make_state = [&] { return std::make_shared<State>(model, ee, *samples); };
  auto add = [&](const char* name, auto f) { out.cases.push_back({name, Library::Sinew, batch(make_state(), f)}); };
  add("fk_placements", [](State& s, std::size_t i) { call_fk_placements(*s.model, s.data, s.q[i], s.ee); });
  add("fk_vel_acc", [](State& s, std::size_t i) { call_fk_vel_acc(*s.model, s.data, s.q[i], s.v[i], s.a[i]); });
  add("joint_jacobians", [](State& s, std::size_t i) { call_joint_jacobians(*s.model, s.data, s.q[i]); });
  add("frame_jacobian", [](State& s, std::size_t i) { call_frame_jacobian(*s.model, s.data, s.q[i], s.ee, s.J); });
  add("frame_jacobian_chain",
      [](State& s, std::size_t i) { call_frame_jacobian_chain(*s.model, s.data, s.q[i], s.ee, s.J); });
  add("com_jacobian", [](State& s, std::size_t i) { call_com_jacobian(*s.model, s.data, s.q[i]); });

  auto st = make_state();
  out.check = [st](int k) {
    const Model& m = *st->model;
    CheckValues c;
    const SE3& oMf = (forward_kinematics(m, st->data, st->q[k]), update_frame_placement(m, st->data, st->ee));
    for (int r = 0; r < 3; ++r) c.ee_position[r] = oMf.translation[r];
    call_frame_jacobian(m, st->data, st->q[k], st->ee, st->J);
    c.J.assign(st->J.data(), st->J.data() + st->J.size());
    st->J.setConstant(7.0);  // compute_frame_jacobian must overwrite every entry
    call_frame_jacobian_chain(m, st->data, st->q[k], st->ee, st->J);
    c.J_chain.assign(st->J.data(), st->J.data() + st->J.size());
    const Matrix3X& Jc = jacobian_center_of_mass(m, st->data, st->q[k]);
    c.Jcom.assign(Jc.data(), Jc.data() + Jc.size());
    c.has_dof.assign(m.nv, true);
    return c;
  };
  return out;
}

}  // namespace sinew::bench
