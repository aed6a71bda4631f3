#pragma once
// Numbers in the window's sentences (docs/translations.md): one format for seconds, and the
// count Qt's %n plural forms choose by.

#include <climits>
#include <cstdint>

#include <QString>

namespace compensim::widgets {

/// Elapsed or remaining time as shown everywhere in the window: seconds with two decimals.
inline QString secondsText(double seconds_s) {
  return QString::number(seconds_s, 'f', 2);
}

/// The count a tr(…, nullptr, n) call takes. Counts are far below INT_MAX by the stated limits
/// (docs/limits.md); a larger one keeps its last two digits, which is all that Ukrainian and
/// Russian plural rules look at, so the form stays right.
inline int pluralCount(std::uint64_t count) {
  if (count <= static_cast<std::uint64_t>(INT_MAX)) return static_cast<int>(count);
  return static_cast<int>(1000000000 + count % 100);
}

}  // namespace compensim::widgets
