// SPDX-License-Identifier: BSD-3-Clause
// SRDF group states as Model configurations (include/sinew/model/srdf.hpp).
#include "sinew/model/srdf.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sinew/detail/xml_depth.hpp"
#include "sinew/error.hpp"
#include "sinew/model/configuration.hpp"

namespace sinew {

std::vector<NamedConfiguration> load_srdf_configurations(const Model& model, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, "file", "cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  if (xml.size() > (std::size_t{64} << 20)) throw ModelError(path, "file", "an SRDF may be at most 64 MiB");
  if (detail::xml_nesting_depth(xml, 64) > 64) throw ModelError(path, "<robot>", "its elements are nested more than 64 levels deep");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) throw ModelError(path, "file", doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ModelError(path, "robot", "no <robot> element");
  std::vector<NamedConfiguration> out;
  for (const auto* gs = robot->FirstChildElement("group_state"); gs; gs = gs->NextSiblingElement("group_state")) {
    NamedConfiguration c;
    c.name = gs->Attribute("name") ? gs->Attribute("name") : "";
    c.q = neutral(model);
    for (const auto* j = gs->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const char* name = j->Attribute("name");
      const char* value = j->Attribute("value");
      const std::string where = "group_state '" + c.name + "' joint '" + (name ? name : "") + "'";
      if (!name || !value) throw ModelError(path, where, "needs name and value attributes");
      const int id = model.find_joint(name);
      if (id <= 0) {
        c.skipped.emplace_back(name);
        continue;
      }
      const JointModel& jm = model.joints[static_cast<std::size_t>(id)];
      std::istringstream in(value);
      std::vector<double> x;
      double d;
      while (in >> d) x.push_back(d);
      if (!in.eof()) throw ModelError(path, where, "value '" + std::string(value) + "' is not a list of numbers");
      if (jm.unbounded && jm.nq == 2 && x.size() == 1) {  // a continuous joint (cos, sin) given by its angle
        c.q[jm.idx_q] = std::cos(x[0]), c.q[jm.idx_q + 1] = std::sin(x[0]);
        continue;
      }
      if (static_cast<int>(x.size()) != jm.nq)
        throw ModelError(path, where, "value '" + std::string(value) + "' needs " + std::to_string(jm.nq) + " numbers");
      for (int k = 0; k < jm.nq; ++k) c.q[jm.idx_q + k] = x[static_cast<std::size_t>(k)];
    }
    out.push_back(std::move(c));
  }
  return out;
}

VectorX srdf_configuration(const Model& model, const std::string& path, const std::string& name) {
  const std::vector<NamedConfiguration> all = load_srdf_configurations(model, path);
  std::string names;
  for (const NamedConfiguration& c : all) {
    if (c.name == name) return c.q;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw ArgumentError(path + ": no group_state named '" + name + "' (the file has: " + (names.empty() ? "none" : names) + ")");
}

}  // namespace sinew
