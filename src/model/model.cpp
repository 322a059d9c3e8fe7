// SPDX-License-Identifier: BSD-3-Clause
// Model queries, joint-type tables and the Data constructor.
#include "sinew/model/model.hpp"

#include <algorithm>

#include "sinew/error.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

const char* joint_type_name(JointType t, bool unbounded) {
  switch (t) {
    case JointType::RevoluteX:
    case JointType::RevoluteY:
    case JointType::RevoluteZ:
    case JointType::Revolute: return unbounded ? "continuous" : "revolute";
    case JointType::PrismaticX:
    case JointType::PrismaticY:
    case JointType::PrismaticZ:
    case JointType::Prismatic: return "prismatic";
    case JointType::Spherical: return "spherical";
    case JointType::Planar: return "planar";
    case JointType::FreeFlyer: return "free_flyer";
    case JointType::Universe: return "universe";
  }
  return "?";
}

int joint_nq(JointType t) {
  switch (t) {
    case JointType::Spherical: return 4;
    case JointType::Planar: return 3;
    case JointType::FreeFlyer: return 7;
    case JointType::Universe: return 0;
    default: return 1;
  }
}

int joint_nv(JointType t) {
  switch (t) {
    case JointType::Spherical: return 3;
    case JointType::Planar: return 3;
    case JointType::FreeFlyer: return 6;
    case JointType::Universe: return 0;
    default: return 1;
  }
}

const char* frame_type_name(FrameType t) {
  switch (t) {
    case FrameType::Joint: return "joint";
    case FrameType::FixedJoint: return "fixed_joint";
    case FrameType::Body: return "body";
    case FrameType::Operational: return "operational";
  }
  return "?";
}

int Model::find_joint(std::string_view n) const {
  for (int i = 0; i < njoints(); ++i)
    if (joints[i].name == n) return i;
  return -1;
}

int Model::find_frame(std::string_view n) const {
  int found = -1;
  for (int i = 0; i < nframes(); ++i) {
    if (frames[i].name != n) continue;
    if (frames[i].type == FrameType::Body) return i;
    if (found < 0) found = i;
  }
  return found;
}

namespace {
// Levenshtein distance, for "did you mean" hints in error messages.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

template <class Names>
std::string closest_names(std::string_view name, const Names& names) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& n : names) scored.emplace_back(edit_distance(name, n), n);
  std::sort(scored.begin(), scored.end());
  std::string out;
  for (std::size_t i = 0; i < scored.size() && i < 3; ++i) out += (i ? ", " : "") + scored[i].second;
  return out;
}
}  // namespace

int Model::joint_id(std::string_view n) const {
  const int id = find_joint(n);
  if (id >= 0) return id;
  std::vector<std::string> names;
  for (const auto& j : joints) names.push_back(j.name);
  throw ArgumentError("unknown joint '" + std::string(n) + "' in model '" + name + "' (closest: " +
                      closest_names(n, names) + ")");
}

int Model::frame_id(std::string_view n) const {
  const int id = find_frame(n);
  if (id >= 0) return id;
  std::vector<std::string> names;
  for (const auto& f : frames) names.push_back(f.name);
  throw ArgumentError("unknown frame '" + std::string(n) + "' in model '" + name + "' (closest: " +
                      closest_names(n, names) + ")");
}

double Model::total_mass() const {
  double m = 0.0;
  for (const auto& I : inertias) m += I.mass;
  return m;
}

void Model::check_q(Eigen::Index n, const char* what) const {
  if (n != nq)
    throw ArgumentError(std::string(what) + " has " + std::to_string(n) + " entries, model '" + name + "' has nq = " +
                        std::to_string(nq));
}

void Model::check_v(Eigen::Index n, const char* what) const {
  if (n != nv)
    throw ArgumentError(std::string(what) + " has " + std::to_string(n) + " entries, model '" + name + "' has nv = " +
                        std::to_string(nv));
}

bool debug_checks_enabled() noexcept {
#ifndef NDEBUG
  return true;
#else
  return false;
#endif
}

void Model::refresh_inertias() {
  origin_inertias.clear();
  origin_inertias.reserve(inertias.size());
  for (const Inertia& Y : inertias) origin_inertias.emplace_back(Y);
}

