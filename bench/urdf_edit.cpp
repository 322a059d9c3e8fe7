// SPDX-License-Identifier: BSD-3-Clause
// URDF copies with elements removed; see urdf_edit.hpp.
#include "urdf_edit.hpp"

#include <tinyxml2.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "sinew/error.hpp"

namespace sinew::bench {

std::string write_urdf_without(const std::string& path, const std::vector<std::string>& names) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) throw ModelError(path, "<robot>", "cannot parse XML");
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ModelError(path, "<robot>", "missing");
  std::vector<tinyxml2::XMLElement*> drop;
  std::vector<std::string> found;
  for (auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    const char* name = e->Attribute("name");
    if ((kind == "link" || kind == "joint") && name && std::find(names.begin(), names.end(), name) != names.end()) {
      drop.push_back(e);
      found.emplace_back(name);
    }
  }
  for (const std::string& n : names)
    if (std::find(found.begin(), found.end(), n) == found.end())
      throw ModelError(path, "<link>/<joint> " + n, "not found");
  for (auto* e : drop) robot->DeleteChild(e);

  char tmp[] = "/tmp/sinew_bench_XXXXXX.urdf";
  const int fd = mkstemps(tmp, 5);
  if (fd < 0) throw Error("cannot create a temporary file");
  close(fd);
  if (doc.SaveFile(tmp) != tinyxml2::XML_SUCCESS) {
    std::remove(tmp);
    throw Error(std::string("cannot write ") + tmp);
  }
  return tmp;
}

}  // namespace sinew::bench
