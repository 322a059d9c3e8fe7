// SPDX-License-Identifier: BSD-3-Clause
// Screw axes of a serial chain read off a model at q = 0 (the inverse of build_poe):
//   revolute  S = [-w x p; w],  prismatic  S = [u; 0],  M = oMf(0)       (Lynch & Park 2017, 4.1.1)
#include "sinew/kinematics/screws.hpp"

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"

namespace sinew {

PoEChain poe_from_model(const Model& model, int frame) {
  if (frame < 0 || frame >= model.nframes()) throw ArgumentError("poe_from_model: frame index out of range");
  Data data(model);
  forward_kinematics(model, data, neutral(model));
  PoEChain c;
  c.home = update_frame_placement(model, data, frame);
  for (int j : model.supports[model.frames[frame].parent_joint]) {
    const JointModel& jm = model.joints[j];
    const SE3& X = data.oMi[j];
    Vector6 S;
    if (is_revolute(jm.type)) {
      const Vector3 w = X.rotation * jm.axis;
      S << -w.cross(X.translation), w;
    } else if (is_prismatic(jm.type)) {
      S << X.rotation * jm.axis, Vector3::Zero();
    } else {
      throw ArgumentError(std::string("poe_from_model: joint '") + jm.name + "' is " + joint_type_name(jm.type) +
                          "; only revolute and prismatic joints have one screw axis");
    }
    c.screws.push_back(S);
    JointLimits L;
    L.lower = model.lower_position_limit[jm.idx_q];
    L.upper = model.upper_position_limit[jm.idx_q];
    c.limits.push_back(L);
  }
  return c;
}

}  // namespace sinew