void Model::finalize() {
  const int n = njoints();
  subtree_end.assign(n, 0);
  for (int i = n - 1; i >= 0; --i) {
    subtree_end[i] = std::max(subtree_end[i], i + 1);
    if (i > 0) subtree_end[joints[i].parent] = std::max(subtree_end[joints[i].parent], subtree_end[i]);
  }
  supports.assign(n, {});
  for (int i = 1; i < n; ++i) {
    supports[i] = supports[joints[i].parent];
    supports[i].push_back(i);
  }
  dof_parent.assign(nv, -1);
  dof_subtree_end.assign(nv, nv);
  for (int i = 1; i < n; ++i) {
    const JointModel& j = joints[i];
    const JointModel& p = joints[j.parent];
    const int end_joint = subtree_end[i];
    const int end_dof = end_joint < n ? joints[end_joint].idx_v : nv;
    for (int k = 0; k < j.nv; ++k) {
      dof_parent[j.idx_v + k] = k > 0 ? j.idx_v + k - 1 : (j.parent == 0 ? -1 : p.idx_v + p.nv - 1);
      dof_subtree_end[j.idx_v + k] = end_dof;
    }
  }
  refresh_inertias();
}

DerivativeData::DerivativeData(const Model& model)
    : dVdq(Matrix6X::Zero(6, model.nv)),
      dAdq(Matrix6X::Zero(6, model.nv)),
      dAdv(Matrix6X::Zero(6, model.nv)),
      dFdq(Matrix6X::Zero(6, model.nv)),
      dFdv(Matrix6X::Zero(6, model.nv)),
      dFda(Matrix6X::Zero(6, model.nv)),
      oa_gf(model.njoints(), Vector6::Zero()),
      of(model.njoints(), Vector6::Zero()),
      dtau_dq(MatrixX::Zero(model.nv, model.nv)),
      dtau_dv(MatrixX::Zero(model.nv, model.nv)),
      ddq_dq(MatrixX::Zero(model.nv, model.nv)),
      ddq_dv(MatrixX::Zero(model.nv, model.nv)) {}

Data::Data(const Model& model)
    : liMi(model.njoints()),
      oMi(model.njoints()),
      oMf(model.nframes()),
      v(model.njoints()),
      a(model.njoints()),
      ov(model.njoints()),
      J(Matrix6X::Zero(6, model.nv)),
      dJ(Matrix6X::Zero(6, model.nv)),
      mass(model.njoints(), 0.0),
      com(model.njoints(), Vector3::Zero()),
      Jcom(Matrix3X::Zero(3, model.nv)),
      f(model.njoints()),
      tau(VectorX::Zero(model.nv)),
      nle(VectorX::Zero(model.nv)),
      g(VectorX::Zero(model.nv)),
      M(MatrixX::Zero(model.nv, model.nv)),
      Ycrb(model.njoints()),
      Ltdl(MatrixX::Zero(model.nv, model.nv)),
      Minv(MatrixX::Zero(model.nv, model.nv)),
      Wt(MatrixX::Zero(model.nv, model.nv)),
      ddq(VectorX::Zero(model.nv)),
      Yaba(model.njoints(), Matrix6::Zero()),
      pA(model.njoints()),
      c(model.njoints()),
      U(Matrix6X::Zero(6, model.nv)),
      Dinv(model.njoints(), Matrix6::Zero()),
      u(VectorX::Zero(model.nv)),
      Ag(Matrix6X::Zero(6, model.nv)),
      Ig(Matrix6::Zero()),
      oYcrb(model.njoints()),
      C(MatrixX::Zero(model.nv, model.nv)),
      oB(model.njoints(), Matrix6::Zero()),
      oYmat(model.njoints(), Matrix6::Zero()),
      tmp(VectorX::Zero(model.nv)) {}

DerivativeData& Data::reserve_derivatives(const Model& model) {
  if (!derivatives || derivatives->dtau_dq.rows() != model.nv) derivatives.emplace(model);
  return *derivatives;
}

Layout layout_of_library() noexcept { return layout_here(); }

}  // namespace sinew
