// SPDX-License-Identifier: BSD-3-Clause
// URDF loader: urdfdom parses the XML, this file checks every value and builds a sinew Model.
//
// Joint order (and so q order) is the order of the <joint> elements in the document, depth-first
// from the root link: the order the author wrote, which is also MuJoCo's (urdfdom's own maps
// would sort children by name). Fixed joints become frames; the child link's inertia is merged
// into the moving body (Featherstone 2008, 2.63 for the parallel-axis sum).
#include "sinew/model/urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>

#include "sinew/detail/xml_depth.hpp"
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/model/builder.hpp"

namespace sinew {

namespace {

// Captures urdfdom's console_bridge messages so a parse failure can say what urdfdom saw.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  std::string first_error;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
};
std::mutex g_parse_mutex;

struct Loader {
  const std::string& src;
  const UrdfOptions& opt;
  ModelBuilder b;
  std::map<std::string, int> joint_rank;  // document order of <joint> elements

  [[noreturn]] void fail(const std::string& element, const std::string& problem) const {
    throw ModelError(src, element, problem);
  }
  void warn(const std::string& element, const std::string& problem) {
    if (opt.strict) fail(element, problem + " (rejected because strict loading is on)");
    b.warn(element + ": " + problem);
  }
  void finite(const std::string& element, const char* what, std::initializer_list<double> xs) const {
    for (double x : xs)
      if (!std::isfinite(x)) fail(element, std::string(what) + " is not a finite number");
  }

  SE3 pose(const urdf::Pose& p, const std::string& element) const {
    finite(element, "<origin>", {p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y,
                                 p.rotation.z, p.rotation.w});
    Quaternion q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    if (q.norm() < 1e-9) fail(element, "<origin> rotation is degenerate");
    return {q.normalized().toRotationMatrix(), Vector3(p.position.x, p.position.y, p.position.z)};
  }

  Inertia inertia(const urdf::Link& link) {
    const std::string el = "link '" + link.name + "' <inertial>";
    const urdf::Inertial& in = *link.inertial;
    finite(el, "<mass>", {in.mass});
    finite(el, "<inertia>", {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz});
    if (in.mass < 0) fail(el, "mass " + std::to_string(in.mass) + " is negative");
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    // Positive semi-definiteness, with a tolerance on the scale of the inertia: a moment above
    // -1e-9 of the largest, or above -1e-15 kg m^2 (an inertia that is zero up to rounding), is 0.
    // A moment more negative than that but smaller in magnitude than the largest positive one (a
    // vendor's rounding of a thin part) is repaired, with a warning: the negative principal
    // moments set to 0, the principal axes kept (what MuJoCo's balanceinertia and Pinocchio's
    // loaders do in spirit); strict loading refuses it. One that dominates is refused.
    const Eigen::SelfAdjointEigenSolver<Matrix3> eig(I);
    Vector3 e = eig.eigenvalues();
    const double tol = std::max(1e-9 * e.cwiseAbs().maxCoeff(), 1e-15);
    if (e.cwiseAbs().maxCoeff() <= 1e-15) {  // zero up to rounding: a point mass
      I.setZero();
      e.setZero();
    }
    if (e[0] < -tol) {
      std::ostringstream os;
      os << "inertia is not positive semi-definite (principal moments " << e.transpose() << ")";
      if (-e[0] >= e[2]) fail(el, os.str());
      os << ": its negative moments set to 0";
      warn(el, os.str());
    }
    if (e[0] < 0) {
      e = e.cwiseMax(0.0);
      I = eig.eigenvectors() * e.asDiagonal() * eig.eigenvectors().transpose();
    }
    if (e[0] + e[1] < e[2] * (1 - 1e-9) - tol) {
      std::ostringstream os;
      os << "principal moments " << e.transpose() << " violate the triangle inequality A + B >= C by "
         << 100 * (e[2] - e[0] - e[1]) / e[2] << " %";
      warn(el, os.str());
    }
    const SE3 X = pose(in.origin, el);
    return {in.mass, X.translation, X.rotation * I * X.rotation.transpose()};
  }

