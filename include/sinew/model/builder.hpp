// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// ModelBuilder: the one way every loader (URDF, DH, PoE) assembles a Model. It keeps joints in
// depth-first order, merges fixed joints into their parent body as frames, and fills the limit
// vectors, supports and subtrees when finished.
#include <limits>
#include <string>

#include "sinew/model/model.hpp"

namespace sinew {

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
  double damping = 0.0, friction = 0.0, armature = 0.0;
};

class ModelBuilder {
 public:
  /// `source` (a file name) starts every error message; the model name when empty.
  explicit ModelBuilder(std::string name, std::string source = {});

  /// Adds a moving joint with its body frame; returns the new joint's index. parent_frame is
  /// the frame the joint hangs from (0 for the world). The joint type's fast path (x, y, z axis)
  /// is chosen here from the axis; for free flyers and planar joints the limits apply to translation.
  int add_joint(int parent_frame, JointType type, const std::string& name, const SE3& placement_in_parent_frame,
                const Vector3& axis = Vector3::UnitZ(), const JointLimits& limits = {}, bool unbounded = false);
  /// Adds a frame fixed to parent_frame (a fixed joint, a link or a user frame); returns its index.
  int add_frame(int parent_frame, FrameType type, const std::string& name, const SE3& placement_in_parent_frame);
  /// Adds a body inertia expressed in the given frame to the joint that frame moves with.
  void add_inertia(int frame, const Inertia& inertia_in_frame);
  void add_geometry(int frame, Geometry g);  ///< g.placement is in `frame`
  void add_mimic(const std::string& joint, const std::string& mimicked, double multiplier, double offset);
  void warn(std::string message) { model_.warnings.push_back(std::move(message)); }
  int find_frame(std::string_view name) const { return model_.find_frame(name); }
  const Model& model() const { return model_; }

  /// Finishes the model: index ranges, limit vectors, supports, subtrees. Joints must have been
  /// added parents first (any order in which each parent precedes its children).
  Model build();

 private:
  Model model_;
  std::string source_;
  std::vector<JointLimits> limits_;
  struct PendingMimic {
    std::string joint, mimicked;
    double multiplier, offset;
  };
  std::vector<PendingMimic> mimics_;
};

}  // namespace sinew
