// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Models and random states shared by the dynamics tests: every bundled model, fixed base and
// free-flyer, with fixed seeds.
#include <string>
#include <vector>

#include "sinew/model/configuration.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::test {

struct DynCase {
  std::string file;
  bool free_flyer;
  std::string name() const {
    std::string n = file.substr(0, file.find('.')) + (free_flyer ? "_ff" : "");
    for (char& c : n)
      if (c == '-') c = '_';
    return n;
  }
};

inline std::vector<DynCase> dyn_cases() {
  std::vector<DynCase> out;
  for (const char* f : {"ur5_robot.urdf", "panda.urdf", "solo12.urdf", "go2.urdf", "talos_reduced.urdf",
                        "double_pendulum_simple.urdf", "simple_humanoid_classical.urdf"})
    for (bool ff : {false, true}) out.push_back({f, ff});
  return out;
}

inline Model load_case(const DynCase& c) {
  return load_urdf(std::string(SINEW_MODELS_DIR) + "/" + c.file, {.free_flyer = c.free_flyer});
}

inline VectorX random_vector(int n, std::uint64_t& seed, double scale = 1.0) {
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * (2 * uniform01(seed) - 1);
  return v;
}

/// Relative error |a - b| / (1 + |b|) in the max norm.
template <class A, class B>
double rel_err(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

}  // namespace sinew::test
