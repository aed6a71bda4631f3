// compensim-cli: the command-line contract of ../shared/docs/CLI.md.
#include <iostream>
#include <string>
#include <vector>

#include "cli_options.h"
#include "commands.h"
#include "compensim/errors.h"

int main(int argc, char** argv) {
  using namespace compensim;
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return cli::run_command(cli::parse_command_line(args), std::cout);
  } catch (const InputError& e) {
    std::cerr << "compensim-cli: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "compensim-cli: error: " << e.what() << "\n";
    return 1;
  }
}
