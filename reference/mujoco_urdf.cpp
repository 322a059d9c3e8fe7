// SPDX-License-Identifier: BSD-3-Clause
// URDF preparation for MuJoCo's URDF importer; see mujoco_urdf.hpp.
#include "mujoco_urdf.hpp"

#include <tinyxml2.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace sinew::reference {

std::string mujoco_urdf_text(const std::string& path, const MujocoUrdfOptions& opt) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) throw std::runtime_error(path + ": cannot parse XML");
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error(path + ": no <robot>");
  // drop elements MuJoCo would try to resolve (meshes) or does not need
  std::vector<tinyxml2::XMLElement*> drop;
  for (auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    if (n == "gazebo" || n == "transmission" || n == "mujoco") drop.push_back(e);
    if (n == "link")
      for (auto* g = e->FirstChildElement(); g; g = g->NextSiblingElement()) {
        const std::string gn = g->Name();
        if (gn == "visual" || gn == "collision") drop.push_back(g);
      }
  }
  for (auto* e : drop) e->Parent()->DeleteChild(e);

  auto* mj = doc.NewElement("mujoco");
  auto* compiler = doc.NewElement("compiler");
  compiler->SetAttribute("discardvisual", "true");
  compiler->SetAttribute("fusestatic", opt.fuse_static ? "true" : "false");
  compiler->SetAttribute("balanceinertia", opt.balance_inertia ? "true" : "false");
  compiler->SetAttribute("strippath", "true");
  mj->InsertEndChild(compiler);
  robot->InsertFirstChild(mj);

  if (opt.free_flyer) {
    // the root link is the one that is no joint's child
    std::vector<std::string> children;
    for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
      if (auto* c = j->FirstChildElement("child")) children.push_back(c->Attribute("link") ? c->Attribute("link") : "");
    std::string root;
    for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
      const std::string n = l->Attribute("name") ? l->Attribute("name") : "";
      bool is_child = false;
      for (const auto& c : children) is_child = is_child || c == n;
      if (!is_child) {
        root = n;
        break;
      }
    }
    if (root.empty()) throw std::runtime_error(path + ": no root link");
    // MuJoCo maps a URDF link named "world" onto its world body, and accepts a free joint only on
    // a child of the world body: the floating joint must hang from a link called "world".
    if (root == "world")
      throw std::runtime_error(path + ": the root link is already 'world'; cannot add a floating joint above it");
    auto* world = doc.NewElement("link");
    world->SetAttribute("name", "world");
    auto* joint = doc.NewElement("joint");
    joint->SetAttribute("name", "root_joint");
    joint->SetAttribute("type", "floating");
    auto* parent = doc.NewElement("parent");
    parent->SetAttribute("link", "world");
    auto* child = doc.NewElement("child");
    child->SetAttribute("link", root.c_str());
    joint->InsertEndChild(parent);
    joint->InsertEndChild(child);
    robot->InsertAfterChild(mj, world);
    robot->InsertAfterChild(world, joint);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::string write_mujoco_urdf(const std::string& path, const MujocoUrdfOptions& opt) {
  const std::string text = mujoco_urdf_text(path, opt);
  char name[] = "/tmp/sinew_mujoco_XXXXXX.urdf";
  const int fd = mkstemps(name, 5);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file");
  close(fd);
  std::ofstream(name) << text;
  return name;
}

}  // namespace sinew::reference
