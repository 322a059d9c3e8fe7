// SPDX-License-Identifier: BSD-3-Clause
// The `sinew` command: robot models, kinematics and benchmarks from a shell.
//   sinew info ROBOT          kinematic tree, sizes, mass, frames
//   sinew fk ROBOT --q ...    frame placements
//   sinew dyn ROBOT --q --v --a [--tau]   tau, M, h, G (and qdd)
//   sinew bench kin ROBOT     sinew vs KDL vs MuJoCo timings
//   sinew joint --example     the worked single-joint control example
//   sinew demo                a simulated Panda finds a hole by touch and inserts a peg
//   sinew walk                a biped walking in the simulator: footsteps, DCM, whole-body control
//   sinew trot                a quadruped in the simulator: gait, footholds, convex MPC, whole-body control
//   sinew hop                 Raibert's planar one-legged hopper in the simulator
//   sinew zmp-preview         ZMP preview control of the cart-table model on a straight walk
//   sinew dcm-push            a push on the LIP under DCM tracking, standing or walking
// Every subcommand takes --json. Errors: one line on stderr, exit code 1 (2 for usage errors).
#include <csignal>

#include "cli.hpp"
#include "sinew/error.hpp"

int main(int argc, char** argv) {
  // Under a file-size limit a write past it fails with EFBIG and is reported, instead of the
  // default action of SIGXFSZ (killing the process with a half-written file).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"sinew: kinematics and dynamics of robots, from a robot description to joint torques"};
  app.require_subcommand(1);
  sinew::cli::setup_info(app);
  sinew::cli::setup_fk(app);
  sinew::cli::setup_dyn(app);
  sinew::cli::setup_ik(app);
  sinew::cli::setup_workspace(app);
  sinew::cli::setup_singularity(app);
  sinew::cli::setup_bench(app);
  sinew::cli::setup_qp(app);
  sinew::cli::setup_rt_check(app);
  sinew::cli::setup_bus(app);
  sinew::cli::setup_joint(app);
  sinew::cli::setup_sim(app);
  sinew::cli::setup_impedance(app);
  sinew::cli::setup_demo(app);
  sinew::cli::setup_wbc(app);
  sinew::cli::setup_walk(app);
  sinew::cli::setup_trot(app);
  sinew::cli::setup_hop(app);
  sinew::cli::setup_zmp_preview(app);
  sinew::cli::setup_dcm_push(app);
  sinew::cli::setup_report_example(app);
  return sinew::cli::run(app, argc, argv);
}
