// The one-line progress report of a long run, over its last episodes.
#pragma once

#include <cstdint>
#include <string>

#include "engine/core/world.h"

namespace ohprl::sessions {

/// "step 1200/10000  episodes 40  success 95%  interventions 3%  41 steps/s  82 updates/s
/// ETA 3:34": rates over the last 20 episodes, speeds since `first_step` (`seconds` ago).
[[nodiscard]] std::string progress_line(const World& world, std::uint64_t total, double seconds,
                                        std::uint64_t first_step, std::int64_t updates);

}  // namespace ohprl::sessions