  void geometry(const urdf::Link& link, int frame, const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                const std::string& name, bool collision) {
    const std::string el = "link '" + link.name + (collision ? "' <collision>" : "' <visual>");
    if (!g) return;  // urdfdom already rejected an empty <geometry>
    Geometry out;
    out.name = name.empty() ? link.name + (collision ? "_collision" : "_visual") : name;
    out.collision = collision;
    out.placement = pose(origin, el);
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& s = static_cast<const urdf::Box&>(*g).dim;
        finite(el, "<box size>", {s.x, s.y, s.z});
        if (s.x < 0 || s.y < 0 || s.z < 0) fail(el, "<box> size is negative");
        out.shape = Geometry::Shape::Box;
        out.size = Vector3(s.x, s.y, s.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        finite(el, "<cylinder>", {c.radius, c.length});
        if (c.radius < 0 || c.length < 0) fail(el, "<cylinder> radius or length is negative");
        out.shape = Geometry::Shape::Cylinder;
        out.size = Vector3(c.radius, c.length, 0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*g);
        finite(el, "<sphere>", {s.radius});
        if (s.radius < 0) fail(el, "<sphere> radius is negative");
        out.shape = Geometry::Shape::Sphere;
        out.size = Vector3(s.radius, 0, 0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*g);
        finite(el, "<mesh scale>", {m.scale.x, m.scale.y, m.scale.z});
        out.shape = Geometry::Shape::Mesh;
        out.mesh = m.filename;
        out.mesh_scale = Vector3(m.scale.x, m.scale.y, m.scale.z);
        break;
      }
    }
    b.add_geometry(frame, std::move(out));
  }

  // Adds link `link` whose body frame is `frame`, then its children in document order.
  void add_link(const urdf::Link& link, int frame, std::set<std::string>& seen) {
    if (!seen.insert(link.name).second) fail("link '" + link.name + "'", "is reached twice: the tree has a cycle");
    if (link.inertial) b.add_inertia(frame, inertia(link));
    for (const auto& v : link.visual_array) geometry(link, frame, v->geometry, v->origin, v->name, false);
    for (const auto& c : link.collision_array) geometry(link, frame, c->geometry, c->origin, c->name, true);

    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(), [&](const auto& x, const auto& y) {
      return joint_rank[x->name] < joint_rank[y->name];
    });
    for (const auto& j : children) {
      const std::string el = "joint '" + j->name + "'";
      const SE3 origin = pose(j->parent_to_joint_origin_transform, el);
      const Vector3 axis(j->axis.x, j->axis.y, j->axis.z);
      finite(el, "<axis>", {axis.x(), axis.y(), axis.z()});
      JointLimits lim;
      if (j->limits) {
        finite(el, "<limit>", {j->limits->lower, j->limits->upper, j->limits->velocity, j->limits->effort});
        lim.lower = j->limits->lower;
        lim.upper = j->limits->upper;
        lim.velocity = j->limits->velocity;
        lim.effort = j->limits->effort;
        if (j->type != urdf::Joint::CONTINUOUS && lim.lower > lim.upper)
          fail(el, "<limit> lower " + std::to_string(lim.lower) + " is above upper " + std::to_string(lim.upper));
        if (lim.velocity < 0 || lim.effort < 0) fail(el, "<limit> velocity and effort must not be negative");
      }
      if (j->dynamics) {
        finite(el, "<dynamics>", {j->dynamics->damping, j->dynamics->friction});
        if (j->dynamics->damping < 0 || j->dynamics->friction < 0)
          fail(el, "<dynamics> damping and friction must not be negative");
        lim.damping = j->dynamics->damping;
        lim.friction = j->dynamics->friction;
      }
      // A <mimic> on a fixed joint (TALOS "reduced" models keep them) relates nothing: ignored.
      if (j->mimic && j->type != urdf::Joint::FIXED) {
        finite(el, "<mimic>", {j->mimic->multiplier, j->mimic->offset});
        b.add_mimic(j->name, j->mimic->joint_name, j->mimic->multiplier, j->mimic->offset);
      }
      const urdf::Link* child = nullptr;
      for (const auto& c : link.child_links)
        if (c->name == j->child_link_name) child = c.get();
      if (!child) fail(el, "child link '" + j->child_link_name + "' does not exist");
      const bool has_axis = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS ||
                            j->type == urdf::Joint::PRISMATIC || j->type == urdf::Joint::PLANAR;
      if (has_axis && axis.norm() < 1e-12) fail(el, "<axis> has zero length");

      int child_frame = -1;
      switch (j->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          const JointType t = j->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
          const int jf = b.add_joint(frame, t, j->name, origin, axis, lim, j->type == urdf::Joint::CONTINUOUS);
          child_frame = b.add_frame(jf, FrameType::Body, child->name, SE3::Identity());
          break;
        }
        case urdf::Joint::FLOATING: {
          const int jf = b.add_joint(frame, JointType::FreeFlyer, j->name, origin);
          child_frame = b.add_frame(jf, FrameType::Body, child->name, SE3::Identity());
          break;
        }
        case urdf::Joint::PLANAR: {
          // The joint frame's z is the plane normal: rotate the URDF joint frame onto it.
          const Matrix3 Ra = Quaternion::FromTwoVectors(Vector3::UnitZ(), axis.normalized()).toRotationMatrix();
          const int jf = b.add_joint(frame, JointType::Planar, j->name, origin * SE3(Ra, Vector3::Zero()));
          child_frame = b.add_frame(jf, FrameType::Body, child->name, SE3(Ra.transpose(), Vector3::Zero()));
          break;
        }
        case urdf::Joint::FIXED: {
          const int ff = b.add_frame(frame, FrameType::FixedJoint, j->name, origin);
          child_frame = b.add_frame(ff, FrameType::Body, child->name, SE3::Identity());
          break;
        }
        default: fail(el, "unknown joint type");
      }
      add_link(*child, child_frame, seen);
    }
  }
};

