// SPDX-License-Identifier: BSD-3-Clause
// Product-of-exponentials builder and extractor; equations in include/sinew/model/poe.hpp.
//
// exp([S] q) = T(p) X(q) T(-p) for a screw through p, so the chain
//   exp([S1] q1) ... exp([Sn] qn) M = T(p1) X1(q1) T(p2 - p1) X2(q2) ... Xn(qn) T(-pn) M
// is a serial model whose joint frames sit at p_i with world-aligned axes at q = 0.
#include "sinew/model/poe.hpp"

#include "sinew/error.hpp"

namespace sinew {

Model build_poe(const PoEChain& chain, const std::string& name) {
  ModelBuilder b(name);
  int frame = 0;
  Vector3 p_prev = Vector3::Zero();
  for (std::size_t k = 0; k < chain.screws.size(); ++k) {
    const Vector6& S = chain.screws[k];
    const std::string idx = std::to_string(k + 1);
    if (!S.allFinite()) throw ModelError(name, "screw " + idx, "is not finite");
    const Vector3 v = S.head<3>(), w = S.tail<3>();
    JointLimits lim = k < chain.limits.size() ? chain.limits[k] : JointLimits{};
    int jf;
    if (w.norm() > 1e-12) {
      if (std::abs(w.norm() - 1.0) > 1e-9) throw ModelError(name, "screw " + idx, "revolute axis w must be a unit vector");
      if (std::abs(w.dot(v)) > 1e-9) throw ModelError(name, "screw " + idx, "has a pitch (w . v != 0); only pure rotations and translations are joints");
      const Vector3 p = w.cross(v);  // point on the axis closest to the origin
      jf = b.add_joint(frame, JointType::Revolute, "joint" + idx, SE3(Matrix3::Identity(), p - p_prev), w, lim);
      p_prev = p;
    } else {
      if (std::abs(v.norm() - 1.0) > 1e-9) throw ModelError(name, "screw " + idx, "prismatic direction v must be a unit vector");
      jf = b.add_joint(frame, JointType::Prismatic, "joint" + idx, SE3::Identity(), v, lim);
    }
    frame = b.add_frame(jf, FrameType::Body, "link" + idx, SE3::Identity());
  }
  b.add_frame(frame, FrameType::Operational, "ee", SE3(Matrix3::Identity(), -p_prev) * chain.home);
  return b.build();
}

PoEChain poe_from_body_screws(const std::vector<Vector6>& body, const SE3& home) {
  PoEChain c;
  c.home = home;
  const Matrix6 Ad = home.action_matrix();
  for (const Vector6& B : body) c.screws.push_back(Ad * B);
  return c;
}

}  // namespace sinew
