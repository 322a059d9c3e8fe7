// SPDX-License-Identifier: BSD-3-Clause
// MJCF conversion (sim/mjcf.hpp), an oracle test against MuJoCo's own compiled model:
//   body poses     sinew frame placements (oMf of each body frame) vs MuJoCo xpos / xquat
//   mass matrix    crba vs mj_fullM(qM)                       (armature included in both)
//   bias forces    nonlinear_effects vs qfrc_bias             (Coriolis, centrifugal, gravity)
// on random states of the humanoid (27 dofs, several hinges per body with anchors), the double
// pendulum and the Go2, relative error <= 1e-9. With qvel = T v (T = diag(R, I) on a free joint),
// M_sinew = T^T M_mj T and h_sinew = T^T (bias_mj + M_mj Tdot v), Tdot v = [R (w x v_lin); 0]
// (the same algebra as tests/oracle/test_mujoco_dynamics.cpp).
// Then: refusals name the feature and the element; warnings for ignored features; keyframes,
// actuators, materials and options come through.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>

#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/mujoco_state.hpp"
#include "sinew/sim/simulator.hpp"

namespace sinew::sim {
namespace {

const std::string kScenes = std::string(SINEW_MODELS_DIR) + "/scenes/";
const std::string kHumanoid = "/usr/share/mujoco/model/humanoid/humanoid.xml";

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, MjDeleter> mj_load(const std::string& path) {
  char err[1000] = "";
  std::unique_ptr<mjModel, MjDeleter> m(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  EXPECT_TRUE(m) << err;
  return m;
}

double rel(const MatrixX& x, const MatrixX& ref) {
  const double s = ref.cwiseAbs().maxCoeff();
  return (x - ref).cwiseAbs().maxCoeff() / (s > 0 ? s : 1.0);
}

// T (qvel = T v) and Tdot v for the free joints of the model at (q, v).
void free_joint_maps(const Model& model, const VectorX& q, const VectorX& v, MatrixX& T, VectorX& Tdv) {
  T = MatrixX::Identity(model.nv, model.nv);
  Tdv = VectorX::Zero(model.nv);
  for (const JointModel& j : model.joints) {
    if (j.type != JointType::FreeFlyer) continue;
    const Matrix3 R = Quaternion(q[j.idx_q + 6], q[j.idx_q + 3], q[j.idx_q + 4], q[j.idx_q + 5]).toRotationMatrix();
    T.block<3, 3>(j.idx_v, j.idx_v) = R;
    Tdv.segment<3>(j.idx_v) = R * v.segment<3>(j.idx_v + 3).cross(v.segment<3>(j.idx_v));
  }
}

void expect_matches_mujoco(const std::string& path, int samples) {
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed (libmujoco-samples)";
  const Scene scene = load_mjcf(path);
  const Model& model = scene.model;
  auto m = mj_load(path);
  ASSERT_TRUE(m);
  std::unique_ptr<mjData, MjDeleter> d(mj_makeData(m.get()));
  ASSERT_EQ(model.nq, m->nq);
  ASSERT_EQ(model.nv, m->nv);
  Data data(model);
  std::uint64_t seed = 7;
  double err_pose = 0, err_M = 0, err_h = 0;
  MatrixX Mmj(model.nv, model.nv), T;
  VectorX Tdv;
  for (int s = 0; s < samples; ++s) {
    VectorX q = random_configuration(model, seed), v(model.nv);
    for (int i = 0; i < model.nv; ++i) v[i] = 2.0 * uniform01(seed) - 1.0;
    if (s == 0) q = scene.q0, v.setZero();  // the initial state itself
    q_to_mujoco(model, q, d->qpos);
    v_to_mujoco(model, q, v, d->qvel);
    mj_forward(m.get(), d.get());
    // body poses
    forward_kinematics(model, data, q);
    update_frame_placements(model, data);
    for (std::size_t b = 0; b < scene.body_names.size(); ++b) {
      const int mb = static_cast<int>(b) + 1;
      const SE3& X = data.oMf[static_cast<std::size_t>(scene.body_frames[b])];
      const Vector3 p(d->xpos[3 * mb], d->xpos[3 * mb + 1], d->xpos[3 * mb + 2]);
      const Matrix3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * mb);
      err_pose = std::max({err_pose, (X.translation - p).norm(), (X.rotation - R).norm()});
    }
    // dynamics
    mj_fullM(m.get(), Mmj.data(), d->qM);  // symmetric, so row-major = column-major
    const VectorX bias = Eigen::Map<const VectorX>(d->qfrc_bias, model.nv);
    free_joint_maps(model, q, v, T, Tdv);
    const MatrixX M_ref = T.transpose() * Mmj * T;
    const VectorX h_ref = T.transpose() * (bias + Mmj * Tdv);
    err_M = std::max(err_M, rel(crba(model, data, q), M_ref));
    err_h = std::max(err_h, rel(nonlinear_effects(model, data, q, v), h_ref));
  }
  std::printf("[ oracle ] %s: body pose %.2e, M %.2e, h %.2e over %d states\n", scene.name.c_str(), err_pose, err_M,
              err_h, samples);
  EXPECT_LE(err_pose, 1e-9);
  EXPECT_LE(err_M, 1e-9);
  EXPECT_LE(err_h, 1e-9);
}

TEST(MjcfOracle, Humanoid) { expect_matches_mujoco(kHumanoid, 200); }
TEST(MjcfOracle, DoublePendulum) { expect_matches_mujoco(kScenes + "double_pendulum.xml", 200); }
TEST(MjcfOracle, Go2) { expect_matches_mujoco(kScenes + "go2_collision.xml", 200); }
TEST(MjcfOracle, Pile) { expect_matches_mujoco(kScenes + "pile10.xml", 50); }

// A body with a slide, a hinge and a ball (MuJoCo wants the ball last) with a non-zero reference angle (qpos0 via `ref`), and a
// welded child: the pose and dynamics oracle covers every joint type and the anchor offsets.
// The convex solver's regulariser scale per body (SolverWorkspace::body_weight, computed by
// sinew from its own M at the scene's q_ref) is MuJoCo's body_invweight0 (translation), which
// mj_setConst computes at qpos0. A body welded to the world has 0. Bodies that MuJoCo treats as
// "simple" get 1 / mass there, which equals the general formula when the body's frame is at its
// centre of mass (the pile's boxes). A jointless body welded to a moving parent (the humanoid's
// head and hands) is part of its parent's sinew body, whose weight is taken at the merged centre
// of mass, where MuJoCo takes the child's own (head: 0.058 against 0.119): such bodies and their
// parents are not compared.
void expect_weights_match_mujoco(const std::string& path) {
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed (libmujoco-samples)";
  const Scene scene = load_mjcf(path);
  auto m = mj_load(path);
  ASSERT_TRUE(m);
  const Simulator sim(scene);
  const std::vector<double>& w = sim.contact_workspace().body_weight;
  ASSERT_EQ(static_cast<int>(w.size()), scene.model.njoints());
  double err = 0.0;
  int moving = 0;
  for (std::size_t b = 0; b < scene.body_names.size(); ++b) {
    const int mb = static_cast<int>(b) + 1;
    const int j = scene.model.frames[static_cast<std::size_t>(scene.body_frames[b])].parent_joint;
    const double ref = m->body_invweight0[2 * mb];
    bool merged = m->body_jntnum[mb] == 0 && ref > 0.0;  // welded to its parent: merged in sinew (see above)
    for (int c = mb + 1; c < m->nbody; ++c) merged |= m->body_parentid[c] == mb && m->body_jntnum[c] == 0;
    if (merged) continue;
    err = std::max(err, std::abs(w[static_cast<std::size_t>(j)] - ref) / std::max(ref, 1e-300));
    if (ref == 0.0) {
      EXPECT_EQ(w[static_cast<std::size_t>(j)], 0.0) << scene.body_names[b];
    }
    moving += ref > 0.0;
  }
  std::printf("[ oracle ] %s: body_invweight0 of %d moving bodies, max relative error %.2e\n", scene.name.c_str(),
              moving, err);
  EXPECT_GT(moving, 0);
  EXPECT_LE(err, 1e-9);
}
TEST(MjcfOracle, ContactWeightsAreMujocosInvweight0) {
  expect_weights_match_mujoco(kHumanoid);
  expect_weights_match_mujoco(kScenes + "go2_collision.xml");
  expect_weights_match_mujoco(kScenes + "pile10.xml");
}

TEST(MjcfOracle, EveryJointType) {
  const std::string xml = R"(<mujoco><worldbody>
    <body name="a" pos="0.1 0.2 1" euler="0.3 0.2 0.1">
      <joint name="slide" type="slide" axis="1 1 0" ref="0.2"/>
      <joint name="hinge" type="hinge" axis="0.3 1 0" pos="0.05 0 0" ref="0.7"/>
      <joint name="ball" type="ball" pos="0 0 0.1"/>
      <geom type="capsule" size="0.05 0.2" mass="2"/>
      <body name="welded" pos="0 0 -0.3" euler="0.5 0 0"><geom type="box" size="0.1 0.05 0.02" mass="1"/>
        <body name="tip" pos="0.1 0 -0.1"><joint name="tip" axis="1 0 0" pos="0 0.02 0"/>
          <geom type="sphere" size="0.03" pos="0.05 0 0" mass="0.5"/></body></body>
    </body></worldbody></mujoco>)";
  const std::string path = testing::TempDir() + "/sinew_every_joint.xml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs(xml.c_str(), f);
    std::fclose(f);
  }
  expect_matches_mujoco(path, 100);
  std::filesystem::remove(path);
}

