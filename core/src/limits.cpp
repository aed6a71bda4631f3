#include "compensim/limits.h"

namespace compensim {

const std::vector<LimitInfo>& limit_table() {
  static const std::vector<LimitInfo> table = {
      {"grid positions per stage or sweep axis", static_cast<double>(kMaxGridPositions), "",
       "plan.stage1/2/3 grids, --range, --values"},
      {"smallest carrier rate, and DFM rate (ratio x carrier rate)", kMinRate_deg_s, "deg/s",
       "plan.motion.object_rate_deg_s, plan.motion.dfm_to_object_rate_ratio"},
  };
  return table;
}

}  // namespace compensim
