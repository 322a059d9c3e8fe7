// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the model layer: loading, builders, Model, Data and configuration space.
#include "bindings.hpp"
#include "sinew/model/srdf.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/screws.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/dh.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::python {

namespace {
void check_q(const Model& m, VecIn q) { m.check_q(q.size()); }
void check_v(const Model& m, VecIn v) { m.check_v(v.size()); }
}  // namespace

void bind_model(py::module_& m) {
  py::class_<JointModel>(m, "Joint")
      .def_readonly("name", &JointModel::name)
      .def_property_readonly("type", [](const JointModel& j) { return joint_type_name(j.type, j.unbounded); })
      .def_readonly("parent", &JointModel::parent)
      .def_readonly("idx_q", &JointModel::idx_q)
      .def_readonly("idx_v", &JointModel::idx_v)
      .def_readonly("nq", &JointModel::nq)
      .def_readonly("nv", &JointModel::nv)
      .def_readonly("axis", &JointModel::axis)
      .def_readonly("placement", &JointModel::placement);
  py::class_<Frame>(m, "Frame")
      .def_readonly("name", &Frame::name)
      .def_property_readonly("type", [](const Frame& f) { return frame_type_name(f.type); })
      .def_readonly("parent_joint", &Frame::parent_joint)
      .def_readonly("placement", &Frame::placement);
  py::class_<Geometry>(m, "Geometry")
      .def_readonly("name", &Geometry::name)
      .def_property_readonly("shape", [](const Geometry& g) {
        switch (g.shape) {
          case Geometry::Shape::Box: return "box";
          case Geometry::Shape::Cylinder: return "cylinder";
          case Geometry::Shape::Sphere: return "sphere";
          case Geometry::Shape::Mesh: return "mesh";
        }
        return "?";
      })
      .def_readonly("collision", &Geometry::collision)
      .def_readonly("parent_joint", &Geometry::parent_joint)
      .def_readonly("placement", &Geometry::placement)
      .def_readonly("size", &Geometry::size)
      .def_readonly("mesh", &Geometry::mesh);

  py::class_<Model>(m, "Model", "Immutable robot description. q has nq entries, v nv.")
      .def_readonly("name", &Model::name)
      .def_readonly("nq", &Model::nq)
      .def_readonly("nv", &Model::nv)
      .def_property_readonly("njoints", &Model::njoints)
      .def_property_readonly("nframes", &Model::nframes)
      .def_readonly("joints", &Model::joints)
      .def_readonly("frames", &Model::frames)
      .def_readonly("inertias", &Model::inertias)
      .def_readonly("geometries", &Model::geometries)
      .def_readonly("warnings", &Model::warnings)
      .def_readonly("lower_position_limit", &Model::lower_position_limit)
      .def_readonly("upper_position_limit", &Model::upper_position_limit)
      .def_readonly("velocity_limit", &Model::velocity_limit)
      .def_readonly("effort_limit", &Model::effort_limit)
      .def_readonly("damping", &Model::damping)
      .def_readonly("friction", &Model::friction)
      .def_readonly("armature", &Model::armature)
      .def_readonly("dof_parent", &Model::dof_parent, "parent dof of each dof (-1 at a root)")
      .def_readonly("dof_subtree_end", &Model::dof_subtree_end, "dofs supported by dof k are [k, dof_subtree_end[k])")
      .def("refresh_inertias", &Model::refresh_inertias,
           "recompute the origin-form inertias after changing inertias (they are read-only from Python)")
      .def_property_readonly("gravity", [](const Model& mm) { return mm.gravity.vector(); })
      .def_property_readonly("joint_names", [](const Model& mm) {
        std::vector<std::string> n;
        for (const auto& j : mm.joints) n.push_back(j.name);
        return n;
      })
      .def_property_readonly("frame_names", [](const Model& mm) {
        std::vector<std::string> n;
        for (const auto& f : mm.frames) n.push_back(f.name);
        return n;
      })
      .def_property_readonly("mimics", [](const Model& mm) {
        std::vector<std::tuple<std::string, std::string, double, double>> out;
        for (const auto& x : mm.mimics)
          out.emplace_back(mm.joints[x.joint].name, mm.joints[x.mimicked].name, x.multiplier, x.offset);
        return out;
      })
      .def("total_mass", &Model::total_mass)
      .def("frame_id", &Model::frame_id)
      .def("joint_id", &Model::joint_id)
      .def("__repr__", [](const Model& mm) {
        return "<sinew.Model '" + mm.name + "' nq=" + std::to_string(mm.nq) + " nv=" + std::to_string(mm.nv) + ">";
      });

  py::class_<Data>(m, "Data", "Workspace of one Model; results of the algorithms (returned as copies).")
      .def(py::init<const Model&>())
      .def("reserve_derivatives", [](Data& d, const Model& m) { d.reserve_derivatives(m); }, py::arg("model"),
           "make the derivative buffers now (otherwise the first derivative call makes them)")
      .def_property_readonly("has_derivatives", [](const Data& d) { return d.derivatives.has_value(); },
                             "whether the derivative buffers exist")
      .def_readonly("oMi", &Data::oMi)
      .def_readonly("liMi", &Data::liMi)
      .def_readonly("oMf", &Data::oMf)
      .def_readonly("J", &Data::J)
      .def_readonly("dJ", &Data::dJ)
      .def_readonly("com", &Data::com)
      .def_readonly("mass", &Data::mass)
      .def_readonly("vcom", &Data::vcom)
      .def_readonly("tau", &Data::tau)
      .def_readonly("nle", &Data::nle)
      .def_readonly("g", &Data::g)
      .def_readonly("M", &Data::M)
      .def_readonly("Minv", &Data::Minv)
      .def_readonly("ddq", &Data::ddq)
      .def_readonly("C", &Data::C)
      .def_readonly("Ag", &Data::Ag)
      .def_readonly("Jcom", &Data::Jcom)
      .def_property_readonly("v", [](const Data& d) {
        std::vector<Vector6> out;
        for (const auto& x : d.v) out.push_back(x.vector());
        return out;
      })
      .def_property_readonly("a", [](const Data& d) {
        std::vector<Vector6> out;
        for (const auto& x : d.a) out.push_back(x.vector());
        return out;
      });

  m.def("load_urdf", [](const std::string& path, bool ff, bool strict) { return load_urdf(path, {ff, strict}); },
        py::arg("path"), py::arg("free_flyer") = false, py::arg("strict") = false,
        "Load a URDF file; raises sinew.ModelError naming the file, the element and the problem");
  m.def("srdf_configuration", &srdf_configuration, py::arg("model"), py::arg("path"), py::arg("name"),
        "q of the SRDF group_state `name` (joints it does not name keep their neutral value)");
  m.def("load_srdf_configurations", [](const Model& mm, const std::string& path) {
        py::dict out;
        for (const NamedConfiguration& c : load_srdf_configurations(mm, path)) out[py::str(c.name)] = c.q;
        return out;
      }, py::arg("model"), py::arg("path"), "every SRDF group_state as {name: q}");
  m.def("load_urdf_string",
        [](const std::string& xml, bool ff, bool strict) { return load_urdf_string(xml, {ff, strict}); },
        py::arg("xml"), py::arg("free_flyer") = false, py::arg("strict") = false);

  py::enum_<DHConvention>(m, "DHConvention")
      .value("STANDARD", DHConvention::Standard)
      .value("MODIFIED", DHConvention::Modified);
  m.def(
      "build_dh",
      [](const std::vector<std::vector<double>>& table, DHConvention conv, const std::vector<bool>& prismatic,
         const std::string& name) {
        std::vector<DHRow> rows;
        for (std::size_t i = 0; i < table.size(); ++i) {
          if (table[i].size() != 4) throw ArgumentError("DH row " + std::to_string(i + 1) + " needs 4 values (a, alpha, d, theta)");
          DHRow r;
          r.a = table[i][0];
          r.alpha = table[i][1];
          r.d = table[i][2];
          r.theta = table[i][3];
          r.prismatic = i < prismatic.size() && prismatic[i];
          rows.push_back(r);
        }
        return build_dh(rows, conv, name);
      },
      py::arg("rows"), py::arg("convention") = DHConvention::Standard, py::arg("prismatic") = std::vector<bool>{},
      py::arg("name") = "dh_robot", "Model from a DH table: rows of (a, alpha, d, theta)");
  m.def(
      "build_poe",
      [](const std::vector<Vector6>& screws, const SE3& home, const std::string& name) {
        PoEChain c;
        c.screws = screws;
        c.home = home;
        return build_poe(c, name);
      },
      py::arg("screws"), py::arg("home"), py::arg("name") = "poe_robot",
      "Model from space-frame screws [v; w] and the home pose M; its frame 'ee' follows T(q)");
  m.def(
      "poe_from_model",
      [](const Model& mm, const FrameArg& f) {
        const PoEChain c = poe_from_model(mm, frame_index(mm, f));
        return py::make_tuple(c.screws, c.home);
      },
      "(screws, home) of the chain to a frame");

  // configuration space
  m.def("neutral", [](const Model& mm) { return neutral(mm); });
  m.def("random_configuration", [](const Model& mm, std::uint64_t seed) { return random_configuration(mm, seed); },
        py::arg("model"), py::arg("seed") = 0);
  m.def("integrate", [](const Model& mm, VecIn q, VecIn v) {
    check_q(mm, q);
    check_v(mm, v);
    return integrate(mm, q, v);
  });
  m.def("difference", [](const Model& mm, VecIn q0, VecIn q1) {
    check_q(mm, q0);
    check_q(mm, q1);
    return difference(mm, q0, q1);
  });
  m.def("interpolate", [](const Model& mm, VecIn q0, VecIn q1, double u) {
    check_q(mm, q0);
    check_q(mm, q1);
    return interpolate(mm, q0, q1, u);
  });
  m.def("normalize", [](const Model& mm, VectorX q) {
    check_q(mm, q);
    normalize(mm, q);
    return q;
  });
  m.def("is_normalized", [](const Model& mm, VecIn q, double tol) {
    check_q(mm, q);
    return is_normalized(mm, q, tol);
  }, py::arg("model"), py::arg("q"), py::arg("tol") = 1e-10);
  m.def("apply_mimic", [](const Model& mm, VectorX q) {
    check_q(mm, q);
    apply_mimic(mm, q);
    return q;
  });
}

}  // namespace sinew::python
