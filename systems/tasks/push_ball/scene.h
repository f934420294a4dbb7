// Where Push Ball's objects are in its scene (assets/tasks/push_ball.xml).
#pragma once

#include <mujoco/mujoco.h>

#include "systems/tasks/task_common.h"

namespace ohprl::task {

struct BallIndex {
  FreeBody ball;
  int goal_mocap = -1;  // index into mocap_pos
  int table_geom = -1;
  int arm_root = -1;
  double radius = 0.0;
  double goal_radius = 0.0;
  std::array<double, 2> table_low{};  // x, y of the table top's corners
  std::array<double, 2> table_high{};
};

/// Throws std::invalid_argument naming what the scene lacks.
[[nodiscard]] BallIndex index_ball(const mjModel* model);

}  // namespace ohprl::task
