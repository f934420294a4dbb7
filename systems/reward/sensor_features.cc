#include "systems/reward/sensor_features.h"

#include <algorithm>
#include <stdexcept>

#include "components/sim.h"

namespace ohprl {

SensorFeatures::SensorFeatures(const std::vector<std::string>& names)
    : features_(find_observation_features(names)), needs_(sensor_needs(features_)) {
  for (const ObservationFeature* f : features_) {
    max_object_ = std::max(max_object_, f->object);
    if (f->size == 0) {
      throw std::invalid_argument("'" + f->name +
                                  "' is the images source's: source: images, features: the "
                                  "cameras");
    }
  }
}

std::vector<RewardFeatureLayout::Feature> SensorFeatures::features() const {
  std::vector<RewardFeatureLayout::Feature> out;
  for (const ObservationFeature* f : features_) out.push_back({f->name, 0, f->size});
  return out;
}

void SensorFeatures::declare(Declaration& d) const {
  declare_sensor_readings(d, needs_);
  if (needs_ & kNeedsObjects) d.read<ObservedBodies>();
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
  // the sensors' readings of the observe phase: the same numbers the observation holds
  const SensorReadings readings = sensor_readings(context, needs_, entity);
  for (const ObservationFeature* f : features_) {
    f->extract(readings, f->object, out);
    out += f->size;
  }
}

}  // namespace ohprl
