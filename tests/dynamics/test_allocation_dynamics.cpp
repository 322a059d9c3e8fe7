// SPDX-License-Identifier: BSD-3-Clause
// No allocation on a control path: every dynamics algorithm, after Data exists,
// under the counting operator new of tests/common.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "dyn_cases.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/forward_dynamics_derivatives.hpp"
#include "sinew/dynamics/actuators.hpp"
#include "sinew/dynamics/centroidal.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/coriolis.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/energy.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"

using namespace sinew;
using sinew::test::Counter;

TEST(AllocationDynamics, EveryAlgorithmIsAllocationFree) {
  for (const auto& c : test::dyn_cases()) {
    const Model m = test::load_case(c);
    Data d(m);
    std::uint64_t seed = 3;
    const VectorX q = random_configuration(m, 7);
    const VectorX v = test::random_vector(m.nv, seed), a = test::random_vector(m.nv, seed);
    std::vector<Force> fext(m.njoints(), Force(Vector6::Constant(0.5)));
    VectorX x = a, out(m.nv);
    MatrixX X = MatrixX::Identity(m.nv, m.nv), dM(m.nv, m.nv);
    d.reserve_derivatives(m);  // the derivative buffers are made on request, before the loop
    Counter counter;
    rnea(m, d, q, v, a);
    rnea(m, d, q, v, a, fext);
    nonlinear_effects(m, d, q, v);
    generalized_gravity(m, d, q);
    static_torque(m, d, q, fext);
    crba(m, d, q);
    factorize_mass_matrix(m, d);
    solve_mass_matrix(m, d, x);
    solve_mass_matrix_columns(m, d, X);
    minverse_from_factor(m, d);
    compute_minverse(m, d, q);
    aba(m, d, q, v, a);
    aba(m, d, q, v, a, fext);
    forward_dynamics_crba(m, d, q, v, a);
    coriolis_matrix(m, d, q, v);
    mass_matrix_time_derivative(m, d, q, v, dM);
    volatile double e = kinetic_energy(m, d, q, v) + potential_energy(m, d, q);
    (void)e;
    centroidal_momentum_matrix(m, d, q, v);
    centroidal_momentum_time_variation(m, d, q, v);
    joint_friction_torque(m, v, out, 0.01);
    rnea_derivatives(m, d, q, v, a);
    forward_dynamics_derivatives(m, d, q, v, a);
    EXPECT_EQ(counter.count(), 0) << c.name();
  }
}

TEST(AllocationDynamics, DerivativeBuffersAreMadeOnceOnFirstUse) {
  const Model m = test::load_case(test::dyn_cases().front());
  Data d(m);
  EXPECT_FALSE(d.derivatives.has_value());  // a Data for kinematics and dynamics carries no nv x nv derivative buffers
  std::uint64_t seed = 5;
  const VectorX q = random_configuration(m, 9);
  const VectorX v = test::random_vector(m.nv, seed), a = test::random_vector(m.nv, seed);
  {
    Counter first;
    rnea_derivatives(m, d, q, v, a);
    EXPECT_GT(first.count(), 0);  // the first call makes them
  }
  ASSERT_TRUE(d.derivatives.has_value());
  EXPECT_EQ(d.derivatives->dtau_dq.rows(), m.nv);
  Counter later;
  rnea_derivatives(m, d, q, v, a);
  forward_dynamics_derivatives(m, d, q, v, a);
  EXPECT_EQ(later.count(), 0);
}
