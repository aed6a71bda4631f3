// compensim-cli's commands (CLI.md). Each returns the process exit status.
#pragma once

#include <functional>
#include <ostream>

#include "cli_options.h"
#include "exit_status.h"  // exit_status_of, shared with the report

namespace compensim::cli {

int run_command(const CliOptions& options, std::ostream& out);

}  // namespace compensim::cli
