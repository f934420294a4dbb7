// Episode bookkeeping shared by every task: the outcome of a step, the episode clock, and the
// log of finished episodes that metrics are computed from.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/data_registry.h"

namespace ohprl {

/// Why an episode ended, or none while it runs.
enum class TaskEvent : std::uint8_t {
  none,
  success,
  tipped,         // press_bell: the bell fell over
  knocked_aside,  // press_bell: the bell was pushed away
  table_force,    // the arm pressed on the table too hard
  left_table,     // push_ball: the ball fell off
  dropped,        // move_sandbag: the bag fell outside the bin
  time_limit,     // the last: checkpoints check stored events against it
};

[[nodiscard]] const char* to_string(TaskEvent event);

/// What the judge phase decided about the last step of an entity.
struct StepOutcome {
  OHPRL_COMPONENT(StepOutcome);
  double reward = 0.0;
  bool success = false;
  bool terminated = false;   // success or failure: the episode ended on its own
  bool truncated = false;    // the time limit ended it
  bool out_of_time = false;  // the time limit was reached (whether or not the step also ended it)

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
  TaskEvent event = TaskEvent::none;  // why it ended, when the pipeline's task says
  std::int64_t takeover_steps = 0;    // steps the operator commanded (with interventions)
  std::int64_t takeover_segments = 0;
  // the segments by the cause the operator gave (the rest: unknown, as a person's)
  std::int64_t takeovers_unsafe = 0, takeovers_imminent = 0, takeovers_stall = 0;
  // the segments by the kind of correction they gave (TakeoverKind's order: clean, wrong,
  // unneeded, novice, late)
  std::array<std::int64_t, 5> takeovers_by_kind{};
  // with a reward classifier: the detector's verdict next to the classifier's (`success`)
  bool classifier_judged = false;
  bool true_success = false;
  std::int64_t reward_false_positives = 0;  // steps
  std::int64_t reward_false_negatives = 0;
};

/// Takeovers of the episode under way, counted by episode_log.
struct EpisodeInterventions {
  OHPRL_COMPONENT(EpisodeInterventions);
  std::int64_t steps = 0;
  std::int64_t segments = 0;
  std::int64_t unsafe = 0, imminent = 0, stall = 0;  // segments by cause
  std::array<std::int64_t, 5> by_kind{};             // segments by kind (TakeoverKind)
};

/// Every finished episode of the run, in the order they finished.
struct EpisodeLog {
  OHPRL_RESOURCE(EpisodeLog);
  std::vector<EpisodeRecord> records;
};

}  // namespace ohprl
