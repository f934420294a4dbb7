// Where Press Bell's objects are in its scene (assets/tasks/press_bell.xml).
#pragma once

#include <mujoco/mujoco.h>

#include "systems/tasks/task_common.h"

namespace ohprl::task {

struct BellIndex {
  FreeBody bell;
  int button_body = -1;
  int button_qpos = -1;
  int table_geom = -1;
  int arm_root = -1;
  double button_half_height = 0.0;  // the button geom's half height, m
};

/// Throws std::invalid_argument naming what the scene lacks.
[[nodiscard]] BellIndex index_bell(const mjModel* model);

/// How far the button is pressed in, m (0 at rest, up to its travel).
[[nodiscard]] inline double button_travel(const mjData* data, const BellIndex& bell) {
  return -data->qpos[bell.button_qpos];
}

/// cos of the bell's tilt: 1 upright, 0 on its side.
[[nodiscard]] inline double bell_uprightness(const mjData* data, const BellIndex& bell) {
  return data->xmat[9 * bell.bell.body + 8];
}

}  // namespace ohprl::task
