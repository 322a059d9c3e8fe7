// SPDX-License-Identifier: BSD-3-Clause
// MJCF scenes: MuJoCo compiles the file, this file converts the compiled mjModel into a sinew
// Scene (the rules are in include/sinew/sim/mjcf.hpp).
#include "sinew/sim/mjcf.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <tinyxml2.h>

#include "sinew/error.hpp"
#include "sinew/model/builder.hpp"
#include "sinew/sim/mujoco_state.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
std::mutex g_mujoco_mutex;  // the XML parser and its error buffer are not re-entrant

// MuJoCo's warnings during a load (its default handler prints them on stdout and appends them
// to MUJOCO_LOG.TXT in the working directory; this one keeps them for stderr and the Scene).
std::vector<std::string>* g_mujoco_warnings = nullptr;
void keep_mujoco_warning(const char* msg) {
  if (!g_mujoco_warnings) return;
  std::string line = msg ? msg : "";
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  g_mujoco_warnings->push_back(line);
}

// A warning of the loader about the dynamics: on stderr at once, and in Scene::warnings.
void warn_stderr(Scene& scene, const std::string& message) {
  std::fprintf(stderr, "sinew: warning: %s: %s\n", scene.source.c_str(), message.c_str());
  scene.warnings.push_back(message);
}

// ---- non-finite numbers in the XML ---------------------------------------------------------
// MuJoCo's parser takes "nan", "inf" and overflowing numbers such as 1e999 as they are; they
// reach the compiled model and the simulation without a word. Every attribute value is read as
// whitespace-separated tokens; a token that is a whole number (strtod consumes all of it) and
// not finite refuses the file. Attributes that hold names, files or keywords are skipped.
bool text_attribute(const char* a) {
  static const std::set<std::string> text{
      "name", "class", "childclass", "file", "content_type", "type", "mesh", "material", "texture", "hfield",
      "joint", "joint1", "joint2", "jointinparent", "tendon", "tendon1", "tendon2", "site", "body", "body1", "body2",
      "geom", "geom1", "geom2", "target", "model", "meshdir", "texturedir", "assetdir", "cranksite", "slidersite",
      "objname", "objtype", "prefix", "mode", "builtin", "mark", "fileright", "fileleft", "fileup", "filedown",
      "filefront", "fileback", "gridlayout", "coordinate", "angle", "inertiafromgeom", "eulerseq", "key", "refsite"};
  return text.count(a) != 0;
}

// What the scan keeps of the file: <size nconmax> when written (MuJoCo's compiled nconmax is 100
// when it is not, which must not raise the capacity).
struct XmlFacts {
  int nconmax = -1;
};

void refuse_non_finite(const tinyxml2::XMLElement* e, const std::filesystem::path& file, int depth, XmlFacts& facts) {
  if (std::string_view(e->Name()) == "size") e->QueryIntAttribute("nconmax", &facts.nconmax);
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (text_attribute(a->Name())) continue;
    const std::string value = a->Value();
    std::size_t at = 0;
    while (at < value.size()) {
      const std::size_t b = value.find_first_not_of(" \t\r\n", at);
      if (b == std::string::npos) break;
      std::size_t end = value.find_first_of(" \t\r\n", b);
      if (end == std::string::npos) end = value.size();
      const std::string token = value.substr(b, end - b);
      char* stop = nullptr;
      const double x = std::strtod(token.c_str(), &stop);
      if (stop == token.c_str() + token.size() && !std::isfinite(x)) {
        const char* n = e->Attribute("name");
        const std::string element = std::string("<") + e->Name() + ">" + (n ? std::string(" '") + n + "'" : "") +
                                    " (line " + std::to_string(e->GetLineNum()) + ")";
        throw ModelError(file.string(), element,
                         std::string(a->Name()) + "=\"" + value + "\": '" + token + "' is not a finite number");
      }
      at = end;
    }
  }
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const char* inc = std::string_view(c->Name()) == "include" ? c->Attribute("file") : nullptr;
    if (inc && depth < 16) {
      const std::filesystem::path sub = file.parent_path() / inc;
      tinyxml2::XMLDocument doc;
      if (doc.LoadFile(sub.string().c_str()) == tinyxml2::XML_SUCCESS && doc.RootElement())
        refuse_non_finite(doc.RootElement(), sub, depth + 1, facts);  // else MuJoCo reports the include
    }
    refuse_non_finite(c, file, depth, facts);
  }
}

