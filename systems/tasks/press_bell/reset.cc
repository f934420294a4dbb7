#include "systems/tasks/press_bell/reset.h"

#include <stdexcept>

#include "systems/tasks/press_bell/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

PressBellReset::PressBellReset(Params params) : params_(std::move(params)) {
  if (params_.x_range[0] > params_.x_range[1] || params_.y_range[0] > params_.y_range[1]) {
    throw std::invalid_argument("x_range and y_range are [low, high]");
  }
}

void PressBellReset::prepare(SystemContext& context) const {
  reset(context, View(context), true);
}

void PressBellReset::run(SystemContext& context, const View& data) const {
  reset(context, data, false);
}

void PressBellReset::reset(SystemContext& context, const View& data, bool first) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const task::BellIndex index = task::index_bell(m);
  task::reset_finished(context, data, first, params_.arm_jitter,
                       [&](RandomStream& rng, mjData* d, TaskLayout& layout) {
                         layout.object_start = {rng.uniform(params_.x_range[0], params_.x_range[1]),
                                                rng.uniform(params_.y_range[0], params_.y_range[1]),
                                                0.0};
                         task::place(m, d, index.bell, layout.object_start, 0.0);
                       });
}

}  // namespace ohprl
