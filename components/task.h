// What the task systems keep per entity: where the episode's objects and goal were placed, what
// happened in it so far, and the scripted expert's memory.
#pragma once

#include <array>
#include <cstdint>

#include "components/episode.h"
#include "engine/core/data_registry.h"

namespace ohprl {

struct TaskStatus {
  OHPRL_COMPONENT(TaskStatus);
  TaskEvent event = TaskEvent::none;
  double max_table_force = 0.0;  // N, over the episode so far
};

/// The episode's random placement, drawn by the task's reset system.
struct TaskLayout {
  OHPRL_COMPONENT(TaskLayout);
  std::array<double, 3> object_start{};
  double object_yaw = 0.0;
  std::array<double, 3> goal{};
  double goal_radius = 0.0;
};

/// Progress a task's judge remembers within an episode.
struct TaskProgress {
  OHPRL_COMPONENT(TaskProgress);
  bool lifted = false;  // move_sandbag: the bag has been off the table
};

/// The scripted expert's state machine (systems keep no state of their own).
struct ExpertMemory {
  OHPRL_COMPONENT(ExpertMemory);
  int phase = 0;
  int steps_in_phase = 0;
  // the wrong strategy's own stage (an expert that gives one: ReferenceAction::wrong)
  int wrong_phase = 0;
  int wrong_steps_in_phase = 0;
  // which of the task's valid strategies this episode follows (an expert that has several)
  int strategy = 0;
};

}  // namespace ohprl
