// SPDX-License-Identifier: BSD-3-Clause
// MuJoCo's timed calls for the kinematics benchmark (C API only; rows in kin_bench.hpp). The URDF is
// prepared by reference/mujoco_urdf.hpp with fused static bodies, as in the protocol of bench/README.md.
// Every call copies qpos into mjData first, as in the anchors.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>

#include "kin_cases.hpp"
#include "mujoco_bench_model.hpp"
#include "mujoco_urdf.hpp"

namespace sinew::bench {
namespace {

using DataDeleter = MjDataDeleter;

struct Shared : MujocoBenchModel {
  int ee_body = 0;
  mjtNum ee_offset[3] = {0, 0, 0};
};

struct State {
  std::shared_ptr<const Shared> shared;
  std::unique_ptr<mjData, DataDeleter> data;
  std::vector<mjtNum> jacp, jacr;
  std::size_t i = 0;
  explicit State(std::shared_ptr<const Shared> s)
      : shared(std::move(s)), data(mj_makeData(shared->model.get())),
        jacp(3 * static_cast<std::size_t>(shared->model->nv)), jacr(jacp.size()) {}
};

inline void set_qpos(const mjModel* m, mjData* d, const std::vector<mjtNum>& q) {
  std::memcpy(d->qpos, q.data(), sizeof(mjtNum) * static_cast<std::size_t>(m->nq));
}

// World position of the EE point (fixed to ee_body) from the current xpos/xmat.
inline void ee_point(const Shared& s, const mjData* d, mjtNum p[3]) {
  mju_rotVecMat(p, s.ee_offset, d->xmat + 9 * s.ee_body);
  mju_addTo3(p, d->xpos + 3 * s.ee_body);
}

SINEW_BENCH_NOINLINE void call_kinematics(const mjModel* m, mjData* d, const std::vector<mjtNum>& q) {
  set_qpos(m, d, q);
  mj_kinematics(m, d);
}
SINEW_BENCH_NOINLINE void call_com_pos(const mjModel* m, mjData* d, const std::vector<mjtNum>& q) {
  set_qpos(m, d, q);
  mj_kinematics(m, d);
  mj_comPos(m, d);
}
SINEW_BENCH_NOINLINE void call_jac(const Shared& s, mjData* d, const std::vector<mjtNum>& q, mjtNum* jacp,
                                   mjtNum* jacr) {
  const mjModel* m = s.model.get();
  set_qpos(m, d, q);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mjtNum p[3];
  ee_point(s, d, p);
  mj_jac(m, d, jacp, jacr, p, s.ee_body);
}
SINEW_BENCH_NOINLINE void call_jac_com(const mjModel* m, mjData* d, const std::vector<mjtNum>& q, mjtNum* jacp) {
  set_qpos(m, d, q);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_jacSubtreeCom(m, d, jacp, 0);
}

std::size_t samples_of(const State& s) { return s.shared->qpos.size(); }

const JointInfo* find_joint(const MujocoSetup& setup, const char* name) {
  if (!name) return nullptr;
  for (const JointInfo& j : setup.joints)
    if (j.name == name) return &j;
  return nullptr;
}

}  // namespace

bool load_mujoco_bench_model(const std::string& urdf_path, bool free_flyer, const std::vector<JointInfo>& joints,
                             const Samples& smp, MujocoBenchModel& out, std::string& error) {
  MujocoSetup setup;
  setup.joints = joints;
  reference::MujocoUrdfOptions opt;
  opt.free_flyer = free_flyer;
  opt.fuse_static = true;
  std::string path;
  try {
    path = reference::write_mujoco_urdf(urdf_path, opt);
  } catch (const std::exception& e) {
    error = std::string("MuJoCo: ") + e.what();
    return false;
  }
  char err[1000] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  std::remove(path.c_str());
  if (!raw) {
    error = std::string("MuJoCo: ") + err;
    return false;
  }
  MujocoBenchModel* shared = &out;
  shared->model.reset(raw);
  mjModel* m = raw;
  m->opt.disableflags |= mjDSBL_CONTACT;

  // Joint correspondence by name; MuJoCo's joint order may differ from sinew's.
  shared->dof_of_sinew.assign(smp.nv, -1);
  shared->comparable.assign(smp.nv, false);
  std::vector<const JointInfo*> of_mj(m->njnt, nullptr);
  for (int j = 0; j < m->njnt; ++j) {
    const JointInfo* info = find_joint(setup, mj_id2name(m, mjOBJ_JOINT, j));
    const int type = m->jnt_type[j];
    const int nq = type == mjJNT_FREE ? 7 : type == mjJNT_BALL ? 4 : 1;
    if (!info || info->nq != nq || info->free_flyer != (type == mjJNT_FREE)) {
      const char* n = mj_id2name(m, mjOBJ_JOINT, j);
      error = std::string("MuJoCo: joint ") + (n ? n : "?") + " has no matching sinew joint";
      return false;
    }
    of_mj[j] = info;
    shared->joint_of_mj.push_back(*info);
    for (int k = 0; k < info->nv; ++k) {
      shared->dof_of_sinew[info->idx_v + k] = m->jnt_dofadr[j] + k;
      // hinge and slide columns mean the same in both; MuJoCo's free and ball velocities do not
      shared->comparable[info->idx_v + k] = type == mjJNT_HINGE || type == mjJNT_SLIDE;
    }
  }
  for (int k = 0; k < smp.count; ++k) {
    std::vector<mjtNum> q(m->nq);
    const double* sq = smp.q_at(k);
    for (int j = 0; j < m->njnt; ++j) {
      const JointInfo& info = *of_mj[j];
      mjtNum* dst = q.data() + m->jnt_qposadr[j];
      const double* src = sq + info.idx_q;
      if (m->jnt_type[j] == mjJNT_FREE) {  // sinew: x y z qx qy qz qw; MuJoCo: x y z qw qx qy qz
        dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
        dst[3] = src[6], dst[4] = src[3], dst[5] = src[4], dst[6] = src[5];
      } else if (m->jnt_type[j] == mjJNT_BALL) {
        dst[0] = src[3], dst[1] = src[0], dst[2] = src[1], dst[3] = src[2];
      } else {
        dst[0] = src[0];
      }
    }
    shared->qpos.push_back(std::move(q));
  }
  return true;
}

LibraryCases make_mujoco_cases(const MujocoSetup& setup) {
  LibraryCases out;
  auto shared = std::make_shared<Shared>();
  if (!load_mujoco_bench_model(setup.urdf_path, setup.free_flyer, setup.joints, *setup.samples, *shared, out.error))
    return out;
  mjModel* m = shared->model.get();
  const Samples& smp = *setup.samples;
  // EE: a point fixed to the body of the joint carrying the EE frame (fused bodies keep that frame).
  if (!setup.ee_joint.empty()) {
    const int j = mj_name2id(m, mjOBJ_JOINT, setup.ee_joint.c_str());
    if (j < 0) {
      out.error = "MuJoCo: no joint " + setup.ee_joint;
      return out;
    }
    shared->ee_body = m->jnt_bodyid[j];
  }
  for (int r = 0; r < 3; ++r) shared->ee_offset[r] = setup.ee_offset[r];

  auto state = [&] { return std::make_shared<State>(shared); };
  out.cases.push_back({"fk_placements", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_kinematics(s.shared->model.get(), s.data.get(), s.shared->qpos[i]);
                       })});
  out.cases.push_back({"joint_jacobians", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_com_pos(s.shared->model.get(), s.data.get(), s.shared->qpos[i]);
                       })});
  out.cases.push_back({"frame_jacobian", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_jac(*s.shared, s.data.get(), s.shared->qpos[i], s.jacp.data(), s.jacr.data());
                       })});
  out.cases.push_back({"com_jacobian", Library::Mujoco, batch(state(), [](State& s, std::size_t i) {
                         call_jac_com(s.shared->model.get(), s.data.get(), s.shared->qpos[i], s.jacp.data());
                       })});

  auto st = state();
  const int nv_sinew = smp.nv;
  out.check = [st, nv_sinew](int k) {
    const Shared& s = *st->shared;
    const mjModel* mm = s.model.get();
    mjData* d = st->data.get();
    CheckValues c;
    call_jac(s, d, s.qpos[k], st->jacp.data(), st->jacr.data());
    mjtNum p[3];
    ee_point(s, d, p);
    for (int r = 0; r < 3; ++r) c.ee_position[r] = p[r];
    c.J.assign(6 * static_cast<std::size_t>(nv_sinew), 0.0);
    for (int col = 0; col < nv_sinew; ++col) {
      const int dof = s.dof_of_sinew[col];
      if (dof < 0) continue;
      for (int r = 0; r < 3; ++r) {  // mj_jac: row-major 3 x nv
        c.J[6 * col + r] = st->jacp[r * mm->nv + dof];
        c.J[6 * col + 3 + r] = st->jacr[r * mm->nv + dof];
      }
    }
    call_jac_com(mm, d, s.qpos[k], st->jacp.data());
    c.Jcom.assign(3 * static_cast<std::size_t>(nv_sinew), 0.0);
    for (int col = 0; col < nv_sinew; ++col) {
      const int dof = s.dof_of_sinew[col];
      if (dof < 0) continue;
      for (int r = 0; r < 3; ++r) c.Jcom[3 * col + r] = st->jacp[r * mm->nv + dof];
    }
    c.has_dof = s.comparable;
    return c;
  };
  return out;
}

}  // namespace sinew::bench
