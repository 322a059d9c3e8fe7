#pragma once
// Model: the immutable description of a robot (DESIGN.md "Model and Data").
//
// Joint 0 is the world ("universe"); parent[i] < i and joints are in depth-first order, so the
// subtree of joint i is the index range [i, subtree_end[i]). Fixed joints of a description are
// merged into their parent body and kept as frames, never lost (LESSONS.md 15).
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
  /// Dimension checks used by the bindings and the CLI (throw ArgumentError).
  void check_q(Eigen::Index n, const char* what = "q") const;
  void check_v(Eigen::Index n, const char* what = "v") const;
};

}  // namespace sinew
