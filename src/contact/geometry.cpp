// SPDX-License-Identifier: BSD-3-Clause
// Names of the collision shapes (contact/geometry.hpp).
#include "sinew/contact/geometry.hpp"

namespace sinew::contact {

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::Plane: return "plane";
    case Shape::Sphere: return "sphere";
    case Shape::Box: return "box";
    case Shape::Capsule: return "capsule";
    case Shape::Cylinder: return "cylinder";
    case Shape::Convex: return "convex";
  }
  return "unknown";
}

}  // namespace sinew::contact
