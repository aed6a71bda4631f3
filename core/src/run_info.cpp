#include "compensim/run_info.h"

#include <iomanip>
#include <sstream>

#include "compensim/result_io.h"

namespace compensim {

nlohmann::ordered_json run_info_document(const RunInfo& info) {
  nlohmann::ordered_json out{{"schema", info.schema},      {"scenario", scenario_document(info.scenario)},
                             {"trials", info.trials_done}, {"seed", info.scenario.seed},
                             {"threads", info.threads},    {"elapsed_s", info.elapsed_s}};
  if (info.cancelled) {
    out["cancelled"] = true;
    out["trials_requested"] = info.scenario.trials;
  }
  return out;
}

std::string run_info_text(const RunInfo& info, const std::string& counted) {
  std::ostringstream text;
  text << info.trials_done << " " << counted << ", seed " << info.scenario.seed << ", " << info.threads
       << " thread(s), " << std::setprecision(3) << info.elapsed_s << " s";
  if (info.cancelled)
    text << " (cancelled: " << info.trials_done << " of " << info.scenario.trials << " " << counted << ")";
  return text.str();
}

}  // namespace compensim
