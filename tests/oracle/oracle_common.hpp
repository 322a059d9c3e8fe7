// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared helpers of the oracle tests (sinew against KDL, MuJoCo and finite differences).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::oracle {

inline std::string model_path(const std::string& name) { return std::string(SINEW_MODELS_DIR) + "/" + name + ".urdf"; }

/// Every bundled model, and those that are also tested with a free-flyer root.
inline const std::vector<std::string>& all_models() {
  static const std::vector<std::string> m{"double_pendulum_simple", "go2", "panda", "simple_humanoid_classical",
                                          "solo12", "talos_reduced", "ur5_robot"};
  return m;
}
inline const std::vector<std::string>& free_flyer_models() {
  static const std::vector<std::string> m{"solo12", "go2", "talos_reduced", "simple_humanoid_classical"};
  return m;
}

struct ModelCase {
  std::string name;
  bool free_flyer = false;
  std::string label() const { return name + (free_flyer ? "_ff" : ""); }
};
inline std::vector<ModelCase> all_model_cases() {
  std::vector<ModelCase> out;
  for (const auto& n : all_models()) out.push_back({n, false});
  for (const auto& n : free_flyer_models()) out.push_back({n, true});
  return out;
}
inline void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.label(); }

inline Model load_case(const ModelCase& c) {
  UrdfOptions o;
  o.free_flyer = c.free_flyer;
  return load_urdf(model_path(c.name), o);
}

/// sinew::random_configuration, except that one-dof joints with an empty limit range get a value
/// uniform in [-pi, pi] (revolute) or [-0.5, 0.5] (prismatic): double_pendulum_simple declares
/// lower = upper = 0 on both joints, which would pin every sample at q = 0 and test nothing.
inline void sample_configuration(const Model& model, std::uint64_t& seed, VectorX& q) {
  random_configuration(model, seed, q);
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    if (j.nq != 1 || model.upper_position_limit[j.idx_q] - model.lower_position_limit[j.idx_q] > 1e-9) continue;
    const double u = 2 * uniform01(seed) - 1;
    q[j.idx_q] = is_revolute(j.type) ? 3.141592653589793 * u : 0.5 * u;
  }
}

/// Index of the Body frame called `name`, -1 if none.
inline int body_frame(const Model& model, const std::string& name) {
  for (int f = 0; f < model.nframes(); ++f)
    if (model.frames[f].type == FrameType::Body && model.frames[f].name == name) return f;
  return -1;
}

/// Running maximum of an error, printed at the end of a test so the report shows the margins.
struct MaxError {
  std::string what;
  double value = 0.0;
  void update(double e) { value = std::max(value, e); }
  void print(const std::string& model) const { std::printf("[ max error ] %-28s %-40s %.3e\n", model.c_str(), what.c_str(), value); }
};

template <class A, class B>
double max_abs_diff(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace sinew::oracle
