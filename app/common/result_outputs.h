// The --json and --csv outputs of a command (docs/cli.md, "Input and output files"), shared by
// compensim-cli and compensim-report: checked before the work starts, written after it.
#pragma once

#include <ostream>
#include <string>

#include "common/cli_options.h"

namespace compensim::cli {

/// An output that cannot be written fails before the study, not after it (exit 1), and so do
/// (exit 2) two outputs into one standard stream or into the file a stream is redirected to,
/// and an output to a standard stream that was closed at start-up.
void check_outputs(const CliOptions& options);

/// Whether --json or --csv writes to stdout, as `-` or by a name of it (/dev/stdout, /dev/fd/1,
/// …): then nothing else goes there, the human-readable text included (docs/cli.md).
bool output_takes_stdout(const CliOptions& options);

/// The JSON document's text to --json: `out` for "-", else the file (atomically when regular).
void emit_json(const CliOptions& options, const std::string& text, std::ostream& out);

/// The CSV table's text to --csv.
void emit_csv(const CliOptions& options, const std::string& text);

}  // namespace compensim::cli