// Document order of the <joint> children of <robot>, read with tinyxml2 (urdfdom keeps none).
std::map<std::string, int> joint_document_order(const std::string& xml) {
  std::map<std::string, int> rank;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) return rank;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return rank;
  int k = 0;
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    if (const char* n = j->Attribute("name")) rank.emplace(n, k++);
  return rank;
}

}  // namespace

Model load_urdf_string(const std::string& xml, const UrdfOptions& options, const std::string& source) {
  // bounds checked before the recursive parsers see the text (a robot description is a few
  // levels deep and at most a few megabytes; the meshes are separate files)
  constexpr std::size_t kMaxDepth = 64, kMaxBytes = std::size_t{64} << 20;
  if (xml.size() > kMaxBytes)
    throw ModelError(source, "file", "is " + std::to_string(xml.size() >> 20) + " MiB; a URDF may be at most 64 MiB");
  if (detail::xml_nesting_depth(xml, kMaxDepth) > kMaxDepth)
    throw ModelError(source, "<robot>", "its elements are nested more than 64 levels deep (a URDF needs about 6)");
  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    std::lock_guard<std::mutex> lock(g_parse_mutex);  // console_bridge's handler is global
    CaptureHandler capture;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&capture);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      capture.first_error = capture.first_error.empty() ? e.what() : capture.first_error;
      urdf_model.reset();
    }
    console_bridge::useOutputHandler(previous);
    // urdfdom logs some errors (an unreadable number) and goes on with a default value: refuse those too.
    if (!urdf_model || !capture.first_error.empty())
      throw ModelError(source, "<robot>", capture.first_error.empty() ? "not a valid URDF document" : capture.first_error);
  }
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw ModelError(source, "<robot>", "no root link (the links form a cycle or there are none)");

  Loader L{source, options, ModelBuilder(urdf_model->getName().empty() ? "robot" : urdf_model->getName(), source), {}};
  L.joint_rank = joint_document_order(xml);
  int root_frame = 0;
  if (options.free_flyer) root_frame = L.b.add_joint(0, JointType::FreeFlyer, "root_joint", SE3::Identity());
  const int body = L.b.add_frame(root_frame, FrameType::Body, root->name, SE3::Identity());
  std::set<std::string> seen;
  L.add_link(*root, body, seen);
  if (seen.size() != urdf_model->links_.size()) {
    for (const auto& [name, link] : urdf_model->links_)
      if (!seen.count(name)) L.fail("link '" + name + "'", "is not connected to the root link '" + root->name + "'");
  }
  return L.b.build();
}

Model load_urdf(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, "file", "cannot be opened");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_urdf_string(ss.str(), options, path);
}

}  // namespace sinew
