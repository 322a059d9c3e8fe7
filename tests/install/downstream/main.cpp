// A user's program: load a robot with the installed sinew and print a frame placement.
#include <sinew/kinematics/forward.hpp>
#include <sinew/model/urdf.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const sinew::Model model = sinew::load_urdf(argv[1]);
  sinew::Data data(model);
  sinew::forward_kinematics(model, data, sinew::neutral(model));
  const sinew::SE3& M = sinew::update_frame_placement(model, data, model.frame_id("tool0"));
  std::printf("tool0 at %.6f %.6f %.6f\n", M.translation.x(), M.translation.y(), M.translation.z());
  return 0;
}
