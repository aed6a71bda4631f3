// compensim-cli's commands (docs/cli.md). Each returns the process exit status.
#pragma once

#include <functional>
#include <ostream>

#include "common/cli_options.h"
#include "common/exit_status.h"  // exit_status_of, shared with the report

namespace compensim::cli {

int run_command(const CliOptions& options, std::ostream& out);

}  // namespace compensim::cli
