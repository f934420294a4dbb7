#include "systems/reward/feature_provider.h"

#include <stdexcept>

#include "engine/pipeline/params.h"
#include "systems/reward/image_features_source.h"
#include "systems/reward/sensor_features.h"

namespace ohprl {

std::unique_ptr<FeatureProvider> make_feature_provider(const std::string& source,
                                                       const std::vector<std::string>& features) {
  if (source == "sensors") return std::make_unique<SensorFeatures>(features);
  if (source == "images") return std::make_unique<ImageFeaturesSource>(features);
  throw std::invalid_argument(
      unknown_name_message("feature source", source, feature_provider_sources()));
}

std::vector<std::string> feature_provider_sources() {
  return {"sensors", "images"};
}

}  // namespace ohprl
