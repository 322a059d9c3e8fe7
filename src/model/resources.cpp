// SPDX-License-Identifier: BSD-3-Clause
// Data directories relative to this library's own file (dladdr), see resources.hpp.
#include "sinew/model/resources.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace sinew {

std::string resource_dir(std::string_view kind) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SINEW_DATA_DIR"); env && *env) return (fs::path(env) / kind).string();
  Dl_info info{};
  fs::path lib;
  if (dladdr(reinterpret_cast<void*>(&resource_dir), &info) && info.dli_fname) lib = info.dli_fname;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(lib, ec);
  const fs::path dir = (ec ? lib : real).parent_path();
  return (dir / ".." / "share" / "sinew" / kind).lexically_normal().string();
}

}  // namespace sinew
