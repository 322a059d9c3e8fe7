// SPDX-License-Identifier: BSD-3-Clause
// A URDF robot on a ground plane (include/sinew/sim/urdf_scene.hpp).
#include "sinew/sim/urdf_scene.hpp"

#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::sim {

namespace {

namespace fs = std::filesystem;

// Binary or ASCII STL: the triangle vertices, scaled (duplicates are harmless: the collision layer
// takes the convex hull). Empty when the file cannot be read.
std::vector<Vector3> read_stl(const fs::path& path, const Vector3& scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Vector3> v;
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n)) {
      for (std::uint32_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
          float x[3];
          std::memcpy(x, bytes.data() + 84 + 50 * t + 12 + 12 * k, 12);
          v.emplace_back(scale.x() * x[0], scale.y() * x[1], scale.z() * x[2]);
        }
      return v;
    }
  }
  std::istringstream is(bytes);
  std::string word;
  while (is >> word)
    if (word == "vertex") {
      double x, y, z;
      if (is >> x >> y >> z) v.emplace_back(scale.x() * x, scale.y() * y, scale.z() * z);
    }
  return v;
}

struct LinkInertial {
  double mass = 0.0;
  SE3 pose;
  Matrix3 I = Matrix3::Zero();
};

// <link><inertial> of every link (the Model merges fixed links, the fallback box needs each one).
std::map<std::string, LinkInertial> link_inertials(const std::string& path) {
  std::map<std::string, LinkInertial> out;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) return out;
  const auto* robot = doc.FirstChildElement("robot");
  for (const auto* l = robot ? robot->FirstChildElement("link") : nullptr; l; l = l->NextSiblingElement("link")) {
    const auto* in = l->FirstChildElement("inertial");
    if (!in || !l->Attribute("name")) continue;
    LinkInertial li;
    if (const auto* m = in->FirstChildElement("mass")) li.mass = m->DoubleAttribute("value");
    if (const auto* o = in->FirstChildElement("origin")) {
      double xyz[3] = {0, 0, 0}, rpy[3] = {0, 0, 0};
      if (const char* s = o->Attribute("xyz")) std::sscanf(s, "%lf %lf %lf", &xyz[0], &xyz[1], &xyz[2]);
      if (const char* s = o->Attribute("rpy")) std::sscanf(s, "%lf %lf %lf", &rpy[0], &rpy[1], &rpy[2]);
      const Matrix3 R = (Eigen::AngleAxisd(rpy[2], Vector3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vector3::UnitY()) *
                         Eigen::AngleAxisd(rpy[0], Vector3::UnitX()))
                            .toRotationMatrix();
      li.pose = SE3(R, Vector3(xyz[0], xyz[1], xyz[2]));
    }
    if (const auto* i = in->FirstChildElement("inertia")) {
      const double ixx = i->DoubleAttribute("ixx"), iyy = i->DoubleAttribute("iyy"), izz = i->DoubleAttribute("izz");
      const double ixy = i->DoubleAttribute("ixy"), ixz = i->DoubleAttribute("ixz"), iyz = i->DoubleAttribute("iyz");
      li.I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    }
    out[l->Attribute("name")] = li;
  }
  return out;
}

// Uniform box with mass m and principal moments I1..I3: I1 = m (b^2 + c^2) / 12, ... so
// a^2 = 6 (I2 + I3 - I1) / m. Returns the half extents and the pose (link frame).
bool equivalent_box(const LinkInertial& li, Vector3& half, SE3& pose) {
  if (!(li.mass > 0)) return false;
  Eigen::SelfAdjointEigenSolver<Matrix3> es(li.I);
  const Vector3 I = es.eigenvalues();
  Matrix3 R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  for (int k = 0; k < 3; ++k) {
    const double s = 6.0 * (I.sum() - 2.0 * I[k]) / li.mass;
    half[k] = 0.5 * std::sqrt(std::max(s, 0.0));
  }
  half = half.cwiseMax(1e-3);
  pose = li.pose * SE3(R, Vector3::Zero());
  return true;
}

}  // namespace

Scene scene_from_urdf(const std::string& path, const UrdfSceneOptions& o) {
  Scene s;
  s.model = load_urdf(path, UrdfOptions{o.free_flyer, false});
  s.name = s.model.name;
  s.source = path;
  const Model& m = s.model;
  const fs::path dir = fs::path(path).parent_path();
  std::map<std::string, LinkInertial> inertials;
  // ground first: geom 0
  contact::Geom ground;
  ground.name = "ground";
  ground.shape = contact::Shape::Plane;
  ground.material = o.material;
  ground.contype = 2, ground.conaffinity = 1;
  if (o.self_collision) ground.contype = ground.conaffinity = 1;
  s.geoms.push_back(ground);
  for (const Geometry& g : m.geometries) {
    if (!g.collision) continue;
    contact::Geom geom;
    geom.name = g.name;
    geom.body = g.parent_joint;
    geom.placement = g.placement;
    geom.material = o.material;
    if (!o.self_collision) geom.contype = 1, geom.conaffinity = 2;
    switch (g.shape) {
      case Geometry::Shape::Box: geom.shape = contact::Shape::Box, geom.size = 0.5 * g.size; break;
      case Geometry::Shape::Cylinder: geom.shape = contact::Shape::Cylinder, geom.size = Vector3(g.size[0], 0.5 * g.size[1], 0); break;
      case Geometry::Shape::Sphere: geom.shape = contact::Shape::Sphere, geom.size = Vector3(g.size[0], 0, 0); break;
      case Geometry::Shape::Mesh: {
        fs::path p = g.mesh;
        if (p.is_relative()) p = dir / p;
        std::vector<Vector3> verts;
        if (g.mesh.rfind("package://", 0) != 0 && fs::is_regular_file(p)) verts = read_stl(p, g.mesh_scale);
        if (!verts.empty()) {
          geom.shape = contact::Shape::Convex;
          geom.mesh = static_cast<int>(s.meshes.size());
          s.meshes.push_back(contact::ConvexMesh{g.mesh, std::move(verts)});
          break;
        }
        if (inertials.empty()) inertials = link_inertials(path);
        const std::string& link = m.frames[static_cast<std::size_t>(g.parent_frame)].name;
        Vector3 half;
        SE3 pose;
        if (!inertials.count(link) || !equivalent_box(inertials[link], half, pose)) {
          s.warnings.push_back("geometry '" + g.name + "': mesh '" + g.mesh + "' not readable and link '" + link +
                               "' has no mass: no collision geometry");
          continue;
        }
        geom.shape = contact::Shape::Box;
        geom.size = half;
        // g.placement is the mesh's pose in the joint frame; the box sits at the link's inertia
        const Frame& lf = m.frames[static_cast<std::size_t>(g.parent_frame)];
        geom.placement = lf.placement * pose;
        s.warnings.push_back("geometry '" + g.name + "': mesh '" + g.mesh + "' not readable, approximated by link '" +
                             link + "''s equivalent-inertia box");
        break;
      }
    }
    s.geoms.push_back(std::move(geom));
  }
  for (int f = 1; f < m.nframes(); ++f)
    if (m.frames[static_cast<std::size_t>(f)].type == FrameType::Body) {
      s.body_names.push_back(m.frames[static_cast<std::size_t>(f)].name);
      s.body_frames.push_back(f);
    }
  s.stiffness = VectorX::Zero(m.nv);
  s.q0 = neutral(m);
  s.q_spring = s.q0;
  if (o.free_flyer) s.q0[2] = o.height;
  s.v0 = VectorX::Zero(m.nv);
  s.validate();
  return s;
}

}  // namespace sinew::sim
