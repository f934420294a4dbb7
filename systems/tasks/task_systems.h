// The loops every task's judge and reset share, so a task writes only what is its own: how to
// place its objects, and what success and failure mean.
#pragma once

#include <cmath>
#include <cstdint>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/sim/mujoco_scene.h"
#include "systems/tasks/task_common.h"

namespace ohprl::task {

/// A judge reads the scene, the physics and the layout and writes the step's outcome.
inline void declare_judge(Declaration& d) {
  d.in_phase(Phase::judge)
      .read<MujocoScene>()
      .read<SimState>()
      .read<PhysicsStatus>()
      .read<TaskLayout>()
      .write<StepOutcome>()
      .write<EpisodeClock>()
      .write<TaskStatus>();
}

struct Verdict {
  bool success = false;
  TaskEvent failure = TaskEvent::none;
};

/// For every entity: `judge(entity, data, layout, table_force)` -> Verdict, where table_force is
/// the physics step's peak arm-on-table force; then the episode bookkeeping (end_step).
template <class Judge>
void judge_each(SystemContext& context, double time_limit_s, Judge judge) {
  const MujocoScene& scene = context.read<MujocoScene>();
  const auto states = context.read<SimState>();
  const auto physics = context.read<PhysicsStatus>();
  const auto layouts = context.read<TaskLayout>();
  const auto outcomes = context.write<StepOutcome>();
  const auto clocks = context.write<EpisodeClock>();
  const auto statuses = context.write<TaskStatus>();
  const auto time_limit =
      static_cast<std::int64_t>(std::ceil(time_limit_s / scene.control_dt - 1e-9));
  context.for_each_entity([&](Entity e) {
    TaskStatus& status = statuses[e];
    const double table_force = physics[e].max_table_force;
    status.max_table_force = std::max(status.max_table_force, table_force);
    const Verdict v = judge(e, states[e].data.get(), layouts[e], table_force);
    end_step(v.success && v.failure == TaskEvent::none, v.failure, time_limit, outcomes[e],
             clocks[e], status);
  });
}

/// A reset reads the outcome and rewrites the finished entities' state.
inline void declare_reset(Declaration& d) {
  d.in_phase(Phase::record)
      .read<MujocoScene>()
      .read<StepOutcome>()
      .write<SimState>()
      .write<EpisodeClock>()
      .write<TaskLayout>()
      .write<TaskStatus>()
      .write<TaskProgress>();
}

/// For every entity whose episode ended (every entity when `first`): the arm at home with joint
/// noise of std `arm_jitter`, then `place(rng, data, layout)` puts the task's objects and fills
/// the layout, then mj_forward, a new episode clock and a clean status and progress.
template <class Place>
void reset_finished(SystemContext& context, bool first, double arm_jitter, Place place) {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const auto outcomes = context.read<StepOutcome>();
  const auto states = context.write<SimState>();
  const auto clocks = context.write<EpisodeClock>();
  const auto layouts = context.write<TaskLayout>();
  const auto statuses = context.write<TaskStatus>();
  const auto progress = context.write<TaskProgress>();
  context.for_each_entity([&](Entity e) {
    if (!first && !outcomes[e].done()) return;
    RandomStream rng = context.rng(e);
    mjData* d = states[e].data.get();
    reset_to_home(m, scene.robot, d);
    for (int i = 0; i < 7; ++i) d->qpos[scene.robot.qpos[i]] += rng.normal(0.0, arm_jitter);
    layouts[e] = TaskLayout{};
    place(rng, d, layouts[e]);
    mj_forward(m, d);
    restart_clock(clocks[e], first);
    statuses[e] = TaskStatus{};
    progress[e] = TaskProgress{};
    context.mark_reset(e);  // observed again before the next decision
  });
}

}  // namespace ohprl::task
