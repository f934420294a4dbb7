#include "systems/reward/feature_provider.h"

#include <stdexcept>

#include "engine/pipeline/params.h"
#include "systems/reward/combined_features.h"
#include "systems/reward/image_features_source.h"
#include "systems/reward/sensor_features.h"
#include "systems/sensors/observation_features.h"

namespace ohprl {

namespace {

// the robot's own sensors only: an image classifier must not read the simulator's object state
std::unique_ptr<FeatureProvider> proprioception_of(const std::vector<std::string>& names) {
  for (const ObservationFeature* f : find_observation_features(names)) {
    if ((f->needs & kPrivilegedNeeds) != 0 || f->size == 0) {
      throw std::invalid_argument("reward_features: proprioception '" + f->name +
                                  "' is not the robot's own sensor (object and goal state and "
                                  "image features cannot be proprioception)");
    }
  }
  return std::make_unique<SensorFeatures>(names);
}

}  // namespace

std::unique_ptr<FeatureProvider> make_feature_provider(
    const std::string& source, const std::vector<std::string>& features,
    const std::vector<std::string>& proprioception, const OwnImageEncoding& own) {
  if (source == "sensors") {
    if (!own.encoder.empty() || own.map_grid != 0 || own.labels) {
      throw std::invalid_argument(
          "reward_features: encoder, map_grid and labels go with source: images (source sensors "
          "reads the observation's features)");
    }
    if (!proprioception.empty()) {
      throw std::invalid_argument(
          "reward_features: proprioception goes with source: images (source sensors lists "
          "every feature in `features`)");
    }
    return std::make_unique<SensorFeatures>(features);
  }
  if (source == "images") {
    if (proprioception.empty()) return std::make_unique<ImageFeaturesSource>(features, own);
    std::vector<std::unique_ptr<FeatureProvider>> parts;
    parts.push_back(std::make_unique<ImageFeaturesSource>(features, own));
    parts.push_back(proprioception_of(proprioception));
    return std::make_unique<CombinedFeatures>(std::move(parts));
  }
  throw std::invalid_argument(
      unknown_name_message("feature source", source, feature_provider_sources()));
}

std::vector<std::string> feature_provider_sources() {
  return {"sensors", "images"};
}

}  // namespace ohprl
