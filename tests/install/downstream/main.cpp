// SPDX-License-Identifier: BSD-3-Clause
// A user's program: load a robot with the installed sinew, print a frame placement, run the
// dynamics on a Data made by the library and freed here, and compare the layout of sinew's types
// as this program sees them with the library's (they must agree whatever this program's flags).
#include <sinew/dynamics/aba.hpp>
#include <sinew/dynamics/crba.hpp>
#include <sinew/kinematics/forward.hpp>
#include <sinew/model/urdf.hpp>

#include <cstdio>
#include <memory>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const sinew::Layout here = sinew::layout_here(), lib = sinew::layout_of_library();
  if (!(here == lib)) {
    std::printf("layout mismatch: sizeof(Data) %zu here, %zu in the library; alignof(Matrix6) %zu here, %zu there\n",
                here.data_size, lib.data_size, here.matrix6_align, lib.matrix6_align);
    return 1;
  }
  const sinew::Model model = sinew::load_urdf(argv[1]);
  auto data = std::make_unique<sinew::Data>(model);
  sinew::forward_kinematics(model, *data, sinew::neutral(model));
  const sinew::SE3& M = sinew::update_frame_placement(model, *data, model.frame_id("tool0"));
  std::printf("tool0 at %.6f %.6f %.6f\n", M.translation.x(), M.translation.y(), M.translation.z());
  const sinew::VectorX q = sinew::neutral(model), v = sinew::VectorX::Ones(model.nv), tau = sinew::VectorX::Zero(model.nv);
  const double m00 = sinew::crba(model, *data, q)(0, 0);
  const double a0 = sinew::aba(model, *data, q, v, tau)[0];
  std::vector<sinew::Data> many;
  for (int i = 0; i < 4; ++i) many.emplace_back(model);  // moved and freed on this side
  std::printf("M(0,0) %.6f qdd(0) %.6f layout ok (sizeof(Data) %zu)\n", m00, a0, here.data_size);
  return 0;
}
