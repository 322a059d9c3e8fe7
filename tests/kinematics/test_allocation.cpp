// SPDX-License-Identifier: BSD-3-Clause
// No allocation on a control path: after Data exists, every kinematics and configuration call runs
// with a global operator new that counts.
#include <gtest/gtest.h>

#include <vector>

#include "sinew/kinematics/analysis.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/urdf.hpp"
#include "alloc_counter.hpp"

using namespace sinew;
using sinew::test::Counter;

TEST(Allocation, CounterWorks) {
  Counter c;
  std::vector<double> v(16, 1.0);
  volatile double x = v[3];
  (void)x;
  EXPECT_EQ(c.count(), 1);  // proves the counter sees allocations at all
}

TEST(Allocation, CounterSeesEigenHeapAllocations) {
  // Eigen allocates dynamic storage with malloc (not operator new): the counter must see it too
  sinew::test::Counter c;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(100, 1.0);
  volatile double y = x[7];
  (void)y;
  EXPECT_EQ(c.count(), 1);
}

TEST(Allocation, KinematicsAndConfigurationDoNotAllocate) {
  for (const char* file : {"panda.urdf", "talos_reduced.urdf"}) {
    for (bool ff : {false, true}) {
      const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/" + file, {.free_flyer = ff});
      Data d(m);
      const VectorX q = random_configuration(m, 1), q2 = random_configuration(m, 2);
      const VectorX v = VectorX::Constant(m.nv, 0.3), a = VectorX::Constant(m.nv, -0.2);
      MatrixX J(6, m.nv), dJ(6, m.nv);
      VectorX qout(m.nq), vout(m.nv);
      const int f = m.nframes() - 1;
      std::uint64_t seed = 5;
      Counter c;
      forward_kinematics(m, d, q);
      forward_kinematics(m, d, q, v);
      forward_kinematics(m, d, q, v, a);
      update_frame_placements(m, d);
      update_frame_placement(m, d, f);
      volatile double sink = frame_velocity(m, d, f, ReferenceFrame::Local).linear.x();
      sink = frame_acceleration(m, d, f, ReferenceFrame::World).linear.x();
      sink = frame_classical_acceleration(m, d, f, ReferenceFrame::LocalWorldAligned).linear.x();
      compute_joint_jacobians(m, d, q);
      compute_joint_jacobians(m, d);
      for (ReferenceFrame rf : {ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned}) {
        frame_jacobian(m, d, f, rf, J);
        joint_jacobian(m, d, m.njoints() - 1, rf, J);
        compute_frame_jacobian(m, d, q, f, rf, J);
      }
      compute_joint_jacobians_time_variation(m, d, q, v);
      frame_jacobian_time_variation(m, d, f, ReferenceFrame::Local, dJ);
      center_of_mass(m, d, q);
      center_of_mass(m, d, q, v);
      jacobian_center_of_mass(m, d, q);
      sink = manipulability(J);
      sink = condition_number(J);
      sink = manipulability_ellipsoid(J).lengths[0];
      compute_joint_jacobians(m, d, q);
      sink = classify_singularity(m, d, f).sigma_min;
      integrate(m, q, v, qout);
      difference(m, q, q2, vout);
      interpolate(m, q, q2, 0.3, qout);
      neutral(m, qout);
      normalize(m, qout);
      sink = is_normalized(m, qout);
      random_configuration(m, seed, qout);
      apply_mimic(m, qout);
      (void)sink;
      EXPECT_EQ(c.count(), 0) << file << (ff ? " free-flyer" : "");
    }
  }
}
