#include "systems/tasks/press_bell_judge.h"

#include <cmath>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/tasks/press_bell_scene.h"

namespace ohprl {

void PressBellJudge::declare(Declaration& d) const {
  d.in_phase(Phase::judge)
      .read<MujocoScene>()
      .read<SimState>()
      .read<PhysicsStatus>()
      .read<TaskLayout>()
      .write<StepOutcome>()
      .write<EpisodeClock>()
      .write<TaskStatus>();
}

void PressBellJudge::run(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::BellIndex bell = task::index_bell(m);
  const auto states = context.read<SimState>();
  const auto physics = context.read<PhysicsStatus>();
  const auto layouts = context.read<TaskLayout>();
  const auto outcomes = context.write<StepOutcome>();
  const auto clocks = context.write<EpisodeClock>();
  const auto statuses = context.write<TaskStatus>();
  const auto time_limit = static_cast<std::int64_t>(std::ceil(params_.time_limit_s / scene.control_dt - 1e-9));
  const double min_uprightness = std::cos(params_.max_tilt_deg * 3.14159265358979323846 / 180.0);

  context.for_each_entity([&](Entity e) {
    const mjData* d = states[e].data.get();
    TaskStatus& status = statuses[e];
    const double table_force = physics[e].max_table_force;  // peak over the substeps
    status.max_table_force = std::max(status.max_table_force, table_force);
    const mjtNum* at = d->xpos + 3 * bell.bell.body;
    const auto& start = layouts[e].object_start;
    const double moved = std::hypot(at[0] - start[0], at[1] - start[1]);
    const double upright = task::bell_uprightness(d, bell);

    TaskEvent failure = TaskEvent::none;
    if (upright < min_uprightness) {
      failure = TaskEvent::tipped;
    } else if (moved > params_.max_displacement) {
      failure = TaskEvent::knocked_aside;
    } else if (table_force > params_.max_table_force) {
      failure = TaskEvent::table_force;
    }
    const bool success =
        failure == TaskEvent::none && task::button_travel(d, bell) > params_.success_travel;
    task::end_step(success, failure, time_limit, outcomes[e], clocks[e], status);
  });
}

}  // namespace ohprl
