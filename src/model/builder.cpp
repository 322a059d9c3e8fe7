// SPDX-License-Identifier: BSD-3-Clause
// ModelBuilder: assembles a Model joint by joint (see include/sinew/model/builder.hpp).
#include "sinew/model/builder.hpp"

#include <cmath>

#include "sinew/error.hpp"

namespace sinew {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

JointType fast_path(JointType type, const Vector3& axis) {
  const double tol = 1e-12;
  const int base = is_revolute(type) ? 0 : 4;
  if ((axis - Vector3::UnitX()).norm() < tol) return static_cast<JointType>(base + 0);
  if ((axis - Vector3::UnitY()).norm() < tol) return static_cast<JointType>(base + 1);
  if ((axis - Vector3::UnitZ()).norm() < tol) return static_cast<JointType>(base + 2);
  return static_cast<JointType>(base + 3);
}
}  // namespace

ModelBuilder::ModelBuilder(std::string name, std::string source) : source_(std::move(source)) {
  model_.name = std::move(name);
  if (source_.empty()) source_ = model_.name;
  JointModel universe;
  universe.name = "universe";
  model_.joints.push_back(universe);
  model_.inertias.emplace_back();
  limits_.emplace_back();
  model_.frames.push_back(Frame{"universe", FrameType::Body, 0, 0, SE3::Identity()});
}

int ModelBuilder::add_joint(int parent_frame, JointType type, const std::string& name, const SE3& placement,
                            const Vector3& axis, const JointLimits& limits, bool unbounded) {
  const Frame& pf = model_.frames.at(parent_frame);
  JointModel j;
  j.name = name;
  j.parent = pf.parent_joint;
  j.placement = pf.placement * placement;
  j.unbounded = unbounded;
  j.nq = joint_nq(type);
  j.nv = joint_nv(type);
  if (is_revolute(type) || is_prismatic(type)) {
    const double n = axis.norm();
    if (!(n > 1e-12) || !std::isfinite(n)) throw ModelError(source_, "joint '" + name + "'", "axis has zero length");
    j.axis = axis / n;
    j.type = fast_path(type, j.axis);
  } else {
    j.type = type;
  }
  model_.joints.push_back(j);
  model_.inertias.emplace_back();
  limits_.push_back(limits);
  const int id = static_cast<int>(model_.joints.size()) - 1;
  model_.frames.push_back(Frame{name, FrameType::Joint, id, parent_frame, SE3::Identity()});
  return static_cast<int>(model_.frames.size()) - 1;
}

int ModelBuilder::add_frame(int parent_frame, FrameType type, const std::string& name, const SE3& placement) {
  const Frame& pf = model_.frames.at(parent_frame);
  model_.frames.push_back(Frame{name, type, pf.parent_joint, parent_frame, pf.placement * placement});
  return static_cast<int>(model_.frames.size()) - 1;
}

void ModelBuilder::add_inertia(int frame, const Inertia& I) {
  const Frame& f = model_.frames.at(frame);
  model_.inertias[f.parent_joint] += I.transformed(f.placement);
}

void ModelBuilder::add_geometry(int frame, Geometry g) {
  const Frame& f = model_.frames.at(frame);
  g.parent_joint = f.parent_joint;
  g.parent_frame = frame;
  g.placement = f.placement * g.placement;
  model_.geometries.push_back(std::move(g));
}

void ModelBuilder::add_mimic(const std::string& joint, const std::string& mimicked, double multiplier,
                             double offset) {
  mimics_.push_back({joint, mimicked, multiplier, offset});
}

Model ModelBuilder::build() {
  Model& m = model_;
  const int n = m.njoints();
  // Depth-first order check: each joint's parent is the previous joint or one of its ancestors.
  for (int i = 1; i < n; ++i) {
    int k = i - 1;
    while (k > 0 && k != m.joints[i].parent) k = m.joints[k].parent;
    if (k != m.joints[i].parent)
      throw ModelError(source_, "joint '" + m.joints[i].name + "'", "joints were not added in depth-first order");
  }
  m.nq = m.nv = 0;
  for (int i = 1; i < n; ++i) {
    m.joints[i].idx_q = m.nq;
    m.joints[i].idx_v = m.nv;
    m.nq += m.joints[i].nq;
    m.nv += m.joints[i].nv;
  }
  m.lower_position_limit = VectorX::Constant(m.nq, -kInf);
  m.upper_position_limit = VectorX::Constant(m.nq, kInf);
  m.velocity_limit = VectorX::Constant(m.nv, kInf);
  m.effort_limit = VectorX::Constant(m.nv, kInf);
  m.damping = VectorX::Zero(m.nv);
  m.friction = VectorX::Zero(m.nv);
  m.armature = VectorX::Zero(m.nv);
  for (int i = 1; i < n; ++i) {
    const JointModel& j = m.joints[i];
    const JointLimits& L = limits_[i];
    const int iq = j.idx_q, iv = j.idx_v;
    switch (j.type) {
      case JointType::FreeFlyer:
      case JointType::Planar:
        for (int k = 0; k < (j.type == JointType::FreeFlyer ? 3 : 2); ++k) {
          m.lower_position_limit[iq + k] = L.lower;
          m.upper_position_limit[iq + k] = L.upper;
        }
        if (j.type == JointType::FreeFlyer) {
          m.lower_position_limit.segment<4>(iq + 3).setConstant(-1.0);
          m.upper_position_limit.segment<4>(iq + 3).setConstant(1.0);
        }
        break;
      case JointType::Spherical:
        m.lower_position_limit.segment<4>(iq).setConstant(-1.0);
        m.upper_position_limit.segment<4>(iq).setConstant(1.0);
        break;
      default:
        if (!j.unbounded) {
          m.lower_position_limit[iq] = L.lower;
          m.upper_position_limit[iq] = L.upper;
        }
        m.velocity_limit[iv] = L.velocity;
        m.effort_limit[iv] = L.effort;
        m.damping[iv] = L.damping;
        m.friction[iv] = L.friction;
        m.armature[iv] = L.armature;
    }
  }
  m.finalize();
  m.mimics.clear();
  for (const auto& pm : mimics_) {
    const int a = m.find_joint(pm.joint), b = m.find_joint(pm.mimicked);
    if (b < 0) throw ModelError(source_, "joint '" + pm.joint + "' <mimic>", "mimicked joint '" + pm.mimicked + "' does not exist");
    if (a < 0 || m.joints[a].nq != 1 || m.joints[b].nq != 1)
      throw ModelError(source_, "joint '" + pm.joint + "' <mimic>",
                       "mimicked joint '" + pm.mimicked + "' must be a moving one-dof joint, as the mimic joint");
    if (a == b) throw ModelError(source_, "joint '" + pm.joint + "' <mimic>", "a joint cannot mimic itself");
    m.mimics.push_back({a, b, pm.multiplier, pm.offset});
  }
  return std::move(model_);
}

}  // namespace sinew
