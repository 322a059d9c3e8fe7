#pragma once
// Data: the workspace of one Model, all sizes fixed at construction (one Data per thread).
// Algorithms write their results here; nothing on a control path allocates after this exists.
#include <vector>

#include "sinew/model/model.hpp"

namespace sinew {

struct Data {
  explicit Data(const Model& model);

  std::vector<SE3> liMi;     ///< joint i in its parent joint frame
  std::vector<SE3> oMi;      ///< joint i in the world
  std::vector<SE3> oMf;      ///< frame f in the world
  std::vector<Motion> v;     ///< spatial velocity of joint i, in its own frame
  std::vector<Motion> a;     ///< spatial acceleration of joint i, in its own frame
  std::vector<Motion> ov;    ///< spatial velocity of joint i, world frame (time-variation Jacobians)
  Matrix6X J;                ///< joint Jacobians, WORLD convention (6 x nv)
  Matrix6X dJ;               ///< their time derivative, WORLD convention (6 x nv)
  std::vector<double> mass;  ///< mass of the subtree of joint i (mass[0]: whole robot)
  std::vector<Vector3> com;  ///< centre of mass of the subtree of joint i, world frame
  Vector3 vcom = Vector3::Zero();  ///< velocity of the whole-robot centre of mass
  Matrix3X Jcom;                   ///< centre-of-mass Jacobian (3 x nv)
};

}  // namespace sinew
