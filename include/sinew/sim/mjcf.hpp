// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// MJCF scenes through MuJoCo's own compiler (Debian libmujoco 2.2): mj_loadXML parses and compiles
// the file (defaults, classes, includes, angle units, fromto, inertia from geoms mean what they
// mean in MuJoCo), then the compiled mjModel is converted into a sinew Scene.
//
// Conversion
// - Bodies in MuJoCo's (depth-first) order. Each joint of a body becomes a sinew joint, chained in
//   the body's joint order: MuJoCo moves the body frame joint after joint about each joint's
//   anchor (jnt_pos, body frame), so joint k's frame is the body frame after joints 1..k-1
//   translated to anchor k, and the body frame is the last joint frame translated back by -anchor.
//   A body with several joints is thus a chain of sinew joints whose intermediate ones carry no
//   mass (composite inertia keeps M positive definite). A body without joints is welded to its
//   parent (a Body frame of the parent's joint).
//     free  -> FreeFlyer (q = [p, x, y, z, w]; v = [linear; angular] in the body frame)
//     hinge -> Revolute about jnt_axis, angle measured from qpos0 as MuJoCo does (placement
//              carries the rotation by -qpos0, so q means MuJoCo's qpos)
//     slide -> Prismatic along jnt_axis, from qpos0 likewise
//     ball  -> Spherical (q = x, y, z, w)
// - Inertias: body_mass at body_ipos with the principal moments body_inertia in body_iquat.
// - Joint damping, frictionloss, armature, range (limited joints), stiffness and qpos_spring.
// - Geoms: plane, sphere, box, capsule, cylinder, mesh (-> Convex with the compiled mesh_vert, in
//   the geom frame as MuJoCo keeps them); friction = geom_friction[0] (static = kinetic), solref /
//   solimp / solmix, contype / conaffinity, margin. Exclusions (<exclude>) and the parent filter.
// - option: timestep, gravity, integrator (Euler / RK4 / implicit), the contact, limit, gravity,
//   passive, frictionloss, actuation, clampctrl and filterparent disable flags. MuJoCo's solver
//   settings (solver, cone, impratio, iterations, tolerance) are not converted: the scene takes
//   sinew's SolverOptions defaults (a warning says so). Keyframes (<key>, named or "key<i>"); the
//   initial state is qpos0 with zero velocity (or the key named by MjcfOptions::keyframe).
// - Actuators with a joint transmission: motor -> Torque, position -> Position (kp), velocity ->
//   Velocity (kv), with gear, ctrlrange (ctrllimited) and forcerange (forcelimited).
// - Quaternions are converted from MuJoCo's (w, x, y, z) to sinew's (x, y, z, w); a free joint's
//   qvel (linear in the world, angular in the body frame) becomes body-frame [R^T v; w].
//
// Refused (ModelError "<file>: <element>: <feature> is not supported"): tendons, equality
// constraints, heightfield and ellipsoid geoms, mocap bodies, explicit contact <pair>s, actuators
// on tendons / sites / with activation dynamics or non-affine gains, fluid forces (density or
// viscosity), joint stiffness on ball / free joints, the override flag.
// Ignored with a warning in Scene::warnings (they do not change the dynamics): sites, sensors,
// cameras, lights, materials and textures; geoms with contype = conaffinity = 0 (visual only);
// geom condim (treated as 3: sliding friction only); geom priority and solmix are converted;
// joint-limit solref / solimp (one soft-limit setting per scene, SimOptions; a non-default
// solreflimit is also warned on stderr, once per joint; a non-default solimplimit once for all joints). Every number of the
// file must be finite: "nan", "inf" or an overflowing value refuse the file naming the element,
// attribute and value.
// <size nconmax="N"> raises SimOptions::max_contacts to N (never lowers it). MuJoCo's own
// warnings go to stderr and Scene::warnings, never to stdout.
#include <string>

#include "sinew/sim/scene.hpp"

namespace sinew::sim {

struct MjcfOptions {
  std::string keyframe;  ///< initial state from this <key> (empty: qpos0, zero velocity)
};

/// Loads an MJCF file. Throws ModelError on a file MuJoCo rejects (with MuJoCo's message) or on
/// an unsupported feature.
Scene load_mjcf(const std::string& path, const MjcfOptions& options = {});
/// Same from an XML string (MuJoCo 2.2 compiles from a file: the string goes through a temporary
/// file, so relative includes and meshes resolve against the current directory).
Scene load_mjcf_string(const std::string& xml, const MjcfOptions& options = {});

}  // namespace sinew::sim
