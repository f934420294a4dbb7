#include "systems/reward/sensor_features.h"

#include <algorithm>
#include <stdexcept>

#include "components/sim.h"
#include "components/task.h"
#include "systems/sensors/arm_sensors.h"
#include "systems/sensors/body_state_sensor.h"

namespace ohprl {

SensorFeatures::SensorFeatures(const std::vector<std::string>& names)
    : features_(find_observation_features(names)), needs_(sensor_needs(features_)) {
  for (const ObservationFeature* f : features_) max_object_ = std::max(max_object_, f->object);
}

std::vector<RewardFeatureLayout::Feature> SensorFeatures::features() const {
  std::vector<RewardFeatureLayout::Feature> out;
  for (const ObservationFeature* f : features_) out.push_back({f->name, 0, f->size});
  return out;
}

void SensorFeatures::declare(Declaration& d) const {
  d.read<MujocoScene>().read<SimState>();
  if (needs_ & kNeedsObjects) d.read<ObservedBodies>();
  if (needs_ & kNeedsLayout) d.read<TaskLayout>();
}

void SensorFeatures::prepare(SystemContext& context) const {
  if (max_object_ < 0) return;
  const std::size_t listed = context.read<ObservedBodies>().ids.size();
  if (static_cast<std::size_t>(max_object_) >= listed) {
    throw std::invalid_argument("reward_features: feature object" + std::to_string(max_object_) +
                                "_* needs a body_state_sensor listing at least " +
                                std::to_string(max_object_ + 1) + " bodies; it lists " +
                                std::to_string(listed));
  }
}

void SensorFeatures::extract(const SystemContext& context, Entity entity, double* out) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjData& data = *context.read<SimState>()[entity].data;
  // read into locals what the features need, exactly as the sense phase would
  TcpState tcp;
  JointState joints;
  GripperState gripper;
  FlangeWrench wrench;
  ObjectStates objects;
  SensorReadings readings;
  if (needs_ & kNeedsTcp) {
    sense_tcp(scene, data, tcp);
    readings.tcp = &tcp;
  }
  if (needs_ & kNeedsJoints) {
    sense_joints(scene, data, joints);
    readings.joints = &joints;
  }
  if (needs_ & kNeedsGripper) {
    sense_gripper(scene, data, gripper);
    readings.gripper = &gripper;
  }
  if (needs_ & kNeedsWrench) {
    sense_wrench(scene, data, wrench);
    readings.wrench = &wrench;
  }
  if (needs_ & kNeedsObjects) {
    sense_bodies(scene.model.get(), context.read<ObservedBodies>().ids, data, objects);
    readings.objects = &objects;
  }
  if (needs_ & kNeedsLayout) readings.layout = &context.read<TaskLayout>()[entity];
  for (const ObservationFeature* f : features_) {
    f->extract(readings, f->object, out);
    out += f->size;
  }
}

}  // namespace ohprl
