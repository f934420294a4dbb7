#include "systems/tasks/press_bell/scene.h"

namespace ohprl::task {

BellIndex index_bell(const mjModel* model) {
  BellIndex out;
  out.bell = find_free_body(model, "bell");
  out.button_body = find_id(model, mjOBJ_BODY, "bell_button");
  out.button_qpos = model->jnt_qposadr[find_id(model, mjOBJ_JOINT, "bell_button")];
  out.table_geom = find_id(model, mjOBJ_GEOM, "table");
  out.arm_root = find_id(model, mjOBJ_BODY, "link0");
  out.button_half_height = model->geom_size[3 * find_id(model, mjOBJ_GEOM, "bell_button") + 1];
  return out;
}

}  // namespace ohprl::task
