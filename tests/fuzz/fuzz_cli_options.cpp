// Fuzz target: the CLI's argument parser (cli::parse_command_line, app/cli/cli_options.h).
// Input: the arguments after the program name, one per line.
#include <vector>

#include "common/cli_options.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = compensim::fuzz::text_of(data, size);
  std::vector<std::string> args;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const auto end = text.find('\n', start);
    args.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  compensim::fuzz::expect_accepted_or_refused([&] { compensim::cli::parse_command_line(args); });
  return 0;
}
