#pragma once
// SPDX-License-Identifier: BSD-3-Clause
// Model: the immutable description of a robot: topology, joints, inertias, limits, frames and
// geometry, and the constants derived from them. Built once by a loader or builder; algorithms
// only read it.
//
// Joint 0 is the world ("universe"); parent[i] < i and joints are in depth-first order, so the
// subtree of joint i is the index range [i, subtree_end[i]). Fixed joints of a description are
// merged into their parent body and kept as frames, never lost.
#include <string>
#include <string_view>
#include <vector>

#include "sinew/model/joint.hpp"
#include "sinew/spatial/inertia.hpp"

namespace sinew {

enum class FrameType : std::uint8_t { Joint, FixedJoint, Body, Operational };
const char* frame_type_name(FrameType t);

struct Frame {
  std::string name;
  FrameType type = FrameType::Body;
  int parent_joint = 0;  ///< joint whose frame this frame is fixed to
  int parent_frame = 0;  ///< frame it was attached to in the description (for trees of frames)
  SE3 placement;         ///< pose in the parent joint frame
};

/// Visual or collision geometry, kept as a description (meshes need not exist on disk).
struct Geometry {
  enum class Shape : std::uint8_t { Box, Cylinder, Sphere, Mesh };
  std::string name;
  Shape shape = Shape::Box;
  bool collision = false;  ///< collision (true) or visual (false)
  int parent_joint = 0;
  int parent_frame = 0;    ///< body frame of the link that declared it
  SE3 placement;           ///< pose in the parent joint frame
  Vector3 size = Vector3::Zero();  ///< box: full extents; cylinder: (radius, length, 0); sphere: (radius, 0, 0)
  std::string mesh;                ///< mesh file name as written in the description
  Vector3 mesh_scale = Vector3::Ones();
};

/// q[joint] = multiplier * q[mimicked] + offset (URDF <mimic>), kept as data: the joint stays an
/// independent coordinate (as in Pinocchio's default and KDL), and apply_mimic() enforces the relation.
struct Mimic {
  int joint = 0, mimicked = 0;
  double multiplier = 1.0, offset = 0.0;
};

struct Model {
  std::string name;
  int nq = 0, nv = 0;
  std::vector<JointModel> joints;  ///< joints[0] is the world
  std::vector<Inertia> inertias;   ///< inertia of the body carried by each joint, in its frame
  std::vector<Frame> frames;       ///< frames[0] is "universe"
  std::vector<Geometry> geometries;
  std::vector<Mimic> mimics;
  std::vector<int> subtree_end;            ///< subtree of i is [i, subtree_end[i])
  std::vector<std::vector<int>> supports;  ///< joints from the root to i (excluding 0), root first
  // ---- derived by the builder (finalize) from the fields above ----
  std::vector<int> dof_parent;       ///< parent dof of each dof (-1 at a root), dof_parent[k] < k
  std::vector<int> dof_subtree_end;  ///< the dofs supported by dof k are [k, dof_subtree_end[k])
  /// inertias[i] in origin form (mass, first moment, rotational inertia about joint i's origin),
  /// the form the dynamics recursions use. refresh_inertias() after changing `inertias`.
  std::vector<OriginInertia> origin_inertias;

  VectorX lower_position_limit, upper_position_limit;  ///< nq; +-inf where unbounded
  VectorX velocity_limit, effort_limit;                ///< nv; +inf where not given
  VectorX damping, friction, armature;                 ///< nv (URDF <dynamics>)
  Motion gravity{Vector3(0, 0, -9.81), Vector3::Zero()};
  std::vector<std::string> warnings;  ///< what the loader accepted but a user should know

  int njoints() const { return static_cast<int>(joints.size()); }
  int nframes() const { return static_cast<int>(frames.size()); }
  /// Index of a joint or frame; -1 when there is none. Frames of every type share one name space;
  /// when a link and a joint have the same name, the body frame is returned.
  int find_joint(std::string_view name) const;
  int find_frame(std::string_view name) const;
  /// Same, but throw ArgumentError naming the closest existing names.
  int joint_id(std::string_view name) const;
  int frame_id(std::string_view name) const;
  /// Total mass of all bodies, including a fixed base attached to the world.
  double total_mass() const;
  /// Recomputes origin_inertias from inertias (call it after changing an inertia).
  void refresh_inertias();
  /// Recomputes subtree_end, supports, the dof topology and origin_inertias from joints and
  /// inertias (the builder's last step; a program that edits the topology calls it again).
  void finalize();
  /// Dimension checks used by the bindings and the CLI (throw ArgumentError).
  void check_q(Eigen::Index n, const char* what = "q") const;
  void check_v(Eigen::Index n, const char* what = "v") const;
};

/// True when this copy of the library was built with its debug size checks (without NDEBUG): then a
/// control-path function given vectors of the wrong size aborts with a message naming it.
bool debug_checks_enabled() noexcept;

}  // namespace sinew
