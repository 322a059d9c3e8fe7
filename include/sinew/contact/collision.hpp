// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Collision detection of a scene: which geoms touch, where, how deep (contact layer).
//
// CollisionWorld holds the geoms of a scene and everything that does not change between steps
// (bounding radii, the pair filter table, the broad-phase order). detect() then reads the joint
// placements of a Data (data.oMi after forward_kinematics) and fills ContactPoints:
//   broad phase   world AABBs, sweep and prune along the axis of largest spread (insertion sort
//                 from the previous step's order: O(n) on a resting scene); planes are infinite
//                 and tested against every other geom separately;
//   narrow phase  analytic routines for plane-{sphere, box, capsule, cylinder, convex}, sphere-
//                 sphere, sphere-capsule, sphere-box, capsule-capsule, box-box (separating axes
//                 and face clipping); GJK + EPA on the shapes' support functions for the rest,
//                 with a face-clipped manifold when a touching feature is a face (box face,
//                 cylinder cap, mesh face) and both ends of the overlap for parallel sides.
//   manifold      at most kMaxPairContacts points per pair: the deepest, the farthest from it,
//                 and the two that span the largest area (a box on a box keeps its 4 corners).
// One CollisionWorld per thread: detect() updates the broad-phase order and the geom poses.
// Conventions (contact/types.hpp): normal from geom a to geom b, depth > 0 penetration, depth < 0
// a gap below the pair's margin (the larger of the two geoms' margins, as MuJoCo), position
// midway between the two surfaces, frame columns (normal, t1, t2) right-handed.
//
// Filtering (a pair is tested only if all hold): the geoms are on different bodies; not both
// static (body 0); (contype_a & conaffinity_b) || (contype_b & conaffinity_a); the body pair was
// not excluded; and, with filter_parent (MuJoCo's default), neither body is the parent of the
// other, where "parent" is the nearest ancestor joint that carries a geom (so a MuJoCo body with
// several joints, converted into a chain of sinew joints, counts as one body) and the world is
// never filtered (a body still touches the ground it hangs from, as in MuJoCo).
//
// Material mixing of a pair: mu_static, mu_kinetic, restitution: the larger of the two (MuJoCo's
// rule for friction); softness: the solmix-weighted average of the two geoms' solref and solimp
// (MuJoCo's rule; equal weights by default). When the two geoms' priorities differ, the material
// of the higher-priority geom is used as it is (MuJoCo's geom priority).
#include <cstdint>
#include <span>
#include <vector>

#include "sinew/contact/geometry.hpp"
#include "sinew/model/data.hpp"

namespace sinew::contact {

/// Most contact points one pair can produce (box-box face contacts are reduced to this many).
inline constexpr int kMaxPairContacts = 4;

class CollisionWorld {
 public:
  /// Throws ArgumentError for a bad geom (negative size, missing or empty mesh, body < 0) or
  /// max_contacts < 1.
  CollisionWorld(std::vector<Geom> geoms, std::vector<ConvexMesh> meshes, int max_contacts);
  /// Also sets the model (parent filter, body indices checked against model.njoints()).
  CollisionWorld(const Model& model, std::vector<Geom> geoms, std::vector<ConvexMesh> meshes, int max_contacts,
                 bool filter_parent = true);

  /// Parent filter of MuJoCo (see the top of this file); throws if a geom's body is not a joint
  /// of the model.
  void set_model(const Model& model, bool filter_parent = true);
  /// The geoms of bodies a and b never collide (either order).
  void exclude_body_pair(int a, int b);
  /// Whether geoms i and j pass every filter (they may still be too far apart to touch).
  bool may_collide(int i, int j) const;

  /// Fills `out` with the contacts at the joint placements data.oMi (forward_kinematics first).
  /// Returns the number of contacts, at most min(max_contacts, out.size()); when more were found,
  /// returns that capacity and overflowed() is true until the next call. No allocation.
  int detect(const Model& model, const Data& data, std::span<ContactPoint> out) noexcept;
  /// The same from the joint placements themselves (oMi[j] = pose of joint j; oMi[0] the world).
  /// Geoms whose body is not in oMi are ignored and bad_input() is set.
  int detect(std::span<const SE3> oMi, std::span<ContactPoint> out) noexcept;

  bool overflowed() const { return overflow_; }
  bool bad_input() const { return bad_input_; }
  int max_contacts() const { return max_contacts_; }
  int ngeoms() const { return static_cast<int>(geoms_.size()); }
  const std::vector<Geom>& geoms() const { return geoms_; }
  /// The meshes as used: each mesh's vertices sorted, repeated ones removed.
  const std::vector<ConvexMesh>& meshes() const { return meshes_; }
  /// World poses of the geoms at the last detect().
  const std::vector<SE3>& geom_poses() const { return pose_; }
  /// Pairs that reached the narrow phase at the last detect() (broad-phase statistics).
  int narrow_pairs() const { return narrow_pairs_; }
  /// Bounding radius of geom i about its origin (infinite for a plane).
  double bounding_radius(int i) const { return radius_[static_cast<std::size_t>(i)]; }

 private:
  void build_filter();
  int narrow(int i, int j, std::span<ContactPoint> out, int n, int cap) noexcept;

  std::vector<Geom> geoms_;
  std::vector<ConvexMesh> meshes_;
  int max_contacts_ = 0;
  std::vector<double> radius_;              // bounding radius per geom
  std::vector<int> parent_body_;            // geom-carrying parent per joint (empty: no parent filter)
  std::vector<std::pair<int, int>> excluded_;
  std::vector<std::uint8_t> allowed_;       // ngeoms^2 pair filter
  std::vector<int> planes_, movable_;       // plane geoms; the other geoms
  std::vector<SE3> pose_;                   // world pose per geom
  std::vector<Vector3> lo_, hi_;            // world AABB per geom (margin included)
  std::vector<int> order_[3];               // sweep-and-prune order per axis (warm started)
  int max_body_ = 0;
  int narrow_pairs_ = 0;
  bool overflow_ = false, bad_input_ = false;
};

}  // namespace sinew::contact
