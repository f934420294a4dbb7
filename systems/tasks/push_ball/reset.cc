#include "systems/tasks/push_ball/reset.h"

#include <cmath>
#include <stdexcept>

#include "systems/tasks/push_ball/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

PushBallReset::PushBallReset(Params params) : params_(std::move(params)) {
  for (const auto* range : {&params_.ball_x_range, &params_.ball_y_range, &params_.goal_distance,
                            &params_.goal_x_range, &params_.goal_y_range}) {
    if ((*range)[0] > (*range)[1]) throw std::invalid_argument("ranges are [low, high]");
  }
}

void PushBallReset::prepare(SystemContext& context) const {
  const task::BallIndex ball = task::index_ball(context.read<MujocoScene>().model.get());
  if (params_.goal_distance[0] <= ball.goal_radius + ball.radius) {
    throw std::invalid_argument(
        "goal_distance must start beyond the goal zone's radius plus the "
        "ball's, or episodes begin already solved");
  }
  reset(context, View(context), true);
}

void PushBallReset::run(SystemContext& context, const View& data) const {
  reset(context, data, false);
}

void PushBallReset::draw_layout(RandomStream& rng, const task::BallIndex& ball,
                                TaskLayout& layout) const {
  // draw the ball, then a goal around it; redraw both if no goal fits (rare)
  for (int attempt = 0;; ++attempt) {
    layout.object_start = {rng.uniform(params_.ball_x_range[0], params_.ball_x_range[1]),
                           rng.uniform(params_.ball_y_range[0], params_.ball_y_range[1]),
                           ball.radius};
    for (int k = 0; k < 64; ++k) {
      const double angle = rng.uniform(-3.14159265358979323846, 3.14159265358979323846);
      const double r = rng.uniform(params_.goal_distance[0], params_.goal_distance[1]);
      layout.goal = {layout.object_start[0] + r * std::cos(angle),
                     layout.object_start[1] + r * std::sin(angle), 0.0};
      if (layout.goal[0] >= params_.goal_x_range[0] && layout.goal[0] <= params_.goal_x_range[1] &&
          layout.goal[1] >= params_.goal_y_range[0] && layout.goal[1] <= params_.goal_y_range[1]) {
        return;
      }
    }
    if (attempt == 100) {
      throw RuntimeError(
          "push_ball_reset drew no goal inside goal_x_range x goal_y_range at "
          "goal_distance from the ball in 100 tries; widen the goal patch");
    }
  }
}

void PushBallReset::reset(SystemContext& context, const View& data, bool first) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const task::BallIndex index = task::index_ball(m);
  task::reset_finished(context, data, first, params_.arm_jitter,
                       [&](RandomStream& rng, mjData* d, TaskLayout& layout) {
                         layout.goal_radius = index.goal_radius;
                         draw_layout(rng, index, layout);
                         task::place(m, d, index.ball, layout.object_start, 0.0);
                         d->mocap_pos[3 * index.goal_mocap + 0] = layout.goal[0];
                         d->mocap_pos[3 * index.goal_mocap + 1] = layout.goal[1];
                       });
}

}  // namespace ohprl
