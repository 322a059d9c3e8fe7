// SPDX-License-Identifier: BSD-3-Clause
// MuJoCo's timed calls for the dynamics benchmark (C API only; rows in dyn_bench.hpp). The model,
// the joint correspondence and the qpos samples are the kinematics benchmark's
// (load_mujoco_bench_model). Velocities and forces are converted to MuJoCo's free-joint convention
// before timing: qvel = T v with T = diag(R, 1, ...) on the free joint (MuJoCo's linear velocity is in
// world axes, sinew's in body axes), qacc = T a + [R (w x v_lin); 0], qfrc_applied = T^-T tau.
// Every call copies the sample into mjData first, as in the anchors.
#include <mujoco/mujoco.h>

#include <cstring>

#include "dyn_cases.hpp"
#include "mujoco_bench_model.hpp"

namespace sinew::bench {
namespace {

struct Shared : MujocoBenchModel {
  std::vector<std::vector<mjtNum>> qvel, qacc, qfrc;  ///< per sample, MuJoCo's convention
  std::vector<std::vector<mjtNum>> T, Tdv;            ///< per sample: qvel = T v (nv x nv row-major), Tdot v
};

struct State {
  std::shared_ptr<const Shared> shared;
  std::unique_ptr<mjData, MjDataDeleter> data;
  std::vector<mjtNum> res, M, x;
  std::size_t i = 0;
  explicit State(std::shared_ptr<const Shared> s)
      : shared(std::move(s)), data(mj_makeData(shared->model.get())),
        res(static_cast<std::size_t>(shared->model->nv)), M(res.size() * res.size()), x(res.size()) {}
};

inline void copy(mjtNum* dst, const std::vector<mjtNum>& src) { std::memcpy(dst, src.data(), sizeof(mjtNum) * src.size()); }

SINEW_BENCH_NOINLINE void call_rnea(const Shared& s, mjData* d, std::size_t i, mjtNum* res) {
  const mjModel* m = s.model.get();
  copy(d->qpos, s.qpos[i]);
  copy(d->qvel, s.qvel[i]);
  copy(d->qacc, s.qacc[i]);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 1, res);
}
SINEW_BENCH_NOINLINE void call_nle(const Shared& s, mjData* d, std::size_t i, mjtNum* res) {
  const mjModel* m = s.model.get();
  copy(d->qpos, s.qpos[i]);
  copy(d->qvel, s.qvel[i]);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 0, res);
}
SINEW_BENCH_NOINLINE void call_crba(const Shared& s, mjData* d, std::size_t i, mjtNum* M) {
  const mjModel* m = s.model.get();
  copy(d->qpos, s.qpos[i]);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, M, d->qM);
}
SINEW_BENCH_NOINLINE void call_cholesky_solve(const Shared& s, mjData* d, std::size_t i, mjtNum* x) {
  const mjModel* m = s.model.get();
  copy(d->qpos, s.qpos[i]);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  mj_solveM(m, d, x, s.qfrc[i].data(), 1);
}
SINEW_BENCH_NOINLINE void call_forward(const Shared& s, mjData* d, std::size_t i) {
  const mjModel* m = s.model.get();
  copy(d->qpos, s.qpos[i]);
  copy(d->qvel, s.qvel[i]);
  copy(d->qfrc_applied, s.qfrc[i]);
  mj_forward(m, d);
}

std::size_t samples_of(const State& s) { return s.shared->qpos.size(); }

}  // namespace

