// compensim-cli: the command-line contract of docs/cli.md.
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "common/cli_options.h"

namespace {

/// `report` needs Qt, Qwt and VTK; the plain CLI needs none of them, so it hands the command
/// line over to compensim-report, built next to it.
[[noreturn]] void hand_over_report(char** argv) {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  std::string dir = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(argv[0]);
  dir = dir.substr(0, dir.rfind('/') + 1);
  const std::string report = dir + "compensim-report";
  argv[0] = const_cast<char*>(report.c_str());
  execv(report.c_str(), argv);
  std::cerr << "compensim-cli: error: report needs " << report
            << " (built with the GUI libraries): " << std::strerror(errno) << "\n";
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace compensim;
  if (argc > 1 && std::string(argv[1]) == "report") hand_over_report(argv);
  // exit_status_of also flushes and checks stdout and stderr: output to a full device exits 1
  // (docs/cli.md).
  return cli::exit_status_of([&] {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return cli::run_command(cli::parse_command_line(args), std::cout);
  });
}
