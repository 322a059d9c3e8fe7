// SPDX-License-Identifier: BSD-3-Clause
// Rigid-contact forward dynamics and impulses: the KKT conditions hold, the result equals a dense
// KKT solve, the contact drift term matches finite differences of the contact point, a redundant
// contact set is handled by damping, and restitution does what Newton's law says.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "alloc_counter.hpp"
#include "dyn_cases.hpp"
#include "sinew/dynamics/contact_dynamics.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/energy.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/kinematics/forward.hpp"

using namespace sinew;
using namespace sinew::test;

namespace {

struct ContactCase {
  Model model;
  std::vector<RigidContact> contacts;
};

ContactCase solo_feet() {
  ContactCase s{load_case({"solo12.urdf", true}), {}};
  for (const char* f : {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"}) s.contacts.push_back({s.model.frame_id(f), RigidContact::Type::Point});
  return s;
}

ContactCase talos_soles() {
  ContactCase s{load_case({"talos_reduced.urdf", true}), {}};
  for (const char* f : {"left_sole_link", "right_sole_link"}) s.contacts.push_back({s.model.frame_id(f), RigidContact::Type::Frame});
  return s;
}

void check_kkt(const ContactCase& s, std::uint64_t seed) {
  const Model& m = s.model;
  Data d(m), d2(m);
  ContactWorkspace ws(m, 12);
  const VectorX q = random_configuration(m, seed);
  const VectorX v = random_vector(m.nv, seed), tau = random_vector(m.nv, seed, 10.0);
  ASSERT_TRUE(contact_jacobian(m, d, q, v, s.contacts, ws));
  ASSERT_EQ(contact_forward_dynamics(m, d, q, v, tau, ws), ContactDynamicsStatus::Ok);
  const int r = ws.rows;
  const MatrixX J = ws.Jc.topRows(r);
  const VectorX f = ws.f.head(r), qdd = d.ddq;
  // M qdd + h = tau + J^T f  and  J qdd + gamma = 0
  const VectorX dyn = crba(m, d2, q) * qdd + nonlinear_effects(m, d2, q, v) - tau - J.transpose() * f;
  EXPECT_LT(dyn.cwiseAbs().maxCoeff(), 1e-9 * (1 + tau.cwiseAbs().maxCoeff()));
  EXPECT_LT((J * qdd + ws.gamma.head(r)).cwiseAbs().maxCoeff(), 1e-9);
  // the same as the dense KKT system
  MatrixX K = MatrixX::Zero(m.nv + r, m.nv + r);
  K.topLeftCorner(m.nv, m.nv) = d2.M;
  K.topRightCorner(m.nv, r) = J.transpose();
  K.bottomLeftCorner(r, m.nv) = J;
  VectorX rhs(m.nv + r);
  rhs << tau - d2.nle, -ws.gamma.head(r);
  const VectorX x = K.fullPivLu().solve(rhs);
  EXPECT_LT(rel_err(qdd, VectorX(x.head(m.nv))), 1e-8);
  EXPECT_LT(rel_err(f, VectorX(-x.tail(r))), 1e-8);
  // the constraint acceleration equals the second derivative of the contact points along the motion
  const double h = 1e-3;
  auto points = [&](double t) {
    VectorX qt(m.nq);
    integrate(m, q, t * v + 0.5 * t * t * qdd, qt);
    forward_kinematics(m, d2, qt);
    VectorX p(3 * s.contacts.size());
    for (size_t k = 0; k < s.contacts.size(); ++k) p.segment<3>(3 * k) = update_frame_placement(m, d2, s.contacts[k].frame).translation;
    return p;
  };
  // second differences at h and h/2, Richardson-extrapolated (solo's light legs reach large qdd)
  const VectorX p0 = points(0);
  const VectorX a1 = (points(h) - 2 * p0 + points(-h)) / (h * h);
  const VectorX a2 = (points(h / 2) - 2 * p0 + points(-h / 2)) / (h * h / 4);
  const VectorX acc = (4 * a2 - a1) / 3;
  // J qdd + gamma = 0 says the contact points do not accelerate: check it on the actual motion
  EXPECT_LT(acc.cwiseAbs().maxCoeff(), 1e-6 * (1 + v.squaredNorm() + qdd.cwiseAbs().maxCoeff()));
}

TEST(ContactDynamics, QuadrupedFourFeet) {
  const ContactCase s = solo_feet();
  for (std::uint64_t seed : {1u, 2u, 3u}) check_kkt(s, seed);
}

TEST(ContactDynamics, HumanoidTwoSoles) {
  const ContactCase s = talos_soles();
  for (std::uint64_t seed : {4u, 5u}) check_kkt(s, seed);
}

TEST(ContactDynamics, RedundantContactsNeedDampingAndShareTheForce) {
  ContactCase s = solo_feet();
  s.contacts.resize(3);
  s.contacts.push_back(s.contacts[0]);  // the same foot twice: rank-deficient Jc
  const Model& m = s.model;
  Data d(m), d2(m);
  ContactWorkspace ws(m, 12);
  std::uint64_t seed = 9;
  const VectorX q = random_configuration(m, seed);
  const VectorX v = random_vector(m.nv, seed), tau = random_vector(m.nv, seed, 10.0);
  ASSERT_TRUE(contact_jacobian(m, d, q, v, s.contacts, ws));
  const double rho = 1e-8;
  ASSERT_EQ(contact_forward_dynamics(m, d, q, v, tau, ws, rho), ContactDynamicsStatus::Ok);
  ASSERT_TRUE(d.ddq.allFinite());
  const VectorX f = ws.f.head(ws.rows);
  EXPECT_LT((f.segment<3>(0) - f.segment<3>(9)).norm(), 1e-6 * (1 + f.norm()));  // split evenly
  EXPECT_LT((ws.Jc.topRows(ws.rows) * d.ddq + ws.gamma.head(ws.rows)).cwiseAbs().maxCoeff(), 1e-5 * (1 + f.norm()));
  // the three distinct feet with the summed force give the same motion
  ContactCase s3 = solo_feet();
  s3.contacts.resize(3);
  ContactWorkspace ws3(m, 12);
  ASSERT_TRUE(contact_jacobian(m, d2, q, v, s3.contacts, ws3));
  ASSERT_EQ(contact_forward_dynamics(m, d2, q, v, tau, ws3), ContactDynamicsStatus::Ok);
  EXPECT_LT(rel_err(d.ddq, d2.ddq), 1e-6);
  EXPECT_LT((f.segment<3>(0) + f.segment<3>(9) - ws3.f.segment<3>(0)).norm(), 1e-5 * (1 + f.norm()));
}

TEST(ContactDynamics, TooManyRowsIsAStatus) {
  const ContactCase s = talos_soles();
  Data d(s.model);
  ContactWorkspace ws(s.model, 6);
  const VectorX q = neutral(s.model), v = VectorX::Zero(s.model.nv);
  EXPECT_FALSE(contact_jacobian(s.model, d, q, v, s.contacts, ws));
}

TEST(ImpulseDynamics, RestitutionLaw) {
  const ContactCase s = solo_feet();
  const Model& m = s.model;
  Data d(m);
  ContactWorkspace ws(m, 12);
  std::uint64_t seed = 10;
  const VectorX q = random_configuration(m, seed);
  const VectorX vm = random_vector(m.nv, seed);
  ASSERT_TRUE(contact_jacobian(m, d, q, vm, s.contacts, ws));
  const MatrixX J = ws.Jc.topRows(ws.rows);
  const double T0 = kinetic_energy(m, d, q, vm);
  for (double e : {0.0, 0.5, 1.0}) {
    VectorX vp(m.nv);
    ASSERT_EQ(impulse_dynamics(m, d, q, vm, e, ws, vp), ContactDynamicsStatus::Ok);
    EXPECT_LT((J * vp + e * J * vm).cwiseAbs().maxCoeff(), 1e-10) << "e = " << e;
    const double T1 = kinetic_energy(m, d, q, vp);
    if (e == 1.0) EXPECT_NEAR(T1, T0, 1e-10 * (1 + T0));
    else EXPECT_LT(T1, T0);
  }
}

TEST(ContactDynamics, AllocationFree) {
  const ContactCase s = talos_soles();
  Data d(s.model);
  ContactWorkspace ws(s.model, 12);
  const VectorX q = random_configuration(s.model, 3), v = VectorX::Constant(s.model.nv, 0.2);
  VectorX vp(s.model.nv);
  Counter c;
  contact_jacobian(s.model, d, q, v, s.contacts, ws);
  contact_forward_dynamics(s.model, d, q, v, v, ws, 1e-9);
  impulse_dynamics(s.model, d, q, v, 0.3, ws, vp);
  EXPECT_EQ(c.count(), 0);
}

}  // namespace
