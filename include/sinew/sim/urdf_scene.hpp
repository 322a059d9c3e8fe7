// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A URDF robot on a ground plane, as a simulator Scene.
//   collision geometry (Model::geometries with collision = true):
//     box (full extents) -> Box (half extents); cylinder (radius, length) -> Cylinder (radius,
//     half-length; both along the local z axis); sphere -> Sphere;
//     mesh -> Convex with the vertices of the STL file when it can be found (absolute path or
//     relative to the URDF's directory; package:// URIs are not resolved), otherwise the
//     equivalent-inertia box of the link that declared it (the uniform box with that link's mass
//     and principal moments, at its centre of mass and principal axes), with a warning.
//   ground: an infinite plane z = 0 ("ground", static). Robot geoms collide with the ground only
//     (contype 1 / conaffinity 2 against the ground's 2 / 1) unless self_collision is set.
//   initial state: the neutral configuration raised to `height` (free-flyer base), at rest.
//   materials: every geom gets `material` (mu 0.8 by default).
#include <string>

#include "sinew/sim/scene.hpp"

namespace sinew::sim {

struct UrdfSceneOptions {
  bool free_flyer = true;       ///< floating base (a fixed base hangs from the world)
  double height = 0.5;          ///< initial base height (free flyer)
  bool self_collision = false;  ///< robot geoms also collide with each other (parent filter on)
  contact::Material material = {0.8, 0.8, 0.0, {}};
};

/// Throws ModelError for a bad URDF (sinew::load_urdf) or a mesh it cannot read.
Scene scene_from_urdf(const std::string& path, const UrdfSceneOptions& options = {});

}  // namespace sinew::sim