// ---- what comes through ----------------------------------------------------------------------

TEST(Mjcf, Go2ScenePieces) {
  Scene s = load_mjcf(kScenes + "go2_collision.xml");
  EXPECT_EQ(s.model.nq, 19);
  EXPECT_EQ(s.model.nv, 18);
  EXPECT_EQ(s.model.joints[1].type, JointType::FreeFlyer);
  EXPECT_DOUBLE_EQ(s.options.dt, 0.002);  // MuJoCo's default
  ASSERT_EQ(s.actuators.size(), 12u);
  // actuator FR_calf: a motor on FR_calf_joint, ctrlrange +-45.43 (the knee class)
  const Actuator& knee = s.actuators[2];
  EXPECT_EQ(knee.name, "FR_calf");
  EXPECT_EQ(knee.type, Actuator::Type::Torque);
  EXPECT_EQ(s.model.joints[static_cast<std::size_t>(s.model.find_joint("FR_calf_joint"))].idx_v, knee.dof);
  EXPECT_DOUBLE_EQ(knee.ctrl_max, 45.43);
  // joint class go2: damping 2, armature 0.01, frictionloss 0.2
  EXPECT_DOUBLE_EQ(s.model.damping[knee.dof], 2.0);
  EXPECT_DOUBLE_EQ(s.model.armature[knee.dof], 0.01);
  EXPECT_DOUBLE_EQ(s.model.friction[knee.dof], 0.2);
  EXPECT_DOUBLE_EQ(s.model.upper_position_limit[knee.idx_q], -0.83776);
  // keyframe home: base at z = 0.27, identity quaternion converted to (x, y, z, w)
  s.apply_keyframe("home");
  EXPECT_DOUBLE_EQ(s.q0[2], 0.27);
  EXPECT_DOUBLE_EQ(s.q0[6], 1.0);
  EXPECT_DOUBLE_EQ(s.q0[7 + 2], -1.8);
  EXPECT_THROW(s.apply_keyframe("crouch"), ArgumentError);
  // feet: sphere r = 0.022, friction 0.8, solimp (0.015, 1, 0.031); the floor is static
  const int fl = s.find_geom("FL");
  ASSERT_GE(fl, 0);
  EXPECT_EQ(s.geoms[static_cast<std::size_t>(fl)].shape, contact::Shape::Sphere);
  EXPECT_DOUBLE_EQ(s.geoms[static_cast<std::size_t>(fl)].size[0], 0.022);
  EXPECT_DOUBLE_EQ(s.geoms[static_cast<std::size_t>(fl)].material.mu_static, 0.8);
  EXPECT_DOUBLE_EQ(s.geoms[static_cast<std::size_t>(fl)].material.softness.imp_min, 0.015);
  EXPECT_DOUBLE_EQ(s.geoms[static_cast<std::size_t>(fl)].margin, 0.001);
  EXPECT_EQ(s.geoms[static_cast<std::size_t>(s.find_geom("floor"))].body, 0);
  EXPECT_EQ(s.geoms[static_cast<std::size_t>(s.find_geom("floor"))].shape, contact::Shape::Plane);
  // geom priority (the feet have 1): a foot-floor contact takes the foot's material, not the mix
  EXPECT_EQ(s.geoms[static_cast<std::size_t>(fl)].priority, 1);
  EXPECT_EQ(s.geoms[static_cast<std::size_t>(s.find_geom("floor"))].priority, 0);
  for (const auto& w : s.warnings) EXPECT_EQ(w.find("priority"), std::string::npos) << w;
  Simulator sim(s);
  sim.step();
  ASSERT_GT(sim.ncontacts(), 0);
  for (const contact::ContactPoint& c : sim.contacts()) {
    EXPECT_DOUBLE_EQ(c.mu_static, 0.8);
    EXPECT_DOUBLE_EQ(c.softness.imp_min, 0.015);
    EXPECT_DOUBLE_EQ(c.softness.width, 0.031);
  }
}

