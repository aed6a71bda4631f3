#include "compensim/limits.h"

namespace compensim {

const std::vector<LimitInfo>& limit_table() {
  static const std::vector<LimitInfo> table = {
      {"grid positions per stage or sweep axis", static_cast<double>(kMaxGridPositions), "",
       "plan.stage1/2/3 grids, --range, --values"},
  };
  return table;
}

}  // namespace compensim
