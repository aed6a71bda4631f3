// What the report's tests share: the CLI binary, reading a file, and running the CLI as a user
// would, with DISPLAY and WAYLAND_DISPLAY unset.
#pragma once

#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace report_test {

namespace fs = std::filesystem;

inline const std::string kCli = COMPENSIM_CLI;

inline std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The lock file a report into a DIR named `name` holds beside it (docs/cli.md, "The report"):
/// `.compensim-lock-` and the FNV-1a 64-bit hash of the name in 16 hex digits.
inline std::string lock_name(const std::string& name) {
  std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV's offset basis and prime, as published
  for (const unsigned char c : name) hash = (hash ^ c) * 0x100000001b3ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return std::string(".compensim-lock-") + hex;
}

/// The names under `folder` that a report writes beside its DIR while it runs: its lock file and
/// temporary folders.
inline std::vector<std::string> report_leftovers(const fs::path& folder) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().filename().string().rfind(".compensim-", 0) == 0) found.push_back(entry.path().string());
  return found;
}

/// The exit status of std::system's `status`; -1 when the command did not exit (a signal).
inline int exit_status(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs `compensim-cli ARGS`, stdout to `stdout_file` and stderr to `stdout_file`.err.
inline int run(const std::string& args, const fs::path& stdout_file = "/dev/null") {
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " + kCli + " " + args + " > " +
                              stdout_file.string() + " 2>" + (stdout_file.string() + ".err");
  return exit_status(std::system(command.c_str()));
}

}  // namespace report_test
