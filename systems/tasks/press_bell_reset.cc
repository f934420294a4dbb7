#include "systems/tasks/press_bell_reset.h"

#include <stdexcept>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/sim/mujoco_scene.h"
#include "systems/tasks/press_bell_scene.h"

namespace ohprl {

PressBellReset::PressBellReset(Params params) : params_(std::move(params)) {
  if (params_.x_range[0] > params_.x_range[1] || params_.y_range[0] > params_.y_range[1]) {
    throw std::invalid_argument("x_range and y_range are [low, high]");
  }
}

void PressBellReset::declare(Declaration& d) const {
  d.in_phase(Phase::record)
      .read<MujocoScene>()
      .read<StepOutcome>()
      .write<SimState>()
      .write<EpisodeClock>()
      .write<TaskLayout>()
      .write<TaskStatus>();
}

void PressBellReset::prepare(SystemContext& context) const { reset(context, true); }

void PressBellReset::run(SystemContext& context) const { reset(context, false); }

void PressBellReset::reset(SystemContext& context, bool first) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::BellIndex bell = task::index_bell(m);
  const auto outcomes = context.read<StepOutcome>();
  const auto states = context.write<SimState>();
  const auto clocks = context.write<EpisodeClock>();
  const auto layouts = context.write<TaskLayout>();
  const auto statuses = context.write<TaskStatus>();
  context.for_each_entity([&](Entity e) {
    if (!first && !outcomes[e].done()) return;
    RandomStream rng = context.rng(e);
    mjData* d = states[e].data.get();
    reset_to_home(m, scene.robot, d);
    for (int i = 0; i < 7; ++i) d->qpos[scene.robot.qpos[i]] += rng.normal(0.0, params_.arm_jitter);
    TaskLayout& layout = layouts[e];
    layout = TaskLayout{};
    layout.object_start = {rng.uniform(params_.x_range[0], params_.x_range[1]),
                           rng.uniform(params_.y_range[0], params_.y_range[1]), 0.0};
    task::place(m, d, bell.bell, layout.object_start, 0.0);
    mj_forward(m, d);
    task::restart_clock(clocks[e], first);
    statuses[e] = TaskStatus{};
  });
}

}  // namespace ohprl
