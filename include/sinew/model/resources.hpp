// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where sinew's data lives: the bundled robot models and the web page bundles, found relative to
// the installed (or built) libraries, so that a prefix can be moved and nothing names the build
// or the source tree. A build tree and an install have the same shape:
//   <prefix>/lib/libsinew_model.so   <prefix>/share/sinew/models   <prefix>/share/sinew/web
// $SINEW_DATA_DIR (a directory holding models/ and web/) takes precedence.
#include <string>
#include <string_view>

namespace sinew {

/// The directory <data>/<kind> for kind "models" or "web": $SINEW_DATA_DIR/<kind> when the
/// variable is set, else <directory of this library>/../share/sinew/<kind>. The directory may not
/// exist (a build without the web bundles): callers say what is missing.
std::string resource_dir(std::string_view kind);

}  // namespace sinew
