// `compensim-cli report SCENARIO --out DIR` (docs/cli.md): the scenario's own study plus the paper's
// plan studies, as figures (Qwt offscreen, VTK through OSMesa), report.html, results.json,
// results.csv and one PNG per figure. No display needed.
#pragma once

#include "common/cli_options.h"

namespace compensim::report {

/// Writes the report the options ask for. Throws InputError for rejected input (exit 2) and
/// std::runtime_error when the folder cannot be written (exit 1).
void write_report(const cli::CliOptions& options);

}  // namespace compensim::report
