// SPDX-License-Identifier: BSD-3-Clause
// Standalone driver for the fuzz targets: runs every file given (directories recursively, in
// sorted order) through LLVMFuzzerTestOneInput once. Used without libFuzzer, with any compiler,
// to replay the seed corpus in CI (ctest fuzz_urdf_corpus_replay). A finding aborts the process;
// the name of the file being run is printed first so the failing input is known.
//
//   fuzz_urdf_replay [-v] <file or directory>...
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  bool verbose = false;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-v") {
      verbose = true;
      continue;
    }
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      for (const auto& e : fs::recursive_directory_iterator(arg))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::is_regular_file(arg, ec)) {
      files.push_back(arg);
    } else {
      std::fprintf(stderr, "fuzz replay: %s: no such file or directory\n", arg.c_str());
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [-v] <file or directory>...  (no input files found)\n", argv[0]);
    return 2;
  }
  std::sort(files.begin(), files.end());

  const auto t0 = std::chrono::steady_clock::now();
  std::size_t bytes = 0;
  for (const fs::path& p : files) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "fuzz replay: cannot read %s\n", p.c_str());
      return 2;
    }
    const std::vector<char> buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (verbose) std::fprintf(stderr, "running %s (%zu bytes)\n", p.c_str(), buf.size());
    else std::fprintf(stderr, "\rrunning %-70.70s", p.filename().c_str());  // named on a crash
    bytes += buf.size();
    // a copy in its own allocation, as libFuzzer does, so ASan sees reads past the end
    std::vector<std::uint8_t> data(buf.begin(), buf.end());
    LLVMFuzzerTestOneInput(data.data(), data.size());
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "\r%-80s\r", "");
  std::printf("fuzz replay: %zu inputs (%zu bytes) ran without a finding in %.2f s\n", files.size(), bytes, s);
  return 0;
}
