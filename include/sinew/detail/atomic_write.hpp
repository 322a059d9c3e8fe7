// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writing a file so that a failure never leaves a half file under its name: the text goes to a
// temporary beside it (same directory, so the rename stays on one file system), is flushed and
// fsync'ed, and only then renamed over the final name. Any failure (a full disk, a file-size
// limit, a missing directory) is an Error naming the file and the system's reason, and the
// temporary is removed. A program that runs under a file-size limit should ignore SIGXFSZ (the
// `sinew` command does) so that the write fails with EFBIG instead of killing the process.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "sinew/error.hpp"

namespace sinew::detail {

inline void write_file_atomically(const std::string& path, std::string_view text) {
  const std::string tmp = path + ".partial-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error("cannot write '" + path + "': " + std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed) {
    std::remove(tmp.c_str());
    throw Error("writing '" + path + "' failed: " + std::strerror(wrote ? errno : err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw Error("cannot write '" + path + "': " + std::strerror(e));
  }
}

}  // namespace sinew::detail