XmlFacts refuse_non_finite(const std::string& path) {
  XmlFacts facts;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return facts;  // MuJoCo's message then
  refuse_non_finite(doc.RootElement(), path, 0, facts);
  return facts;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

Vector3 vec3(const mjtNum* x) { return Vector3(x[0], x[1], x[2]); }
Matrix3 rot_wxyz(const mjtNum* q) { return from_wxyz(Vector4(q[0], q[1], q[2], q[3])).normalized().toRotationMatrix(); }
SE3 pose(const mjtNum* pos, const mjtNum* quat) { return SE3(rot_wxyz(quat), vec3(pos)); }
SE3 translation(const Vector3& p) { return SE3(Matrix3::Identity(), p); }

struct Converter {
  const mjModel* m;
  std::string src;
  Scene scene;
  int nconmax = -1;  ///< <size nconmax> as written in the file (-1: absent)

  std::string name(mjtObj type, int id, const std::string& fallback) const {
    const char* n = mj_id2name(m, type, id);
    return (n && *n) ? std::string(n) : fallback;
  }
  std::string body_name(int b) const { return name(mjOBJ_BODY, b, "body" + std::to_string(b)); }
  [[noreturn]] void refuse(const std::string& element, const std::string& feature) const {
    throw ModelError(src, element, feature + " is not supported by sinew's simulator");
  }
  void warn(const std::string& message) { scene.warnings.push_back(message); }

  void refuse_unsupported() {
    if (m->ntendon > 0) refuse("tendon '" + name(mjOBJ_TENDON, 0, "tendon0") + "'", "<tendon>");
    if (m->neq > 0) refuse("equality '" + name(mjOBJ_EQUALITY, 0, "equality0") + "'", "an <equality> constraint");
    if (m->nhfield > 0) refuse("hfield '" + name(mjOBJ_HFIELD, 0, "hfield0") + "'", "a height field");
    if (m->npair > 0) refuse("<contact><pair>", "an explicit contact pair");
    if (m->nmocap > 0)
      for (int b = 1; b < m->nbody; ++b)
        if (m->body_mocapid[b] >= 0) refuse("body '" + body_name(b) + "'", "a mocap body");
    if (m->opt.density > 0 || m->opt.viscosity > 0) refuse("<option density/viscosity>", "fluid forces");
    if (m->opt.enableflags & mjENBL_OVERRIDE) refuse("<option><flag override>", "contact override");
    if (m->na > 0) refuse("<actuator>", "an actuator with activation dynamics");
    if (m->nsite > 0) warn("sites are ignored (" + std::to_string(m->nsite) + ")");
    if (m->nsensor > 0) warn("sensors are ignored (" + std::to_string(m->nsensor) + ")");
    if (m->ncam > 0 || m->nlight > 0) warn("cameras and lights are ignored");
    if (m->nskin > 0) warn("skins are ignored (visual only)");
    warn("MuJoCo's solver settings (cone, impratio, iterations) are not used: the scene takes sinew's SolverOptions");
  }

  // Per-joint limit softness is not converted: every limit uses SimOptions::limit_time_constant
  // and limit_damping_ratio, MuJoCo's default solreflimit, and MuJoCo's default impedance. A
  // limited joint whose solreflimit differs gets one warning on stderr; the joints whose
  // solimplimit differs get one for all of them (warn_solimplimit).
  void limit_softness(int j, const std::string& element) {
    const mjtNum* sr = m->jnt_solref + mjNREF * j;
    const SimOptions o;
    char buf[400];
    if (sr[0] != o.limit_time_constant || sr[1] != o.limit_damping_ratio) {
      std::snprintf(buf, sizeof(buf),
                    "%s: solreflimit is not supported and is ignored (solreflimit %g %g): limits use "
                    "SimOptions::limit_time_constant %g and limit_damping_ratio %g",
                    element.c_str(), sr[0], sr[1], o.limit_time_constant, o.limit_damping_ratio);
      warn_stderr(scene, buf);
    }
    // MuJoCo's default solimp: d0 0.9, d_width 0.95, width 0.001, midpoint 0.5, power 2
    const mjtNum* si = m->jnt_solimp + mjNIMP * j;
    const mjtNum def[5] = {0.9, 0.95, 0.001, 0.5, 2.0};
    bool same = true;
    for (int k = 0; k < 5; ++k) same = same && std::abs(si[k] - def[k]) <= 1e-12 * std::max(1.0, std::abs(def[k]));
    if (!same && solimp_joints_++ == 0) {
      std::snprintf(buf, sizeof(buf), "%s (solimplimit %g %g %g %g %g)", element.c_str(), si[0], si[1], si[2], si[3], si[4]);
      solimp_first_ = buf;
    }
  }
  // One warning for every joint whose solimplimit is not MuJoCo's default (a default class
  // usually sets it for all of them), naming the first.
  void warn_solimplimit() {
    if (solimp_joints_ == 0) return;
    warn_stderr(scene, "solimplimit is not supported and is ignored on " + std::to_string(solimp_joints_) + " joint" +
                           (solimp_joints_ > 1 ? "s" : "") + ", the first " + solimp_first_ +
                           ": limits use MuJoCo's default impedance 0.9 0.95 0.001 0.5 2");
  }
  int solimp_joints_ = 0;
  std::string solimp_first_;

  // ---- bodies and joints -------------------------------------------------------------------
  void bodies(ModelBuilder& b, std::vector<int>& body_frame) {
    body_frame.assign(static_cast<std::size_t>(m->nbody), 0);
    for (int i = 1; i < m->nbody; ++i) {
      const std::string bname = body_name(i);
      const int parent = body_frame[static_cast<std::size_t>(m->body_parentid[i])];
      const SE3 body_pose = pose(m->body_pos + 3 * i, m->body_quat + 4 * i);
      const int nj = m->body_jntnum[i];
      int frame = parent;
      SE3 offset = body_pose;   // from `frame` to the next joint frame, before its anchor
      Vector3 anchor = Vector3::Zero();
      for (int k = 0; k < nj; ++k) {
        const int j = m->body_jntadr[i] + k;
        const int type = m->jnt_type[j];
        const std::string jname = name(mjOBJ_JOINT, j, bname + (nj > 1 ? "_joint" + std::to_string(k) : "_joint"));
        const std::string element = "joint '" + jname + "' of body '" + bname + "'";
        const int dof = m->jnt_dofadr[j];
        JointLimits lim;
        if (m->jnt_limited[j] && (type == mjJNT_HINGE || type == mjJNT_SLIDE))
          lim.lower = m->jnt_range[2 * j], lim.upper = m->jnt_range[2 * j + 1];
        if (m->jnt_stiffness[j] != 0 && (type == mjJNT_FREE || type == mjJNT_BALL))
          refuse(element, "stiffness on a ball or free joint");
        if (m->jnt_limited[j] && (type == mjJNT_HINGE || type == mjJNT_SLIDE)) limit_softness(j, element);
        const Vector3 axis = vec3(m->jnt_axis + 3 * j);
        const double q0 = m->qpos0[m->jnt_qposadr[j]];
        switch (type) {
          case mjJNT_FREE:
            if (nj != 1 || m->body_parentid[i] != 0) refuse(element, "a free joint that is not alone on a child of the world");
            frame = b.add_joint(parent, JointType::FreeFlyer, jname, SE3::Identity(), Vector3::UnitZ(), lim);
            anchor.setZero();
            break;
          case mjJNT_BALL: {
            const Vector3 p = vec3(m->jnt_pos + 3 * j);
            frame = b.add_joint(frame, JointType::Spherical, jname, offset * translation(p), Vector3::UnitZ(), lim);
            anchor = p;
            break;
          }
          case mjJNT_HINGE: {
            const Vector3 p = vec3(m->jnt_pos + 3 * j);
            const SE3 ref(exp3(-q0 * axis.normalized()), Vector3::Zero());
            lim.damping = m->dof_damping[dof], lim.friction = m->dof_frictionloss[dof], lim.armature = m->dof_armature[dof];
            frame = b.add_joint(frame, JointType::Revolute, jname, offset * translation(p) * ref, axis, lim);
            anchor = p;
            break;
          }
          case mjJNT_SLIDE: {
            lim.damping = m->dof_damping[dof], lim.friction = m->dof_frictionloss[dof], lim.armature = m->dof_armature[dof];
            frame = b.add_joint(frame, JointType::Prismatic, jname, offset * translation(-q0 * axis.normalized()), axis, lim);
            anchor.setZero();
            break;
          }
          default: refuse(element, "joint type " + std::to_string(type));
        }
        offset = translation(-anchor);
      }
      body_frame[static_cast<std::size_t>(i)] = b.add_frame(frame, FrameType::Body, bname, offset);
      const SE3 inertial = pose(m->body_ipos + 3 * i, m->body_iquat + 4 * i);
      const Matrix3 I = inertial.rotation * vec3(m->body_inertia + 3 * i).asDiagonal() * inertial.rotation.transpose();
      b.add_inertia(body_frame[static_cast<std::size_t>(i)], Inertia(m->body_mass[i], inertial.translation, I));
    }
  }

  // Per-dof values the builder keeps only for 1-dof joints (free and ball joints in MuJoCo have
  // them per dof too), and the springs.
  void joint_extras(Model& model) {
    scene.stiffness = VectorX::Zero(model.nv);
    scene.q_spring = VectorX::Zero(model.nq);
    for (int i = 0; i < model.nv; ++i) {
      model.damping[i] = m->dof_damping[i];
      model.armature[i] = m->dof_armature[i];
      model.friction[i] = m->dof_frictionloss[i];
    }
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)
        scene.stiffness[m->jnt_dofadr[j]] = m->jnt_stiffness[j];
    q_from_mujoco(model, m->qpos_spring, scene.q_spring);
    if (m->opt.disableflags & mjDSBL_PASSIVE) {
      model.damping.setZero(), scene.stiffness.setZero();
      warn("passive forces disabled: joint damping and stiffness set to zero");
    }
    if (m->opt.disableflags & mjDSBL_FRICTIONLOSS) model.friction.setZero();
  }

  // ---- geoms -------------------------------------------------------------------------------
  void geoms(const Model& model, const std::vector<int>& body_frame) {
    std::map<int, int> mesh_index;  // MuJoCo mesh id -> scene mesh
    for (int g = 0; g < m->ngeom; ++g) {
      const std::string gname = name(mjOBJ_GEOM, g, "geom" + std::to_string(g));
      const std::string element = "geom '" + gname + "'";
      if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) {
        warn(element + ": contype = conaffinity = 0, visual only, ignored");
        continue;
      }
      contact::Geom geom;
      geom.name = gname;
      const Frame& f = model.frames[static_cast<std::size_t>(body_frame[static_cast<std::size_t>(m->geom_bodyid[g])])];
      geom.body = f.parent_joint;
      geom.placement = f.placement * pose(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
      const mjtNum* s = m->geom_size + 3 * g;
      switch (m->geom_type[g]) {
        case mjGEOM_PLANE: geom.shape = contact::Shape::Plane; break;
        case mjGEOM_SPHERE: geom.shape = contact::Shape::Sphere, geom.size = Vector3(s[0], 0, 0); break;
        case mjGEOM_CAPSULE: geom.shape = contact::Shape::Capsule, geom.size = Vector3(s[0], s[1], 0); break;
        case mjGEOM_CYLINDER: geom.shape = contact::Shape::Cylinder, geom.size = Vector3(s[0], s[1], 0); break;
        case mjGEOM_BOX: geom.shape = contact::Shape::Box, geom.size = vec3(s); break;
        case mjGEOM_MESH: {
          geom.shape = contact::Shape::Convex;
          const int id = m->geom_dataid[g];
          auto it = mesh_index.find(id);
          if (it == mesh_index.end()) {
            contact::ConvexMesh mesh;
            mesh.name = name(mjOBJ_MESH, id, "mesh" + std::to_string(id));
            for (int v = 0; v < m->mesh_vertnum[id]; ++v) {
              const float* x = m->mesh_vert + 3 * (m->mesh_vertadr[id] + v);
              mesh.vertices.emplace_back(x[0], x[1], x[2]);
            }
            it = mesh_index.emplace(id, static_cast<int>(scene.meshes.size())).first;
            scene.meshes.push_back(std::move(mesh));
          }
          geom.mesh = it->second;
          break;
        }
        case mjGEOM_ELLIPSOID: refuse(element, "an ellipsoid geom");
        default: refuse(element, "geom type " + std::to_string(m->geom_type[g]));
      }
      geom.material.mu_static = geom.material.mu_kinetic = m->geom_friction[3 * g];
      const mjtNum* sr = m->geom_solref + mjNREF * g;
      const mjtNum* si = m->geom_solimp + mjNIMP * g;
      geom.material.softness = contact::Softness{sr[0], sr[1], si[0], si[1], si[2], si[3], si[4]};
      geom.contype = static_cast<std::uint32_t>(m->geom_contype[g]);
      geom.conaffinity = static_cast<std::uint32_t>(m->geom_conaffinity[g]);
      geom.margin = m->geom_margin[g];
      geom.gap = m->geom_gap[g];
      geom.priority = m->geom_priority[g];
      geom.solmix = m->geom_solmix[g];
      if (m->geom_condim[g] != 3) warn(element + ": condim " + std::to_string(m->geom_condim[g]) + " treated as 3");
      scene.geoms.push_back(std::move(geom));
    }
    for (int e = 0; e < m->nexclude; ++e) {
      const int sig = m->exclude_signature[e];
      const int b1 = (sig >> 16) - 1, b2 = (sig & 0xFFFF) - 1;
      auto joint_of = [&](int body) {
        if (body < 0 || body >= m->nbody) refuse("<exclude>", "a body signature out of range");
        return model.frames[static_cast<std::size_t>(body_frame[static_cast<std::size_t>(body)])].parent_joint;
      };
      scene.excluded_bodies.emplace_back(joint_of(b1), joint_of(b2));
    }
    scene.filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  }

  // ---- actuators ---------------------------------------------------------------------------
  void actuators(const Model& model) {
    const bool clamp = !(m->opt.disableflags & mjDSBL_CLAMPCTRL);
    for (int u = 0; u < m->nu; ++u) {
      Actuator a;
      a.name = name(mjOBJ_ACTUATOR, u, "actuator" + std::to_string(u));
      const std::string element = "actuator '" + a.name + "'";
      const int trn = m->actuator_trntype[u];
      if (trn != mjTRN_JOINT && trn != mjTRN_JOINTINPARENT) refuse(element, "a transmission other than a joint");
      const int j = m->actuator_trnid[2 * u];
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) refuse(element, "an actuator on a ball or free joint");
      if (m->actuator_dyntype[u] != mjDYN_NONE) refuse(element, "activation dynamics");
      if (m->actuator_gaintype[u] != mjGAIN_FIXED) refuse(element, "a non-fixed gain");
      a.dof = m->jnt_dofadr[j];
      a.idx_q = m->jnt_qposadr[j];
      a.gear = m->actuator_gear[6 * u];
      const mjtNum g0 = m->actuator_gainprm[mjNGAIN * u];
      const mjtNum* bp = m->actuator_biasprm + mjNBIAS * u;
      const bool affine = m->actuator_biastype[u] == mjBIAS_AFFINE;
      if (m->actuator_biastype[u] != mjBIAS_NONE && !affine) refuse(element, "a muscle or user bias");
      const double b0 = affine ? bp[0] : 0, b1 = affine ? bp[1] : 0, b2 = affine ? bp[2] : 0;
      if (b0 == 0 && b1 == 0 && b2 == 0) {
        a.type = Actuator::Type::Torque, a.gear *= g0;  // f = g0 u; tau = gear f
      } else if (b0 == 0 && b1 == -g0 && b2 <= 0) {
        a.type = Actuator::Type::Position, a.kp = g0, a.kd = -b2;
      } else if (b0 == 0 && b1 == 0 && b2 == -g0) {
        a.type = Actuator::Type::Velocity, a.kd = g0;
      } else {
        refuse(element, "a general affine actuator (only motor, position and velocity)");
      }
      if (clamp && m->actuator_ctrllimited[u])
        a.ctrl_min = m->actuator_ctrlrange[2 * u], a.ctrl_max = m->actuator_ctrlrange[2 * u + 1];
      if (m->actuator_forcelimited[u])
        a.force_min = m->actuator_forcerange[2 * u], a.force_max = m->actuator_forcerange[2 * u + 1];
      (void)model;
      scene.actuators.push_back(a);
    }
    if (m->opt.disableflags & mjDSBL_ACTUATION) {
      scene.actuators.clear();
      warn("actuation disabled: actuators ignored");
    }
  }

  void keyframes(const Model& model) {
    for (int k = 0; k < m->nkey; ++k) {
      Keyframe key;
      key.name = name(mjOBJ_KEY, k, "key" + std::to_string(k));
      key.q.resize(model.nq), key.v.resize(model.nv);
      q_from_mujoco(model, m->key_qpos + model.nq * k, key.q);
      v_from_mujoco(model, key.q, m->key_qvel + model.nv * k, key.v);
      key.ctrl = Eigen::Map<const VectorX>(m->key_ctrl + m->nu * k, m->nu);
      scene.keyframes.push_back(std::move(key));
    }
  }

  void options() {
    SimOptions& o = scene.options;
    o.dt = m->opt.timestep;
    switch (m->opt.integrator) {
      case mjINT_RK4: o.integrator = Integrator::RK4; break;
      case mjINT_IMPLICIT: o.integrator = Integrator::Implicit; break;
      default: o.integrator = Integrator::Euler;
    }
    o.contacts = !(m->opt.disableflags & (mjDSBL_CONTACT | mjDSBL_CONSTRAINT));
    if (nconmax > o.max_contacts) o.max_contacts = nconmax;  // an explicit <size nconmax> raises the capacity
    o.joint_limits = !(m->opt.disableflags & (mjDSBL_LIMIT | mjDSBL_CONSTRAINT));
  }

  void convert() {
    refuse_unsupported();
    ModelBuilder b(scene.name, src);
    std::vector<int> body_frame;
    bodies(b, body_frame);
    warn_solimplimit();
    Model model = b.build();
    model.name = scene.name;
    model.gravity = Motion((m->opt.disableflags & mjDSBL_GRAVITY) ? Vector3::Zero() : vec3(m->opt.gravity), Vector3::Zero());
    if (model.nq != m->nq || model.nv != m->nv)
      throw ModelError(src, "<worldbody>", "converted sizes nq " + std::to_string(model.nq) + ", nv " +
                                               std::to_string(model.nv) + " differ from MuJoCo's");
    joint_extras(model);
    geoms(model, body_frame);
    actuators(model);
    keyframes(model);
    options();
    for (int i = 1; i < m->nbody; ++i) {
      scene.body_names.push_back(body_name(i));
      scene.body_frames.push_back(body_frame[static_cast<std::size_t>(i)]);
    }
    scene.q0.resize(model.nq);
    q_from_mujoco(model, m->qpos0, scene.q0);
    scene.q_ref = scene.q0;  // MuJoCo's qpos0, where it computes body_invweight0
    scene.v0 = VectorX::Zero(model.nv);
    scene.model = std::move(model);
  }
};

