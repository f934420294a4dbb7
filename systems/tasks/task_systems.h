// The loops every task's judge and reset share, so a task writes only what is its own: how to
// place its objects, and what success and failure mean.
#pragma once

#include <cmath>
#include <cstdint>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "engine/core/typed_system.h"
#include "systems/sim/mujoco_scene.h"
#include "systems/tasks/task_common.h"

namespace ohprl::task {

/// A judge reads the scene, the physics and the layout and writes the step's outcome; one that
/// keeps more of its own (move_sandbag's TaskProgress) lists it as `Extra`.
template <class... Extra>
using JudgeOf = TypedSystem<Phase::judge, const MujocoScene, const SimState, const PhysicsStatus,
                            const TaskLayout, StepOutcome, EpisodeClock, TaskStatus, Extra...>;
using TaskJudge = JudgeOf<>;

struct Verdict {
  bool success = false;
  TaskEvent failure = TaskEvent::none;
};

/// For every entity: `judge(entity, data, layout, table_force)` -> Verdict, where table_force is
/// the physics step's peak arm-on-table force; then the episode bookkeeping (end_step). `view`
/// is a JudgeOf<...>::View.
template <class View, class Judge>
void judge_each(SystemContext& context, const View& view, double time_limit_s, Judge judge) {
  const MujocoScene& scene = view.template get<MujocoScene>();
  const auto states = view.template get<SimState>();
  const auto physics = view.template get<PhysicsStatus>();
  const auto layouts = view.template get<TaskLayout>();
  const auto outcomes = view.template get<StepOutcome>();
  const auto clocks = view.template get<EpisodeClock>();
  const auto statuses = view.template get<TaskStatus>();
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
using TaskReset = TypedSystem<Phase::record, const MujocoScene, const StepOutcome, SimState,
                              EpisodeClock, TaskLayout, TaskStatus, TaskProgress>;

/// For every entity whose episode ended (every entity when `first`): the arm at home with joint
/// noise of std `arm_jitter`, then `place(rng, data, layout)` puts the task's objects and fills
/// the layout, then mj_forward, a new episode clock and a clean status and progress.
template <class Place>
void reset_finished(SystemContext& context, const TaskReset::View& view, bool first,
                    double arm_jitter, Place place) {
  const MujocoScene& scene = view.get<MujocoScene>();
  const mjModel* m = scene.model.get();
  const auto outcomes = view.get<StepOutcome>();
  const auto states = view.get<SimState>();
  const auto clocks = view.get<EpisodeClock>();
  const auto layouts = view.get<TaskLayout>();
  const auto statuses = view.get<TaskStatus>();
  const auto progress = view.get<TaskProgress>();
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
