// Built-in scenarios of METHOD.md §5. The same documents ship as files in
// resources/scenarios/ (a test keeps the two equal).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compensim/scenario.h"

namespace compensim {

struct PresetInfo {
  std::string name;
  std::string description;  ///< one line, for `compensim-cli presets` and the GUI menu
};

std::vector<PresetInfo> preset_list();
/// The preset called `name`, or nullopt.
std::optional<Scenario> find_preset(std::string_view name);

}  // namespace compensim
