// SPDX-License-Identifier: BSD-3-Clause
// cyclictest as a reference: spawned with the same period, priority and loop count, histogram in
// 1 us bins read back from --histfile (format of rt-tests 2.x: "NNNNNN CCCCCC" rows, "# Max
// Latencies:" and "# Histogram Overflows:" lines).
#include "tools/cyclictest.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace sinew::rt {

bool parse_cyclictest_histogram(const std::string& text, Histogram& out) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::int64_t> counts;
  std::int64_t overflow = 0, max_us = 0;
  bool any = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      auto value = [&](const char* key, std::int64_t& v) {
        if (line.rfind(key, 0) == 0) v = std::stoll(line.substr(std::string(key).size()));
      };
      value("# Max Latencies:", max_us);
      value("# Histogram Overflows:", overflow);
      continue;
    }
    std::istringstream row(line);
    std::int64_t bin = 0, c = 0;
    if (!(row >> bin >> c) || bin < 0) continue;
    if (static_cast<std::size_t>(bin) >= counts.size()) counts.resize(static_cast<std::size_t>(bin) + 1, 0);
    counts[static_cast<std::size_t>(bin)] += c;
    any = true;
  }
  if (!any) return false;
  out.reset();
  out.add_counts(counts, overflow, max_us * kMicro);
  return true;
}

int start_cyclictest(const CyclictestOptions& o, const std::string& histfile, std::string& command, std::string& error) {
  std::vector<std::string> args = {o.program, "-q", "-m", "-t1", "-i", std::to_string(o.period_ns / kMicro),
                                   "-l", std::to_string(o.loops), "-h", std::to_string(o.hist_us),
                                   "--histfile=" + histfile};
  if (o.priority > 0) args.insert(args.end(), {"-p", std::to_string(o.priority)});
  if (o.cpu >= 0) args.push_back("-a" + std::to_string(o.cpu));
  command.clear();
  for (const auto& a : args) command += (command.empty() ? "" : " ") + a;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int err = posix_spawnp(&pid, o.program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) {
    error = o.program + " could not be started (install Debian package rt-tests)";
    return -1;
  }
  return pid;
}

CyclictestResult wait_cyclictest(int pid, const std::string& histfile, const CyclictestOptions& o) {
  CyclictestResult r;
  r.latency = Histogram(o.hist_us, kMicro);
  int status = 0;
  if (pid <= 0 || waitpid(pid, &status, 0) != pid) {
    r.error = "cyclictest did not run";
    return r;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    r.error = "cyclictest failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
              "; not installed, or the priority was refused)";
    return r;
  }
  std::ifstream f(histfile);
  std::stringstream ss;
  ss << f.rdbuf();
  unlink(histfile.c_str());
  if (!parse_cyclictest_histogram(ss.str(), r.latency)) {
    r.error = "cyclictest wrote no histogram";
    return r;
  }
  r.ran = true;
  return r;
}

}  // namespace sinew::rt
