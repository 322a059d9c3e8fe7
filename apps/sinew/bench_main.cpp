// SPDX-License-Identifier: BSD-3-Clause
// sinew-bench: the benchmark subcommands of `sinew bench` (kin, dyn, qp, ik), which time sinew
// against KDL and MuJoCo in the same run. Built in a source tree only, never installed.
#include "cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sinew bench: time sinew against the reference libraries, same samples, same run"};
  app.name("sinew bench");
  sinew::cli::setup_bench_commands(app);
  return sinew::cli::run(app, argc, argv);
}
