// Episode bookkeeping shared by every task: the outcome of a step, the episode clock, and the
// log of finished episodes that metrics are computed from.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/data_registry.h"

namespace ohprl {

/// What the judge phase decided about the last step of an entity.
struct StepOutcome {
  OHPRL_COMPONENT(StepOutcome);
  double reward = 0.0;
  bool success = false;
  bool terminated = false;  // success or failure: the episode ended on its own
  bool truncated = false;   // the time limit ended it

  [[nodiscard]] bool done() const noexcept { return terminated || truncated; }
};

/// Per-entity episode counters, advanced by the judge and reset with the entity.
struct EpisodeClock {
  OHPRL_COMPONENT(EpisodeClock);
  std::int64_t episode = 0;  // index of the running episode of this entity
  std::int64_t step = 0;     // steps taken in it
  double episode_return = 0.0;
};

struct EpisodeRecord {
  std::uint64_t end_tick = 0;
  std::uint64_t entity = 0;
  std::int64_t episode = 0;
  std::int64_t length = 0;
  double episode_return = 0.0;
  bool success = false;
};

/// Every finished episode of the run, in the order they finished.
struct EpisodeLog {
  OHPRL_RESOURCE(EpisodeLog);
  std::vector<EpisodeRecord> records;
};

}  // namespace ohprl
