#include "systems/tasks/move_sandbag_judge.h"

#include <cmath>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/tasks/move_sandbag_scene.h"

namespace ohprl {

void MoveSandbagJudge::declare(Declaration& d) const {
  d.in_phase(Phase::judge)
      .read<MujocoScene>()
      .read<SimState>()
      .read<PhysicsStatus>()
      .write<StepOutcome>()
      .write<EpisodeClock>()
      .write<TaskStatus>()
      .write<TaskProgress>();
}

void MoveSandbagJudge::run(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  const auto states = context.read<SimState>();
  const auto physics = context.read<PhysicsStatus>();
  const auto outcomes = context.write<StepOutcome>();
  const auto clocks = context.write<EpisodeClock>();
  const auto statuses = context.write<TaskStatus>();
  const auto progress = context.write<TaskProgress>();
  const auto time_limit =
      static_cast<std::int64_t>(std::ceil(params_.time_limit_s / scene.control_dt - 1e-9));

  context.for_each_entity([&](Entity e) {
    const mjData* d = states[e].data.get();
    TaskStatus& status = statuses[e];
    const double table_force = physics[e].max_table_force;  // peak over the substeps
    status.max_table_force = std::max(status.max_table_force, table_force);
    const double height = d->xpos[3 * bag.bag.body + 2];
    if (height > params_.lift_height) progress[e].lifted = true;
    const mjtNum* v = d->qvel + bag.bag.dof;  // free joint: linear velocity first
    const bool resting = height < params_.rest_height &&
                         std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < params_.rest_speed;
    const bool touched = task::arm_touches_bag(m, d, bag);
    const bool in_bin = task::over_bin(d, bag, 0.005);

    TaskEvent failure = TaskEvent::none;
    if (progress[e].lifted && resting && !touched && !in_bin) {
      failure = TaskEvent::dropped;
    } else if (table_force > params_.max_table_force) {
      failure = TaskEvent::table_force;
    }
    const bool success = failure == TaskEvent::none && in_bin && resting && !touched;
    task::end_step(success, failure, time_limit, outcomes[e], clocks[e], status);
  });
}

}  // namespace ohprl
