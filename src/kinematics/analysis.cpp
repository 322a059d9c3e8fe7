// SPDX-License-Identifier: BSD-3-Clause
// Manipulability, condition number, ellipsoid and singularity classes; see
// include/sinew/kinematics/analysis.hpp. Singular values come from the eigenvalues of J J^T
// (m x m, m <= 6) so that storage is fixed and nothing allocates.
#include "sinew/kinematics/analysis.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "joint_kernels.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew {

namespace {
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;

// Eigen-decomposition of A = J J^T, ascending eigenvalues clamped at zero.
struct Gram {
  Eigen::SelfAdjointEigenSolver<Small> es;
  explicit Gram(const Small& A) : es(A) {}
  double sigma(int i) const { return std::sqrt(std::max(0.0, es.eigenvalues()[i])); }
  int dim() const { return static_cast<int>(es.eigenvalues().size()); }
};

Small gram(const Eigen::Ref<const MatrixX>& J) {
  Small A(J.rows(), J.rows());
  A.noalias() = J.lazyProduct(J.transpose());
  return A;
}
}  // namespace

double manipulability(const Eigen::Ref<const MatrixX>& J) noexcept {
  const Gram g(gram(J));
  double w = 1.0;
  for (int i = 0; i < g.dim(); ++i) w *= g.sigma(i);
  return w;
}

double condition_number(const Eigen::Ref<const MatrixX>& J) noexcept {
  const Gram g(gram(J));
  const double smin = g.sigma(0), smax = g.sigma(g.dim() - 1);
  return smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
}

Ellipsoid manipulability_ellipsoid(const Eigen::Ref<const MatrixX>& J) noexcept {
  const Gram g(gram(J));
  Ellipsoid e;
  e.dim = g.dim();
  for (int i = 0; i < e.dim; ++i) {  // descending
    const int k = e.dim - 1 - i;
    e.lengths[i] = g.sigma(k);
    e.axes.col(i).head(e.dim) = g.es.eigenvectors().col(k);
  }
  return e;
}

const char* singularity_type_name(SingularityType t) {
  switch (t) {
    case SingularityType::Regular: return "regular";
    case SingularityType::AlignedAxes: return "aligned_axes";
    case SingularityType::Boundary: return "boundary";
    case SingularityType::Internal: return "internal";
  }
  return "?";
}

SingularityReport classify_singularity(const Model& model, const Data& data, int frame, double tol) noexcept {
  const Frame& f = model.frames[frame];
  const SE3 oMf = data.oMi[f.parent_joint] * f.placement;
  const std::vector<int>& chain = model.supports[f.parent_joint];
  // J J^T accumulated column by column in the LOCAL_WORLD_ALIGNED convention.
  Small A = Small::Zero(6, 6);
  for (int s : chain) {
    const JointModel& j = model.joints[s];
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      Vector6 c = data.J.col(k);
      detail::world_column_to(ReferenceFrame::LocalWorldAligned, oMf, c);
      A.noalias() += c * c.transpose();
    }
  }
  const Gram g(A);
  SingularityReport r;
  r.sigma_min = g.sigma(0);
  r.sigma_max = g.sigma(5);
  r.manipulability = 1.0;
  for (int i = 0; i < 6; ++i) r.manipulability *= g.sigma(i);
  r.lost_direction = g.es.eigenvectors().col(0);
  if (r.sigma_min >= tol * r.sigma_max) return r;

  // Aligned axes: two revolute joints on one line have parallel twist columns.
  const double scale = std::max(1e-9, r.sigma_max);
  for (std::size_t a = 0; a < chain.size(); ++a) {
    for (std::size_t b = a + 1; b < chain.size(); ++b) {
      const JointModel& ja = model.joints[chain[a]];
      const JointModel& jb = model.joints[chain[b]];
      if (!is_revolute(ja.type) || !is_revolute(jb.type)) continue;
      const Vector6 ca = data.J.col(ja.idx_v), cb = data.J.col(jb.idx_v);
      const double sign = ca.tail<3>().dot(cb.tail<3>()) >= 0 ? 1.0 : -1.0;
      if ((ca - sign * cb).norm() < 10 * tol * (1.0 + scale)) {
        r.type = SingularityType::AlignedAxes;
        r.joint_a = chain[a];
        r.joint_b = chain[b];
        return r;
      }
    }
  }
  // Boundary: the lost direction is a translation along the line from the first joint to the frame.
  const Vector3 u = r.lost_direction.head<3>();
  const Vector3 reach = oMf.translation - data.oMi[chain.front()].translation;
  if (u.norm() > 0.5 && reach.norm() > 1e-9 && std::abs(u.normalized().dot(reach.normalized())) > 0.9) {
    r.type = SingularityType::Boundary;
    return r;
  }
  r.type = SingularityType::Internal;
  return r;
}

std::vector<PathPoint> singularity_report_along(const Model& model, int frame, ConstVectorRef q0, ConstVectorRef q1,
                                                int steps, double tol) {
  if (steps < 1) throw ArgumentError("singularity_report_along: steps must be >= 1");
  if (frame < 0 || frame >= model.nframes()) throw ArgumentError("singularity_report_along: frame index out of range");
  model.check_q(q0.size(), "q0");
  model.check_q(q1.size(), "q1");
  Data data(model);
  VectorX q(model.nq);
  MatrixX J(6, model.nv);
  std::vector<PathPoint> out;
  for (int k = 0; k <= steps; ++k) {
    PathPoint p;
    p.s = static_cast<double>(k) / steps;
    interpolate(model, q0, q1, p.s, q);
    compute_joint_jacobians(model, data, q);
    update_frame_placements(model, data);
    p.report = classify_singularity(model, data, frame, tol);
    frame_jacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J);
    p.condition_number = condition_number(J);
    out.push_back(p);
  }
  return out;
}

}  // namespace sinew