DynLibraryCases make_mujoco_dyn_cases(const MujocoSetup& setup) {
  DynLibraryCases out;
  auto shared = std::make_shared<Shared>();
  const Samples& smp = *setup.samples;
  if (!load_mujoco_bench_model(setup.urdf_path, setup.free_flyer, setup.joints, smp, *shared, out.error)) return out;
  mjModel* m = shared->model.get();
  // as in the anchors: no passive forces, no armature, the model's gravity
  for (int k = 0; k < m->nv; ++k) m->dof_damping[k] = 0, m->dof_frictionloss[k] = 0, m->dof_armature[k] = 0;
  m->opt.gravity[0] = 0, m->opt.gravity[1] = 0, m->opt.gravity[2] = -9.81;
  const int nv = m->nv;
  if (nv != smp.nv) {
    out.error = "MuJoCo: nv " + std::to_string(nv) + " differs from sinew's " + std::to_string(smp.nv);
    return out;
  }
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_BALL) {
      out.error = "MuJoCo: ball joints are not handled by the dynamics benchmark";
      return out;
    }
  // per-sample conversion (needs the free bodies' rotations: mj_kinematics at each sample)
  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m));
  const std::size_t n = static_cast<std::size_t>(nv);
  for (int k = 0; k < smp.count; ++k) {
    copy(d->qpos, shared->qpos[k]);
    mj_kinematics(m, d.get());
    std::vector<mjtNum> T(n * n, 0.0), Tdv(n, 0.0);
    const double* v = smp.v.data() + std::size_t(k) * n;
    const double* a = smp.a.data() + std::size_t(k) * n;
    for (int j = 0; j < m->njnt; ++j) {
      const JointInfo& info = shared->joint_of_mj[j];
      const int adr = m->jnt_dofadr[j];
      if (m->jnt_type[j] == mjJNT_FREE) {
        const mjtNum* R = d->xmat + 9 * m->jnt_bodyid[j];  // row-major
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) T[(adr + r) * n + info.idx_v + c] = R[3 * r + c];
        for (int r = 3; r < 6; ++r) T[(adr + r) * n + info.idx_v + r] = 1.0;
        const double* vl = v + info.idx_v;
        const double* w = v + info.idx_v + 3;
        const mjtNum wxv[3] = {w[1] * vl[2] - w[2] * vl[1], w[2] * vl[0] - w[0] * vl[2], w[0] * vl[1] - w[1] * vl[0]};
        mju_mulMatVec(Tdv.data() + adr, R, wxv, 3, 3);
      } else {
        T[adr * n + info.idx_v] = 1.0;
      }
    }
    std::vector<mjtNum> qv(n, 0.0), qa(n, 0.0), qf(n, 0.0);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c) {
        qv[r] += T[r * n + c] * v[c];
        qa[r] += T[r * n + c] * a[c];
        qf[r] += T[r * n + c] * a[c];  // T^-T = T (orthogonal blocks); tau = the sample's a
      }
    for (std::size_t r = 0; r < n; ++r) qa[r] += Tdv[r];
    shared->qvel.push_back(qv), shared->qacc.push_back(qa), shared->qfrc.push_back(qf);
    shared->T.push_back(std::move(T)), shared->Tdv.push_back(std::move(Tdv));
  }

  auto state = [&] { return std::make_shared<State>(shared); };
  out.cases.push_back({"rnea", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_rnea(*s.shared, s.data.get(), i, s.res.data());
                       })});
  out.cases.push_back({"nle", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_nle(*s.shared, s.data.get(), i, s.res.data());
                       })});
  out.cases.push_back({"crba", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_crba(*s.shared, s.data.get(), i, s.M.data());
                       })});
  out.cases.push_back({"cholesky_solve", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_cholesky_solve(*s.shared, s.data.get(), i, s.x.data());
                       })});
  out.cases.push_back({"aba", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_forward(*s.shared, s.data.get(), i);
                       })});

  auto st = state();
  out.check = [st, n](int k) {
    const Shared& s = *st->shared;
    mjData* dd = st->data.get();
    const std::vector<mjtNum>& T = s.T[k];
    DynCheckValues c;
    c.tau.assign(n, 0.0), c.qdd.assign(n, 0.0), c.M.assign(n * n, 0.0);
    call_rnea(s, dd, k, st->res.data());
    for (std::size_t col = 0; col < n; ++col)  // tau = T^T res
      for (std::size_t r = 0; r < n; ++r) c.tau[col] += T[r * n + col] * st->res[r];
    call_crba(s, dd, k, st->M.data());
    std::vector<mjtNum> MT(n * n, 0.0);  // M T
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t q = 0; q < n; ++q)
        for (std::size_t col = 0; col < n; ++col) MT[r * n + col] += st->M[r * n + q] * T[q * n + col];
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t q = 0; q < n; ++q)
        for (std::size_t col = 0; col < n; ++col) c.M[r * n + col] += T[q * n + r] * MT[q * n + col];
    call_forward(s, dd, k);
    for (std::size_t col = 0; col < n; ++col)  // a = T^-1 (qacc - Tdot v) = T^T (qacc - Tdot v)
      for (std::size_t r = 0; r < n; ++r) c.qdd[col] += T[r * n + col] * (dd->qacc[r] - s.Tdv[k][r]);
    c.has_dof.assign(n, true);
    return c;
  };
  return out;
}

}  // namespace sinew::bench
