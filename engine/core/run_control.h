// What systems tell the loop that runs them: how many episodes have finished (for an episode
// quota, run.episodes) and whether a system's own goal is met (demonstrations recorded, labels
// collected), so that every stop condition is data a system writes, not code in a command.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"

namespace ohprl {

struct RunControl {
  OHPRL_RESOURCE(RunControl);
  std::vector<std::int64_t> episodes_by_entity;  // finished in this run, counted by the episode log
  bool stop = false;                             // a system asks the run to end after this tick
  std::string reason;                            // why, for the run's summary

  void count_episode(std::size_t entity) {
    if (episodes_by_entity.size() <= entity) episodes_by_entity.resize(entity + 1, 0);
    ++episodes_by_entity[entity];
  }
};

}  // namespace ohprl
