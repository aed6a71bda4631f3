// compensim-cli's commands (CLI.md). Each returns the process exit status.
#pragma once

#include <functional>
#include <ostream>

#include "cli_options.h"

namespace compensim::cli {

int run_command(const CliOptions& options, std::ostream& out);

/// Runs `body` and maps what it throws to CLI.md's exit status: InputError → 2 with one line
/// on stderr, any other exception → 1; otherwise body's own status.
int exit_status_of(const std::function<int()>& body);

}  // namespace compensim::cli
