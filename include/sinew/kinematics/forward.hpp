// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Forward kinematics (Featherstone 2008, section 4.4 and algorithm of table 5.1, first pass):
//   liMi = placement_i * X_J(q_i),          oMi = oM{parent} * liMi
//   v_i  = liMi^-1 . v_parent + S_i qd_i                               (joint frame)
//   a_i  = liMi^-1 . a_parent + S_i qdd_i + v_i x (S_i qd_i)           (c_J = 0 for all joints)
// Results land in data.liMi, data.oMi, data.v, data.a. Frames: oMf = oMi[parent] * placement.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q) noexcept;
void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;
void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                        ConstVectorRef a) noexcept;

/// data.oMf for every frame, from data.oMi.
void update_frame_placements(const Model& model, Data& data) noexcept;
/// data.oMf[frame] from data.oMi; returns it.
const SE3& update_frame_placement(const Model& model, Data& data, int frame) noexcept;

/// Spatial velocity of a frame (after forward_kinematics with v), in the chosen convention.
Motion frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame rf) noexcept;
/// Spatial acceleration of a frame (after forward_kinematics with v and a).
Motion frame_acceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf) noexcept;
/// Classical acceleration of the frame origin: spatial acceleration plus w x v (linear part).
Motion frame_classical_acceleration(const Model& model, const Data& data, int frame, ReferenceFrame rf) noexcept;

}  // namespace sinew
