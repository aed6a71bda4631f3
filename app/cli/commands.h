// compensim-cli's commands (CLI.md). Each returns the process exit status.
#pragma once

#include <ostream>

#include "cli_options.h"

namespace compensim::cli {

int run_command(const CliOptions& options, std::ostream& out);

}  // namespace compensim::cli
