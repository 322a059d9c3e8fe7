// SPDX-License-Identifier: BSD-3-Clause
// `sinew bench ...` runs `sinew-bench ...` from the directory of this executable. The benchmarks
// time sinew against KDL and MuJoCo, so they are a separate program of the build tree: the
// installed command links neither.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"
#include "sinew/error.hpp"

namespace sinew::cli {

namespace {
[[noreturn]] void exec_bench(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bench = (ec ? fs::path(".") : self.parent_path()) / "sinew-bench";
  if (!fs::is_regular_file(bench))
    throw Error("sinew bench: no benchmarks beside this sinew (" + bench.string() +
                "): they are built in a source tree, by scripts/bench.sh or scripts/build.sh");
  std::vector<std::string> argv_s{bench.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  throw Error("sinew bench: cannot run " + bench.string() + ": " + std::strerror(errno));
}
}  // namespace

void setup_bench(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "time sinew against the reference libraries (kin, dyn, qp, ik)");
  bench->prefix_command();
  bench->set_help_flag();  // `sinew bench --help` is sinew-bench's help
  bench->allow_extras();
  bench->callback([bench] { exec_bench(bench->remaining()); });
}

}  // namespace sinew::cli