TEST(Mjcf, DoublePendulumOptions) {
  const Scene s = load_mjcf(kScenes + "double_pendulum.xml");
  EXPECT_FALSE(s.options.contacts);  // <flag contact="disable"/>
  EXPECT_DOUBLE_EQ(s.model.gravity.linear[2], -9.81);
  EXPECT_DOUBLE_EQ(s.model.total_mass(), 2.0);
  EXPECT_TRUE(s.geoms.empty());
}

TEST(Mjcf, ActuatorKinds) {
  const Scene s = load_mjcf_string(R"(<mujoco><worldbody><body><joint name="j" axis="0 1 0"/>
      <geom type="sphere" size="0.1" pos="0.2 0 0" mass="1"/></body></worldbody>
    <actuator><motor joint="j" gear="3" ctrlrange="-1 1" ctrllimited="true"/>
      <position name="pd" joint="j" kp="50" forcerange="-7 7" forcelimited="true"/>
      <velocity name="vel" joint="j" kv="4"/></actuator></mujoco>)");
  ASSERT_EQ(s.actuators.size(), 3u);
  EXPECT_EQ(s.actuators[0].type, Actuator::Type::Torque);
  EXPECT_DOUBLE_EQ(s.actuators[0].gear, 3.0);
  EXPECT_DOUBLE_EQ(s.actuators[0].ctrl_min, -1.0);
  EXPECT_EQ(s.actuators[1].type, Actuator::Type::Position);
  EXPECT_DOUBLE_EQ(s.actuators[1].kp, 50.0);
  EXPECT_DOUBLE_EQ(s.actuators[1].force_max, 7.0);
  EXPECT_EQ(s.actuators[2].type, Actuator::Type::Velocity);
  EXPECT_DOUBLE_EQ(s.actuators[2].kd, 4.0);
}

