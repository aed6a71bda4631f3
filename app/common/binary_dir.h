// The folder of the running program's binary. An installation keeps compensim's data beside it,
// in <binary_dir>/../share/compensim (cmake/Install.cmake, docs/install.md).
#pragma once

#include <string>

namespace compensim::cli {

/// The folder of the running binary, from /proc/self/exe (Linux), else from `argv0`.
std::string binary_dir(const char* argv0);

/// Tells the core where this binary lies (compensim::set_binary_dir), so that an installed
/// Earth-field model is found beside it (docs/earth-field.md).
void register_binary_dir(const char* argv0);

}  // namespace compensim::cli
