#include "systems/tasks/move_sandbag_reset.h"

#include <stdexcept>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/sim/mujoco_scene.h"
#include "systems/tasks/move_sandbag_scene.h"

namespace ohprl {

// the bag's centre when it rests on the table
constexpr double kBagRestHeight = 0.034;

MoveSandbagReset::MoveSandbagReset(Params params) : params_(std::move(params)) {
  for (const auto* range : {&params_.bag_x_range, &params_.bag_y_range, &params_.bag_yaw_range,
                            &params_.bin_x_range, &params_.bin_y_range}) {
    if ((*range)[0] > (*range)[1]) throw std::invalid_argument("ranges are [low, high]");
  }
}

void MoveSandbagReset::declare(Declaration& d) const {
  d.in_phase(Phase::record)
      .read<MujocoScene>()
      .read<StepOutcome>()
      .write<SimState>()
      .write<EpisodeClock>()
      .write<TaskLayout>()
      .write<TaskStatus>()
      .write<TaskProgress>();
}

void MoveSandbagReset::prepare(SystemContext& context) const { reset(context, true); }

void MoveSandbagReset::run(SystemContext& context) const { reset(context, false); }

void MoveSandbagReset::reset(SystemContext& context, bool first) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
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
    reset_to_home(m, scene.robot, d);  // also returns the bag's shell joints to rest
    for (int i = 0; i < 7; ++i) d->qpos[scene.robot.qpos[i]] += rng.normal(0.0, params_.arm_jitter);
    TaskLayout& layout = layouts[e];
    layout = TaskLayout{};
    layout.object_start = {rng.uniform(params_.bag_x_range[0], params_.bag_x_range[1]),
                           rng.uniform(params_.bag_y_range[0], params_.bag_y_range[1]),
                           kBagRestHeight};
    layout.object_yaw = rng.uniform(params_.bag_yaw_range[0], params_.bag_yaw_range[1]);
    layout.goal = {rng.uniform(params_.bin_x_range[0], params_.bin_x_range[1]),
                   rng.uniform(params_.bin_y_range[0], params_.bin_y_range[1]), 0.0};
    task::place(m, d, bag.bag, layout.object_start, layout.object_yaw);
    d->mocap_pos[3 * bag.bin_mocap + 0] = layout.goal[0];
    d->mocap_pos[3 * bag.bin_mocap + 1] = layout.goal[1];
    mj_forward(m, d);
    task::restart_clock(clocks[e], first);
    statuses[e] = TaskStatus{};
    progress[e] = TaskProgress{};
  });
}

}  // namespace ohprl
