// Putting a task scene's MujocoScene and per-entity mjData into a harness world, so a judge,
// reset or expert can be run alone on hand-set simulator states.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "components/sim.h"
#include "engine/testing/system_harness.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl::testing {

/// A before_prepare callback that loads `scene` (relative to the assets) and gives every entity
/// an mjData at home.
inline std::function<void(World&)> with_scene(const std::string& scene) {
  return [scene](World& world) {
    std::shared_ptr<mjModel> model = load_scene(resolve_asset(scene));
    MujocoScene& s = world.emplace_resource<MujocoScene>(model, scene, 50);
    world.add_component<SimState>();
    for (SimState& state : world.components<SimState>()) {
      state.data = make_data_at_home(s.model.get(), s.robot);
    }
  };
}

template <class S>
std::unique_ptr<SystemHarness> harness_on_scene(const std::string& scene,
                                                typename S::Params params = {},
                                                std::size_t entities = 1, std::uint64_t seed = 0) {
  return std::make_unique<SystemHarness>(std::make_shared<const S>(std::move(params)), entities,
                                         seed, "system_under_test", with_scene(scene));
}

}  // namespace ohprl::testing
