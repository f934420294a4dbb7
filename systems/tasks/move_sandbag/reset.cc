#include "systems/tasks/move_sandbag/reset.h"

#include <stdexcept>

#include "systems/tasks/move_sandbag/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

// the bag's centre when it rests on the table
constexpr double kBagRestHeight = 0.034;

MoveSandbagReset::MoveSandbagReset(Params params) : params_(std::move(params)) {
  for (const auto* range : {&params_.bag_x_range, &params_.bag_y_range, &params_.bag_yaw_range,
                            &params_.bin_x_range, &params_.bin_y_range}) {
    if ((*range)[0] > (*range)[1]) throw std::invalid_argument("ranges are [low, high]");
  }
}

void MoveSandbagReset::prepare(SystemContext& context) const {
  reset(context, View(context), true);
}

void MoveSandbagReset::run(SystemContext& context, const View& data) const {
  reset(context, data, false);
}

void MoveSandbagReset::reset(SystemContext& context, const View& data, bool first) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const task::SandbagIndex index = task::index_sandbag(m);
  task::reset_finished(
      context, data, first, params_.arm_jitter,
      [&](RandomStream& rng, mjData* d, TaskLayout& layout) {
        layout.object_start = {rng.uniform(params_.bag_x_range[0], params_.bag_x_range[1]),
                               rng.uniform(params_.bag_y_range[0], params_.bag_y_range[1]),
                               kBagRestHeight};
        layout.object_yaw = rng.uniform(params_.bag_yaw_range[0], params_.bag_yaw_range[1]);
        layout.goal = {rng.uniform(params_.bin_x_range[0], params_.bin_x_range[1]),
                       rng.uniform(params_.bin_y_range[0], params_.bin_y_range[1]), 0.0};
        // resetting the data also returned the bag's shell joints to rest
        task::place(m, d, index.bag, layout.object_start, layout.object_yaw);
        d->mocap_pos[3 * index.bin_mocap + 0] = layout.goal[0];
        d->mocap_pos[3 * index.bin_mocap + 1] = layout.goal[1];
      });
}

}  // namespace ohprl
