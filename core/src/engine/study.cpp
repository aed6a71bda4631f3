#include "compensim/engine/study.h"

namespace compensim::engine {

void StudyTotals::merge(std::uint64_t chunk_trials, const ChunkSums& chunk) {
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].merge(chunk.rows[k].moments());
  for (std::size_t c = 0; c < counters.size(); ++c) counters[c] += chunk.counters[c];
  trials += chunk_trials;
}

}  // namespace compensim::engine
