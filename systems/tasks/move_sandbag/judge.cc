#include "systems/tasks/move_sandbag/judge.h"

#include <cmath>

#include "systems/tasks/move_sandbag/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

void MoveSandbagJudge::run(SystemContext& context, const View& data) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  const auto progress = data.get<TaskProgress>();
  task::judge_each(context, data, params_.time_limit_s,
                   [&](Entity e, const mjData* d, const TaskLayout&, double table_force) {
                     const double height = d->xpos[3 * bag.bag.body + 2];
                     if (height > params_.lift_height) progress[e].lifted = true;
                     const mjtNum* v = d->qvel + bag.bag.dof;  // free joint: linear first
                     const bool resting =
                         height < params_.rest_height &&
                         std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < params_.rest_speed;
                     const bool touched = task::arm_touches_bag(m, d, bag);
                     const bool in_bin = task::over_bin(d, bag, 0.005);
                     task::Verdict verdict;
                     if (progress[e].lifted && resting && !touched && !in_bin) {
                       verdict.failure = TaskEvent::dropped;
                     } else if (table_force > params_.max_table_force) {
                       verdict.failure = TaskEvent::table_force;
                     }
                     verdict.success = in_bin && resting && !touched;
                     return verdict;
                   });
}

}  // namespace ohprl
