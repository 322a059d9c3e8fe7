// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Centroidal dynamics (Orin, Goswami and Lee, "Centroidal dynamics of a humanoid robot",
// Autonomous Robots 2013): the momentum of the moving bodies about their centre of mass G,
// world axes, ordered [linear; angular]:
//   h_G = A_G(q) v,   A_G(:, k) = G X* (oIc_{j(k)} s_k)     (oIc: composite inertia of the subtree
//                                                            of the joint of dof k, world frame)
//   dh_G/dt = A_G qdd + Adot_G v = sum of external wrenches about G (gravity included)
//   I_G: the composite ("locked") inertia of the whole robot at G, h_G = I_G v_G.
// Adot_G v is the momentum rate with qdd = 0 and no gravity: the RNEA body forces with qdd = 0,
// summed in the world and moved to G. Bodies merged into the world (a fixed base) carry no momentum
// but count in the mass, G and I_G, as in center_of_mass(), so data.com[0] means one thing.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// A_G in data.Ag, h_G in data.hg, I_G in data.Ig, G in data.com[0], mass in data.mass[0].
/// Returns data.Ag.
const Matrix6X& centroidal_momentum_matrix(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;
/// Same, plus Adot_G v in data.dAg_v. Returns data.dAg_v.
const Force& centroidal_momentum_time_variation(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;

}  // namespace sinew