TEST(Mjcf, ExcludeAndVisualGeoms) {
  const Scene s = load_mjcf_string(R"(<mujoco><worldbody>
      <body name="a"><freejoint/><geom size="0.1"/><geom name="look" size="0.2" contype="0" conaffinity="0"/>
        <body name="b" pos="0.3 0 0"><joint axis="0 0 1"/><geom size="0.1"/></body></body>
    </worldbody><contact><exclude body1="a" body2="b"/></contact></mujoco>)");
  EXPECT_EQ(s.geoms.size(), 2u);  // the visual geom is dropped
  EXPECT_EQ(s.find_geom("look"), -1);
  ASSERT_EQ(s.excluded_bodies.size(), 1u);
  EXPECT_EQ(s.excluded_bodies[0], std::make_pair(1, 2));
}

// ---- refusals --------------------------------------------------------------------------------

void expect_refused(const std::string& xml, const std::vector<std::string>& words) {
  try {
    load_mjcf_string(xml);
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST(Mjcf, RefusesTendon) {
  expect_refused(R"(<mujoco><worldbody><body><joint name="j1"/><geom size="0.1"/>
      <body pos="0.3 0 0"><joint name="j2"/><geom size="0.1"/></body></body></worldbody>
    <tendon><fixed name="coupling"><joint joint="j1" coef="1"/><joint joint="j2" coef="-1"/></fixed></tendon></mujoco>)",
                 {"tendon", "coupling", "not supported"});
}

TEST(Mjcf, RefusesEquality) {
  expect_refused(R"(<mujoco><worldbody><body name="a"><freejoint/><geom size="0.1"/></body></worldbody>
    <equality><weld name="pin" body1="a"/></equality></mujoco>)",
                 {"equality", "pin", "not supported"});
}

TEST(Mjcf, RefusesEllipsoid) {
  expect_refused(R"(<mujoco><worldbody><body><freejoint/><geom name="egg" type="ellipsoid" size="0.1 0.2 0.3"/></body>
    </worldbody></mujoco>)",
                 {"geom 'egg'", "ellipsoid"});
}

TEST(Mjcf, RefusesBadFileWithMujocosMessage) {
  EXPECT_THROW(load_mjcf("/nonexistent/scene.xml"), ModelError);
  try {
    load_mjcf_string("<mujoco><worldbody><body><geom type=\"sphere\"/></body></worldbody>");
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("MJCF"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinew::sim
