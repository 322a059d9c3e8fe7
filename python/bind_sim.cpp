// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the simulator (sinew.sim): scenes from MJCF or URDF, the Simulator (step,
// run, state, contacts, body states), trajectory logs. Errors raise as in the rest of the module
// (ModelError and ArgumentError with sinew's message).
#include <cmath>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/sim/log.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"
#include "sinew/sim/urdf_scene.hpp"

namespace sinew::python {

namespace {
using namespace sinew::sim;

contact::Geom& geom(Scene& s, const std::string& name) {
  const int g = s.find_geom(name);
  if (g < 0) throw ArgumentError("scene '" + s.name + "' has no geom '" + name + "'");
  return s.geoms[static_cast<std::size_t>(g)];
}

// A material coefficient: a finite number >= 0, else ArgumentError naming the setter.
double coefficient(const char* setter, const std::string& g, double x) {
  if (!std::isfinite(x) || x < 0)
    throw ArgumentError(std::string(setter) + "('" + g + "', " + py::str(py::float_(x)).cast<std::string>() +
                        "): expected a finite number >= 0");
  return x;
}

int body_index(const Simulator& sim, const std::variant<int, std::string>& b) {
  const auto& names = sim.scene().body_names;
  if (const int* i = std::get_if<int>(&b)) {
    if (*i < 0 || *i >= static_cast<int>(names.size())) throw ArgumentError("body index " + std::to_string(*i) + " out of range");
    return *i;
  }
  const int i = sim.scene().find_body(std::get<std::string>(b));
  if (i < 0) throw ArgumentError("scene has no body '" + std::get<std::string>(b) + "'");
  return i;
}
}  // namespace

void bind_sim(py::module_& m) {
  py::module_ s = m.def_submodule("sim", "time-stepping simulator with contacts, scenes from MJCF or URDF");
  py::class_<Scene>(s, "Scene", "a Model, its collision geoms, actuators, options and initial state")
      .def_readonly("name", &Scene::name)
      .def_property_readonly("nq", [](const Scene& x) { return x.model.nq; })
      .def_property_readonly("nv", [](const Scene& x) { return x.model.nv; })
      .def_readonly("body_names", &Scene::body_names)
      .def_property_readonly("geom_names", [](const Scene& x) {
        std::vector<std::string> n;
        for (const auto& g : x.geoms) n.push_back(g.name);
        return n;
      })
      .def_property_readonly("actuator_names", [](const Scene& x) {
        std::vector<std::string> n;
        for (const auto& a : x.actuators) n.push_back(a.name);
        return n;
      })
      .def_readonly("warnings", &Scene::warnings)
      .def_readwrite("q0", &Scene::q0)
      .def_readwrite("v0", &Scene::v0)
      .def_property("dt", [](const Scene& x) { return x.options.dt; }, [](Scene& x, double dt) { x.options.dt = dt; })
      .def_property("solver", [](const Scene& x) { return std::string(contact::solver_type_name(x.options.solver.type)); },
                    [](Scene& x, const std::string& v) { x.options.solver.type = solver_from_name(v); })
      .def_property("integrator", [](const Scene& x) { return std::string(integrator_name(x.options.integrator)); },
                    [](Scene& x, const std::string& v) { x.options.integrator = integrator_from_name(v); })
      .def_property("contacts_enabled", [](const Scene& x) { return x.options.contacts; },
                    [](Scene& x, bool on) { x.options.contacts = on; })
      .def("apply_keyframe", &Scene::apply_keyframe, py::arg("name"), "sets q0, v0; returns the key's controls")
      .def("set_body_velocity", &Scene::set_body_velocity, py::arg("body"), py::arg("linear"), py::arg("angular"),
           "initial velocity of a free body, world frame")
      .def("set_friction", [](Scene& x, const std::string& g, double mu) {
             contact::Material& m = geom(x, g).material;
             m.mu_static = m.mu_kinetic = coefficient("set_friction", g, mu);
           }, py::arg("geom"), py::arg("mu"), "Coulomb coefficient (finite, >= 0; ArgumentError otherwise)")
      .def("set_restitution", [](Scene& x, const std::string& g, double e) {
             geom(x, g).material.restitution = coefficient("set_restitution", g, e);
           }, py::arg("geom"), py::arg("e"), "restitution coefficient (finite, >= 0; ArgumentError otherwise)");
  s.def("load_mjcf", [](const std::string& path, const std::string& key) { return load_mjcf(path, MjcfOptions{key}); },
        py::arg("path"), py::arg("keyframe") = "", "MJCF through MuJoCo's compiler");
  s.def("scene_from_urdf", [](const std::string& path, bool free_flyer, double height) {
          UrdfSceneOptions o;
          o.free_flyer = free_flyer, o.height = height;
          return scene_from_urdf(path, o);
        }, py::arg("path"), py::arg("free_flyer") = true, py::arg("height") = 0.5, "a URDF robot on a ground plane");

  py::class_<Simulator>(s, "Simulator")
      .def(py::init<Scene>(), py::arg("scene"))
      .def_property_readonly("scene", &Simulator::scene, py::return_value_policy::copy)
      .def("reset", &Simulator::reset)
      .def("set_state", &Simulator::set_state, py::arg("q"), py::arg("v"), py::arg("t") = 0.0,
           "finite q, v, t and unit quaternions (normalised within 1e-6); ArgumentError naming the entry otherwise")
      .def("step", [](Simulator& x, std::optional<VectorX> ctrl) {
             if (ctrl) {
               if (ctrl->size() != x.controls().size())
                 throw ArgumentError("ctrl has " + std::to_string(ctrl->size()) + " entries, the scene has " +
                                     std::to_string(x.controls().size()) + " actuators");
               x.controls() = *ctrl;
             }
             return std::string(to_string(x.step()));
           }, py::arg("ctrl") = py::none(), "one step; returns the status name ('running' while fine)")
      .def("run", [](Simulator& x, double duration) { return std::string(to_string(x.run(duration))); }, py::arg("duration"),
           "round(duration / dt) steps or until a failure; ArgumentError for a duration that is not finite, < 0, or "
           "more than 1e9 steps")
      .def_property("controls", [](Simulator& x) { return VectorX(x.controls()); },
                    [](Simulator& x, VecIn u) {
                      if (u.size() != x.controls().size()) throw ArgumentError("one control per actuator");
                      x.controls() = u;
                    })
      .def_property("joint_torque", [](Simulator& x) { return VectorX(x.joint_torque()); },
                    [](Simulator& x, VecIn t) {
                      x.model().check_v(t.size(), "joint_torque");
                      x.joint_torque() = t;
                    })
      .def_property_readonly("q", &Simulator::q)
      .def_property_readonly("v", &Simulator::v)
      .def_property_readonly("time", &Simulator::time)
      .def_property_readonly("steps", &Simulator::steps)
      .def_property_readonly("status", [](const Simulator& x) { return std::string(to_string(x.status())); })
      .def_property_readonly("status_message", &Simulator::status_message)
      .def_property_readonly("max_penetration", &Simulator::max_penetration)
      .def("energy", &Simulator::energy)
      .def_property_readonly("contacts", [](const Simulator& x) {
        py::list l;
        for (int k = 0; k < x.ncontacts(); ++k) {
          const auto& c = x.contacts()[static_cast<std::size_t>(k)];
          py::dict d;
          d["geom_a"] = c.geom_a, d["geom_b"] = c.geom_b, d["position"] = Vector3(c.position);
          d["normal"] = Vector3(c.normal), d["depth"] = c.depth, d["force"] = x.contact_force(k);
          l.append(d);
        }
        return l;
      }, "contacts of the last step: position, normal (a to b), depth, force on b (world)")
      .def("body_state", [](Simulator& x, const std::variant<int, std::string>& b) {
             SE3 X;
             Vector3 lin, ang;
             x.body_state(body_index(x, b), X, lin, ang);
             const Quaternion Q(X.rotation);
             py::dict d;
             d["position"] = Vector3(X.translation), d["quaternion"] = Vector4(Q.x(), Q.y(), Q.z(), Q.w());
             d["linear_velocity"] = lin, d["angular_velocity"] = ang;
             return d;
           }, py::arg("body"), "world pose (quaternion x, y, z, w) and velocity of a scene body");

  py::class_<TrajectoryLog>(s, "TrajectoryLog", "t, q, v, body poses and contacts per record (log_format.md)")
      .def(py::init<const Simulator&, int>(), py::arg("sim"), py::arg("max_contacts") = 16)
      .def("record", &TrajectoryLog::record, py::arg("sim"))
      .def("__len__", &TrajectoryLog::size)
      .def("write_csv", &TrajectoryLog::write_csv, py::arg("path"))
      .def("write_binary", &TrajectoryLog::write_binary, py::arg("path"));
  s.def("read_log", [](const std::string& path) {
          const LogFile f = read_binary_log(path);
          py::dict d;
          d["version"] = f.version, d["nq"] = f.nq, d["nv"] = f.nv, d["max_contacts"] = f.max_contacts, d["dt"] = f.dt;
          d["scene"] = f.scene, d["bodies"] = f.bodies;
          Eigen::MatrixXd r(static_cast<Eigen::Index>(f.size()), static_cast<Eigen::Index>(f.record_doubles));
          for (std::size_t i = 0; i < f.size(); ++i)
            for (std::size_t j = 0; j < f.record_doubles; ++j)
              r(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = f.records[i * f.record_doubles + j];
          d["records"] = r;
          return d;
        }, py::arg("path"), "a binary log: header fields and the records (one row each)");
}

}  // namespace sinew::python
