// SPDX-License-Identifier: BSD-3-Clause
// Denavit-Hartenberg builder; conventions in include/sinew/model/dh.hpp.
//
// Rz and Tz commute, so with the joint variable applied as Rz(q) (or Tz(q)) in the joint frame:
//   standard:  joint i frame = {i-1} Rz(theta_i) Tz(d_i);  {i} = joint i frame * Tx(a_i) Rx(alpha_i)
//   modified:  joint i frame = {i-1} Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i) = {i}
#include "sinew/model/dh.hpp"

#include <Eigen/Geometry>

#include "sinew/error.hpp"

namespace sinew {

namespace {
SE3 rot_x(double t) { return {Eigen::AngleAxisd(t, Vector3::UnitX()).toRotationMatrix(), Vector3::Zero()}; }
SE3 rot_z(double t) { return {Eigen::AngleAxisd(t, Vector3::UnitZ()).toRotationMatrix(), Vector3::Zero()}; }
SE3 trans(double x, double y, double z) { return {Matrix3::Identity(), Vector3(x, y, z)}; }
}  // namespace

Model build_dh(const std::vector<DHRow>& rows, DHConvention convention, const std::string& name, const SE3& tool) {
  ModelBuilder b(name);
  int frame = 0;  // frame {i-1}
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const DHRow& r = rows[k];
    const std::string idx = std::to_string(k + 1);
    for (double x : {r.a, r.alpha, r.d, r.theta})
      if (!std::isfinite(x)) throw ModelError(name, "DH row " + idx, "parameter is not a finite number");
    const std::string jname = r.name.empty() ? "joint" + idx : r.name;
    const JointType type = r.prismatic ? JointType::Prismatic : JointType::Revolute;
    const bool standard = convention == DHConvention::Standard;
    const SE3 placement = standard ? rot_z(r.theta) * trans(0, 0, r.d)
                                   : rot_x(r.alpha) * trans(r.a, 0, 0) * rot_z(r.theta) * trans(0, 0, r.d);
    const int jf = b.add_joint(frame, type, jname, placement, Vector3::UnitZ(), r.limits);
    // Link frame {i}: after the a, alpha part (standard) or the joint frame itself (modified).
    const SE3 link = standard ? trans(r.a, 0, 0) * rot_x(r.alpha) : SE3::Identity();
    frame = b.add_frame(jf, FrameType::Body, "link" + idx, link);
    if (r.inertia.mass < 0) throw ModelError(name, "DH row " + idx, "negative mass");
    b.add_inertia(frame, r.inertia);
  }
  const int flange = b.add_frame(frame, FrameType::Operational, "flange", SE3::Identity());
  b.add_frame(flange, FrameType::Operational, "tool", tool);
  return b.build();
}

}  // namespace sinew
