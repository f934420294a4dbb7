#include "systems/sensors/body_state_sensor.h"

#include <stdexcept>

#include "components/sim.h"
#include "engine/core/system_context.h"

namespace ohprl {

BodyStateSensor::BodyStateSensor(Params params) : params_(std::move(params)) {
  if (params_.bodies.empty() || params_.bodies.size() > ObjectStates::kMaxBodies) {
    throw std::invalid_argument("bodies lists 1 to " + std::to_string(ObjectStates::kMaxBodies) +
                                " body names");
  }
}

void BodyStateSensor::declare(Declaration& d) const {
  d.in_phase(Phase::sense).read<MujocoScene>().read<SimState>().write<ObjectStates>();
}

void BodyStateSensor::prepare(SystemContext& context) const {
  const mjModel* m = context.read<MujocoScene>().model.get();
  for (const std::string& name : params_.bodies) {
    if (mj_name2id(m, mjOBJ_BODY, name.c_str()) < 0) {
      throw std::invalid_argument("the scene has no body named '" + name + "'");
    }
  }
}

void BodyStateSensor::run(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* m = scene.model.get();
  int ids[ObjectStates::kMaxBodies];
  const int count = static_cast<int>(params_.bodies.size());
  for (int i = 0; i < count; ++i) ids[i] = mj_name2id(m, mjOBJ_BODY, params_.bodies[i].c_str());
  const auto states = context.read<SimState>();
  const auto outputs = context.write<ObjectStates>();
  context.for_each_entity([&](Entity e) {
    const mjData* d = states[e].data.get();
    ObjectStates& out = outputs[e];
    out.count = count;
    for (int i = 0; i < count; ++i) {
      BodyState& b = out.bodies[static_cast<std::size_t>(i)];
      for (int k = 0; k < 3; ++k) b.position[k] = d->xpos[3 * ids[i] + k];
      for (int k = 0; k < 4; ++k) b.orientation[k] = d->xquat[4 * ids[i] + k];
      mjtNum twist[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, ids[i], twist, 0);
      for (int k = 0; k < 3; ++k) {
        b.angular_velocity[k] = twist[k];
        b.linear_velocity[k] = twist[3 + k];
      }
    }
  });
}

}  // namespace ohprl
