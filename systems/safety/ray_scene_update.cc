#include "systems/safety/ray_scene_update.h"

#include <stdexcept>

#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/system_context.h"
#include "systems/safety/mujoco_ray_scene.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl {

void RaySceneUpdate::prepare(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  std::vector<bool> handled(static_cast<std::size_t>(m->nbody), false);
  for (const std::string& name : params_.handled_bodies) {
    const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (id < 0)
      throw std::invalid_argument("handled_bodies: the scene has no body named '" + name + "'");
    handled[static_cast<std::size_t>(id)] = true;
  }
  // children of a handled body are handled (bodies are numbered parents first)
  for (int b = 1; b < m->nbody; ++b) {
    if (handled[static_cast<std::size_t>(m->body_parentid[b])])
      handled[static_cast<std::size_t>(b)] = true;
  }
  const auto mask = [&](int body) {
    if (is_arm_body(m, body, scene.robot.arm_root)) return ray_mask::kRobot;
    return handled[static_cast<std::size_t>(body)] ? ray_mask::kHandled : ray_mask::kMapped;
  };
  RayScenes& scenes = context.emplace<RayScenes>();
  const auto states = context.read<SimState>();
  for (Entity e = 0; e < context.entities(); ++e) {
    scenes.entities.push_back(
        safety::build_ray_scene(m, states[e].data.get(), mask, params_.segments));
  }
}

void RaySceneUpdate::run(SystemContext& context, const View& data) const {
  RayScenes& scenes = data.get<RayScenes>();
  const auto states = data.get<SimState>();
  context.for_each_entity(
      [&](Entity e) { safety::update_ray_scene(scenes.entities[e], states[e].data.get()); });
}

}  // namespace ohprl