std::string model_name(const mjModel* m, const std::string& path) {
  const char* n = m->names;  // the model name is the first name in the buffer
  if (n && *n) return n;
  return std::filesystem::path(path).stem().string();
}

}  // namespace

Scene load_mjcf(const std::string& path, const MjcfOptions& options) {
  if (!std::filesystem::is_regular_file(path)) throw ModelError(path, "file", "does not exist or is not a regular file");
  const XmlFacts facts = refuse_non_finite(path);
  std::unique_ptr<mjModel, ModelDeleter> m;
  std::vector<std::string> mujoco_warnings;
  {
    std::lock_guard<std::mutex> lock(g_mujoco_mutex);
    char error[1000] = "";
    void (*previous)(const char*) = mju_user_warning;
    g_mujoco_warnings = &mujoco_warnings;
    mju_user_warning = keep_mujoco_warning;
    m.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
    mju_user_warning = previous;
    g_mujoco_warnings = nullptr;
    if (!m) {
      // MuJoCo's message spans lines ("XML Error: ...\nElement 'body', line 2"): one line here
      std::string msg = error[0] ? error : "could not load the file";
      for (char& ch : msg)
        if (ch == '\n' || ch == '\r') ch = ' ';
      while (!msg.empty() && msg.back() == ' ') msg.pop_back();
      for (std::size_t k; (k = msg.find("  ")) != std::string::npos;) msg.erase(k, 1);
      throw ModelError(path, "MuJoCo compiler", msg);
    }
  }
  Converter c{m.get(), path, {}, facts.nconmax, 0, {}};
  c.scene.name = model_name(m.get(), path);
  c.scene.source = path;
  for (const std::string& w : mujoco_warnings) warn_stderr(c.scene, "MuJoCo: " + w);
  c.convert();
  if (!options.keyframe.empty()) c.scene.apply_keyframe(options.keyframe);
  c.scene.validate();
  return std::move(c.scene);
}

Scene load_mjcf_string(const std::string& xml, const MjcfOptions& options) {
  // MuJoCo's compiler reads files: the string goes through a temporary one
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) throw Error("MJCF string: no temporary directory to write it to (" + ec.message() + "; set TMPDIR)");
  std::string path;
  for (int k = 0;; ++k) {
    path = (dir / ("sinew_mjcf_" + std::to_string(::getpid()) + "_" + std::to_string(k) + ".xml")).string();
    if (!std::filesystem::exists(path, ec)) break;
  }
  {
    std::ofstream out(path);
    out << xml;
    out.close();
    if (!out) {
      std::filesystem::remove(path, ec);
      throw Error("MJCF string: cannot write the temporary file " + path + " (set TMPDIR to a writable directory)");
    }
  }
  try {
    Scene s = load_mjcf(path, options);
    std::filesystem::remove(path);
    s.source = "<string>";
    return s;
  } catch (const ModelError& e) {
    std::filesystem::remove(path);
    std::string msg = e.what();
    if (msg.rfind(path, 0) == 0) msg = msg.substr(path.size() + 2);
    throw ModelError("<string>", "MJCF", msg);
  }
}

}  // namespace sinew::sim
