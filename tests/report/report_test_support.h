// What the report's tests share: the CLI binary, reading a file, and running the CLI as a user
// would, with DISPLAY and WAYLAND_DISPLAY unset.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace report_test {

namespace fs = std::filesystem;

inline const std::string kCli = COMPENSIM_CLI;

inline std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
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
