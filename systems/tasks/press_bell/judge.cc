#include "systems/tasks/press_bell/judge.h"

#include <cmath>

#include "systems/tasks/press_bell/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

void PressBellJudge::run(SystemContext& context, const View& data) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const task::BellIndex bell = task::index_bell(m);
  const double min_uprightness = std::cos(params_.max_tilt_deg * 3.14159265358979323846 / 180.0);
  task::judge_each(
      context, data, params_.time_limit_s,
      [&](Entity, const mjData* d, const TaskLayout& layout, double table_force) {
        const mjtNum* at = d->xpos + 3 * bell.bell.body;
        const auto& start = layout.object_start;
        task::Verdict v;
        if (task::bell_uprightness(d, bell) < min_uprightness) {
          v.failure = TaskEvent::tipped;
        } else if (std::hypot(at[0] - start[0], at[1] - start[1]) > params_.max_displacement) {
          v.failure = TaskEvent::knocked_aside;
        } else if (table_force > params_.max_table_force) {
          v.failure = TaskEvent::table_force;
        }
        v.success = task::button_travel(d, bell) > params_.success_travel;
        return v;
      });
}

}  // namespace ohprl
