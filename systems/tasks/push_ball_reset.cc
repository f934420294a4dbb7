#include "systems/tasks/push_ball_reset.h"

#include <cmath>
#include <stdexcept>

#include "components/episode.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "systems/sim/mujoco_scene.h"
#include "systems/tasks/push_ball_scene.h"

namespace ohprl {

PushBallReset::PushBallReset(Params params) : params_(std::move(params)) {
  for (const auto* range : {&params_.ball_x_range, &params_.ball_y_range, &params_.goal_distance,
                            &params_.goal_x_range, &params_.goal_y_range}) {
    if ((*range)[0] > (*range)[1]) throw std::invalid_argument("ranges are [low, high]");
  }
}

void PushBallReset::declare(Declaration& d) const {
  d.in_phase(Phase::record)
      .read<MujocoScene>()
      .read<StepOutcome>()
      .write<SimState>()
      .write<EpisodeClock>()
      .write<TaskLayout>()
      .write<TaskStatus>();
}

void PushBallReset::prepare(SystemContext& context) const {
  const task::BallIndex ball = task::index_ball(context.read<MujocoScene>().model.get());
  if (params_.goal_distance[0] <= ball.goal_radius + ball.radius) {
    throw std::invalid_argument("goal_distance must start beyond the goal zone's radius plus the "
                                "ball's, or episodes begin already solved");
  }
  reset(context, true);
}

void PushBallReset::run(SystemContext& context) const { reset(context, false); }

void PushBallReset::reset(SystemContext& context, bool first) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::BallIndex ball = task::index_ball(m);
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
    layout.goal_radius = ball.goal_radius;
    // draw the ball, then a goal around it; redraw both if no goal fits (rare)
    for (int attempt = 0;; ++attempt) {
      layout.object_start = {rng.uniform(params_.ball_x_range[0], params_.ball_x_range[1]),
                             rng.uniform(params_.ball_y_range[0], params_.ball_y_range[1]),
                             ball.radius};
      bool found = false;
      for (int k = 0; k < 64 && !found; ++k) {
        const double angle = rng.uniform(-3.14159265358979323846, 3.14159265358979323846);
        const double r = rng.uniform(params_.goal_distance[0], params_.goal_distance[1]);
        layout.goal = {layout.object_start[0] + r * std::cos(angle),
                       layout.object_start[1] + r * std::sin(angle), 0.0};
        found = layout.goal[0] >= params_.goal_x_range[0] && layout.goal[0] <= params_.goal_x_range[1] &&
                layout.goal[1] >= params_.goal_y_range[0] && layout.goal[1] <= params_.goal_y_range[1];
      }
      if (found) break;
      if (attempt == 100) {
        throw RuntimeError("push_ball_reset drew no goal inside goal_x_range x goal_y_range at "
                           "goal_distance from the ball in 100 tries; widen the goal patch");
      }
    }
    task::place(m, d, ball.ball, layout.object_start, 0.0);
    d->mocap_pos[3 * ball.goal_mocap + 0] = layout.goal[0];
    d->mocap_pos[3 * ball.goal_mocap + 1] = layout.goal[1];
    mj_forward(m, d);
    task::restart_clock(clocks[e], first);
    statuses[e] = TaskStatus{};
  });
}

}  // namespace ohprl
