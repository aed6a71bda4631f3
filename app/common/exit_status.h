// The exit status of docs/cli.md, shared by compensim-cli and compensim-report: 0 success,
// 2 rejected input, 1 anything else, a failed write to stdout or stderr included.
#pragma once

#include <functional>

namespace compensim::cli {

/// Runs `body` and maps what it throws to docs/cli.md's exit status: InputError → 2 with one
/// line on stderr, any other exception → 1; otherwise body's own status. Then flushes stdout
/// and stderr: a write that failed (a full disk, /dev/full, a closed pipe) turns a 0 into 1,
/// with a message on stderr.
int exit_status_of(const std::function<int()>& body);

}  // namespace compensim::cli
