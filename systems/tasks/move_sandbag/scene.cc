#include "systems/tasks/move_sandbag/scene.h"

#include <cmath>
#include <stdexcept>

namespace ohprl::task {
namespace {

bool is_bag_geom(const mjModel* m, int geom, const SandbagIndex& bag) {
  return m->body_rootid[m->geom_bodyid[geom]] == bag.bag.body;
}

}  // namespace

SandbagIndex index_sandbag(const mjModel* model) {
  SandbagIndex out;
  out.bag = find_free_body(model, "sandbag");
  out.bin_body = find_id(model, mjOBJ_BODY, "bin");
  out.bin_mocap = model->body_mocapid[out.bin_body];
  if (out.bin_mocap < 0) throw std::invalid_argument("body 'bin' must be a mocap body");
  const int wall_x = find_id(model, mjOBJ_GEOM, "bin_wall_xp");
  const int wall_y = find_id(model, mjOBJ_GEOM, "bin_wall_yp");
  out.bin_inner_half = {model->geom_pos[3 * wall_x] - model->geom_size[3 * wall_x],
                        model->geom_pos[3 * wall_y + 1] - model->geom_size[3 * wall_y + 1]};
  out.bin_wall_top = model->geom_pos[3 * wall_x + 2] + model->geom_size[3 * wall_x + 2];
  out.left_pad = find_id(model, mjOBJ_GEOM, "left_pad");
  out.right_pad = find_id(model, mjOBJ_GEOM, "right_pad");
  out.table_geom = find_id(model, mjOBJ_GEOM, "table");
  out.arm_root = find_id(model, mjOBJ_BODY, "link0");
  return out;
}

bool bag_grasped(const mjModel* m, const mjData* d, const SandbagIndex& bag) {
  bool left = false, right = false;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (const auto& [pad, other] : {std::pair{c.geom1, c.geom2}, std::pair{c.geom2, c.geom1}}) {
      if (!is_bag_geom(m, other, bag)) continue;
      left = left || pad == bag.left_pad;
      right = right || pad == bag.right_pad;
    }
  }
  return left && right;
}

bool arm_touches_bag(const mjModel* m, const mjData* d, const SandbagIndex& bag) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((is_bag_geom(m, c.geom1, bag) && is_arm_body(m, m->geom_bodyid[c.geom2], bag.arm_root)) ||
        (is_bag_geom(m, c.geom2, bag) && is_arm_body(m, m->geom_bodyid[c.geom1], bag.arm_root))) {
      return true;
    }
  }
  return false;
}

bool over_bin(const mjData* d, const SandbagIndex& bag, double margin) {
  const mjtNum* at = d->xpos + 3 * bag.bag.body;
  const mjtNum* bin = d->mocap_pos + 3 * bag.bin_mocap;
  return std::abs(at[0] - bin[0]) < bag.bin_inner_half[0] - margin &&
         std::abs(at[1] - bin[1]) < bag.bin_inner_half[1] - margin;
}

}  // namespace ohprl::task
