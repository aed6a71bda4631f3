#include "compensim/limits.h"

namespace compensim {

const std::vector<LimitInfo>& limit_table() {
  static const std::vector<LimitInfo> table = {
      {"grid positions per stage or sweep axis", static_cast<double>(kMaxGridPositions), "",
       "plan.stage1/2/3 grids, --range, --values"},
      {"scenario file size", static_cast<double>(kMaxScenarioFileBytes), "bytes",
       "SCENARIO files (CLI, GUI)"},
      {"sweep size: points x trials x readings per trial", kMaxSweepReadings, "readings",
       "sweep, report --param (override: --allow-large)"},
  };
  return table;
}

}  // namespace compensim
