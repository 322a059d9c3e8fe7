// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the collision part of the contact layer (sinew.contact): geoms, meshes,
// CollisionWorld.detect (a list of contact dicts), the friction cones and the contact wrench cone.
// Bad input raises ValueError (sinew::ArgumentError).
#include "bindings.hpp"
#include "sinew/contact/collision.hpp"
#include "sinew/contact/friction_cone.hpp"
#include "sinew/error.hpp"

namespace sinew::python {

namespace {
using namespace sinew::contact;

py::dict contact_dict(const ContactPoint& c) {
  py::dict d;
  d["geom_a"] = c.geom_a, d["geom_b"] = c.geom_b, d["body_a"] = c.body_a, d["body_b"] = c.body_b;
  d["position"] = Vector3(c.position), d["normal"] = Vector3(c.normal), d["frame"] = Matrix3(c.frame);
  d["depth"] = c.depth, d["margin"] = c.margin, d["mu_static"] = c.mu_static, d["mu_kinetic"] = c.mu_kinetic, d["restitution"] = c.restitution;
  return d;
}

py::list run_detect(CollisionWorld& w, std::span<const SE3> oMi) {
  std::vector<ContactPoint> out(static_cast<std::size_t>(w.max_contacts()));
  const int n = w.detect(oMi, out);
  py::list l;
  for (int k = 0; k < n; ++k) l.append(contact_dict(out[static_cast<std::size_t>(k)]));
  return l;
}
}  // namespace

void bind_contact(py::module_& m) {
  py::module_ c = m.def_submodule("contact", "collision geometry and detection, friction cones");
  py::enum_<Shape>(c, "Shape")
      .value("PLANE", Shape::Plane)
      .value("SPHERE", Shape::Sphere)
      .value("BOX", Shape::Box)
      .value("CAPSULE", Shape::Capsule)
      .value("CYLINDER", Shape::Cylinder)
      .value("CONVEX", Shape::Convex);
  py::class_<Material>(c, "Material")
      .def(py::init<>())
      .def_readwrite("mu_static", &Material::mu_static)
      .def_readwrite("mu_kinetic", &Material::mu_kinetic)
      .def_readwrite("restitution", &Material::restitution);
  py::class_<ConvexMesh>(c, "ConvexMesh", "convex polytope given by its vertices (local frame), n x 3")
      .def(py::init([](const std::string& name, const Eigen::Matrix<double, Eigen::Dynamic, 3>& v) {
             ConvexMesh mesh;
             mesh.name = name;
             for (Eigen::Index i = 0; i < v.rows(); ++i) mesh.vertices.emplace_back(v.row(i).transpose());
             return mesh;
           }),
           py::arg("name"), py::arg("vertices"))
      .def_readonly("name", &ConvexMesh::name)
      .def_property_readonly("vertices", [](const ConvexMesh& mesh) {
        Eigen::Matrix<double, Eigen::Dynamic, 3> v(static_cast<Eigen::Index>(mesh.vertices.size()), 3);
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) v.row(static_cast<Eigen::Index>(i)) = mesh.vertices[i].transpose();
        return v;
      });
  py::class_<Geom>(c, "Geom", "collision geom: sizes are half-extents (sphere r; box hx hy hz; capsule/cylinder r, half-length along local z)")
      .def(py::init([](Shape shape, const Vector3& size, int body, const SE3& placement, int mesh) {
             Geom g;
             g.shape = shape, g.size = size, g.body = body, g.placement = placement, g.mesh = mesh;
             return g;
           }),
           py::arg("shape"), py::arg("size") = Vector3(Vector3::Zero()), py::arg("body") = 0, py::arg("placement") = SE3(),
           py::arg("mesh") = -1)
      .def_readwrite("name", &Geom::name)
      .def_readwrite("shape", &Geom::shape)
      .def_readwrite("body", &Geom::body)
      .def_readwrite("placement", &Geom::placement)
      .def_readwrite("size", &Geom::size)
      .def_readwrite("mesh", &Geom::mesh)
      .def_readwrite("material", &Geom::material)
      .def_readwrite("contype", &Geom::contype)
      .def_readwrite("conaffinity", &Geom::conaffinity)
      .def_readwrite("margin", &Geom::margin)
      .def_readwrite("gap", &Geom::gap);
  py::class_<CollisionWorld>(c, "CollisionWorld")
      .def(py::init<std::vector<Geom>, std::vector<ConvexMesh>, int>(), py::arg("geoms"), py::arg("meshes") = std::vector<ConvexMesh>{},
           py::arg("max_contacts") = 256)
      .def(py::init<const Model&, std::vector<Geom>, std::vector<ConvexMesh>, int, bool>(), py::arg("model"), py::arg("geoms"),
           py::arg("meshes") = std::vector<ConvexMesh>{}, py::arg("max_contacts") = 256, py::arg("filter_parent") = true)
      .def("exclude_body_pair", &CollisionWorld::exclude_body_pair)
      .def("may_collide", &CollisionWorld::may_collide)
      .def(
          "detect",
          [](CollisionWorld& w, const Model& model, const Data& data) {
            check_data(model, data);
            return run_detect(w, data.oMi);
          },
          py::arg("model"), py::arg("data"), "contacts at data.oMi (after forward_kinematics): a list of dicts")
      .def(
          "detect_poses", [](CollisionWorld& w, const std::vector<SE3>& oMi) { return run_detect(w, oMi); }, py::arg("oMi"),
          "contacts with joint placements given directly (oMi[0] the world)")
      .def_property_readonly("overflowed", &CollisionWorld::overflowed)
      .def_property_readonly("ngeoms", &CollisionWorld::ngeoms)
      .def_property_readonly("max_contacts", &CollisionWorld::max_contacts);

  py::enum_<PyramidFit>(c, "PyramidFit").value("INSCRIBED", PyramidFit::Inscribed).value("CIRCUMSCRIBED", PyramidFit::Circumscribed);
  c.def(
      "friction_pyramid",
      [](double mu, int facets, PyramidFit fit) {
        const FrictionPyramid p = friction_pyramid(mu, facets, fit);
        MatrixX g(facets, 3), a(facets, 3);
        for (int i = 0; i < facets; ++i) {
          g.row(i) = p.generators[static_cast<std::size_t>(i)].transpose();
          a.row(i) = p.facet_normals[static_cast<std::size_t>(i)].transpose();
        }
        py::dict d;
        d["generators"] = g, d["facet_normals"] = a, d["edge_mu"] = p.edge_mu, d["inscribed_mu"] = p.inscribed_mu;
        return d;
      },
      py::arg("mu"), py::arg("facets"), py::arg("fit") = PyramidFit::Inscribed,
      "pyramid of 4, 8 or 16 facets in the contact frame (n, t1, t2): generators and unit inward facet normals (rows)");
  c.def("inscribed_friction", &inscribed_friction, py::arg("mu"), py::arg("facets"));
  c.def("project_friction_cone", &project_friction_cone, py::arg("f"), py::arg("mu"), "projection of (fn, ft1, ft2) onto ||ft|| <= mu fn");
  c.def("contact_wrench_cone", &contact_wrench_cone, py::arg("half_x"), py::arg("half_y"), py::arg("mu"),
        "16 x 6 U with U [f; tau] <= 0 for the wrenches a rectangular contact can transmit");
}

}  // namespace sinew::python
