#include "systems/tasks/push_ball/judge.h"

#include <cmath>

#include "systems/tasks/push_ball/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

void PushBallJudge::run(SystemContext& context, const View& data) const {
  const task::BallIndex ball = task::index_ball(data.get<MujocoScene>().model.get());
  task::judge_each(
      context, data, params_.time_limit_s,
      [&](Entity, const mjData* d, const TaskLayout& layout, double table_force) {
        const mjtNum* at = d->xpos + 3 * ball.ball.body;
        const bool on_table = at[0] > ball.table_low[0] && at[0] < ball.table_high[0] &&
                              at[1] > ball.table_low[1] && at[1] < ball.table_high[1] &&
                              at[2] > 0.5 * ball.radius;
        task::Verdict v;
        if (!on_table) {
          v.failure = TaskEvent::left_table;
        } else if (table_force > params_.max_table_force) {
          v.failure = TaskEvent::table_force;
        }
        v.success = std::hypot(at[0] - layout.goal[0], at[1] - layout.goal[1]) < layout.goal_radius;
        return v;
      });
}

}  // namespace ohprl
