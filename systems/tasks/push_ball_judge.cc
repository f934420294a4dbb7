#include "systems/tasks/push_ball_judge.h"

#include <cmath>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/tasks/push_ball_scene.h"

namespace ohprl {

void PushBallJudge::declare(Declaration& d) const {
  d.in_phase(Phase::judge)
      .read<MujocoScene>()
      .read<SimState>()
      .read<PhysicsStatus>()
      .read<TaskLayout>()
      .write<StepOutcome>()
      .write<EpisodeClock>()
      .write<TaskStatus>();
}

void PushBallJudge::run(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::BallIndex ball = task::index_ball(m);
  const auto states = context.read<SimState>();
  const auto physics = context.read<PhysicsStatus>();
  const auto layouts = context.read<TaskLayout>();
  const auto outcomes = context.write<StepOutcome>();
  const auto clocks = context.write<EpisodeClock>();
  const auto statuses = context.write<TaskStatus>();
  const auto time_limit =
      static_cast<std::int64_t>(std::ceil(params_.time_limit_s / scene.control_dt - 1e-9));

  context.for_each_entity([&](Entity e) {
    const mjData* d = states[e].data.get();
    TaskStatus& status = statuses[e];
    const double table_force = physics[e].max_table_force;  // peak over the substeps
    status.max_table_force = std::max(status.max_table_force, table_force);
    const mjtNum* at = d->xpos + 3 * ball.ball.body;
    const bool on_table = at[0] > ball.table_low[0] && at[0] < ball.table_high[0] &&
                          at[1] > ball.table_low[1] && at[1] < ball.table_high[1] &&
                          at[2] > 0.5 * ball.radius;
    const auto& goal = layouts[e].goal;
    const double to_goal = std::hypot(at[0] - goal[0], at[1] - goal[1]);

    TaskEvent failure = TaskEvent::none;
    if (!on_table) {
      failure = TaskEvent::left_table;
    } else if (table_force > params_.max_table_force) {
      failure = TaskEvent::table_force;
    }
    const bool success = failure == TaskEvent::none && to_goal < layouts[e].goal_radius;
    task::end_step(success, failure, time_limit, outcomes[e], clocks[e], status);
  });
}

}  // namespace ohprl
