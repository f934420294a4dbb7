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

void sense_bodies(const mjModel* model, const std::vector<int>& ids, const mjData& d,
                  ObjectStates& out) {
  out.count = static_cast<int>(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    BodyState& b = out.bodies[i];
    const int id = ids[i];
    for (int k = 0; k < 3; ++k) b.position[k] = d.xpos[3 * id + k];
    for (int k = 0; k < 4; ++k) b.orientation[k] = d.xquat[4 * id + k];
    mjtNum twist[6];  // rotation first, then translation
    mj_objectVelocity(model, &d, mjOBJ_BODY, id, twist, 0);
    for (int k = 0; k < 3; ++k) {
      b.angular_velocity[k] = twist[k];
      b.linear_velocity[k] = twist[3 + k];
    }
  }
}

void BodyStateSensor::prepare(SystemContext& context) const {
  const mjModel* m = context.read<MujocoScene>().model.get();
  ObservedBodies& bodies = context.emplace<ObservedBodies>();
  for (const std::string& name : params_.bodies) {
    const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (id < 0) throw std::invalid_argument("the scene has no body named '" + name + "'");
    bodies.ids.push_back(id);
  }
}

void BodyStateSensor::run(SystemContext& context, const View& data) const {
  const mjModel* m = data.get<MujocoScene>().model.get();
  const std::vector<int>& ids = data.get<ObservedBodies>().ids;
  const auto states = data.get<SimState>();
  const auto outputs = data.get<ObjectStates>();
  context.for_each_entity([&](Entity e) { sense_bodies(m, ids, *states[e].data, outputs[e]); });
}

}  // namespace ohprl
