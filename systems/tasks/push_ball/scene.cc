#include "systems/tasks/push_ball/scene.h"

#include <stdexcept>

namespace ohprl::task {

BallIndex index_ball(const mjModel* model) {
  BallIndex out;
  out.ball = find_free_body(model, "ball");
  const int goal = find_id(model, mjOBJ_BODY, "goal");
  out.goal_mocap = model->body_mocapid[goal];
  if (out.goal_mocap < 0) throw std::invalid_argument("body 'goal' must be a mocap body");
  out.table_geom = find_id(model, mjOBJ_GEOM, "table");
  out.arm_root = find_id(model, mjOBJ_BODY, "link0");
  out.radius = model->geom_size[3 * find_id(model, mjOBJ_GEOM, "ball")];
  out.goal_radius = model->geom_size[3 * find_id(model, mjOBJ_GEOM, "goal")];
  const mjtNum* centre = model->geom_pos + 3 * out.table_geom;
  const mjtNum* half = model->geom_size + 3 * out.table_geom;
  for (int k = 0; k < 2; ++k) {
    out.table_low[k] = centre[k] - half[k];
    out.table_high[k] = centre[k] + half[k];
  }
  return out;
}

}  // namespace ohprl::task
