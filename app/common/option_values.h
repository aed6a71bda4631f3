// The rules of the command line's number and assignment options (docs/cli.md, docs/limits.md),
// each as the problem with a text, in the contract's words, or "" when the text is valid.
#pragma once

#include <cstdint>
#include <string>

namespace compensim::cli {

/// docs/limits.md: the smallest figure that still has room for its axes.
inline constexpr std::uint64_t kMinFigureWidthPx = 200, kMinFigureHeightPx = 150;

/// Why `text` is not a whole number in [minimum, maximum], or "" with `*value` set. Decimal
/// digits only (no sign, no base prefix, no spaces), and a number past 2^64 - 1 is above every
/// maximum rather than wrapped (docs/limits.md).
std::string whole_number_problem(const std::string& text, std::uint64_t minimum, std::uint64_t maximum,
                                 std::uint64_t* value = nullptr);

/// The whole number `text` of `option`; InputError naming the option otherwise.
std::uint64_t parse_whole(const std::string& option, const std::string& text, std::uint64_t minimum,
                          std::uint64_t maximum);

/// A duration in seconds: decimal, > 0, at most kMaxNumberMagnitude.
std::string seconds_problem(const std::string& text);

/// WIDTHxHEIGHT within docs/limits.md: each side, and their product.
std::string figure_size_problem(const std::string& text, int* width_px = nullptr, int* height_px = nullptr);

/// PATH=VALUE with a PATH.
std::string assignment_problem(const std::string& text);

}  // namespace compensim::cli
