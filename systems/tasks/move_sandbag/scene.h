// Where Move Sand Bag's objects are in its scene (assets/tasks/move_sandbag.xml).
#pragma once

#include <array>

#include <mujoco/mujoco.h>

#include "systems/tasks/task_common.h"

namespace ohprl::task {

struct SandbagIndex {
  FreeBody bag;  // the composite's root body (its shell bodies hang below it)
  int bin_mocap = -1;
  int bin_body = -1;
  std::array<double, 2> bin_inner_half{};  // half the inner footprint, m
  double bin_wall_top = 0.0;               // m above the table
  int left_pad = -1;
  int right_pad = -1;
  int table_geom = -1;
  int arm_root = -1;
};

/// Throws std::invalid_argument naming what the scene lacks.
[[nodiscard]] SandbagIndex index_sandbag(const mjModel* model);

/// Whether both finger pads touch the bag.
[[nodiscard]] bool bag_grasped(const mjModel* model, const mjData* data, const SandbagIndex& bag);
/// Whether any part of the arm touches the bag.
[[nodiscard]] bool arm_touches_bag(const mjModel* model, const mjData* data,
                                   const SandbagIndex& bag);
/// Whether the bag's centre is over the bin's inner footprint (with `margin` to spare).
[[nodiscard]] bool over_bin(const mjData* data, const SandbagIndex& bag, double margin);

}  // namespace ohprl::task
