#include "systems/sensors/observation_builder.h"

#include <algorithm>
#include <stdexcept>

#include "components/arm.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/system_context.h"
#include "engine/pipeline/params.h"
#include "systems/sensors/observation_features.h"

namespace ohprl {

ObservationBuilder::ObservationBuilder(Params params)
    : params_(std::move(params)),
      features_(find_observation_features(params_.features)),
      needs_(sensor_needs(features_)) {
  if (!params_.scales.empty() && params_.scales.size() != params_.features.size()) {
    throw std::invalid_argument("scales has " + std::to_string(params_.scales.size()) +
                                " numbers for " + std::to_string(params_.features.size()) +
                                " features: give one per feature, or none");
  }
  if ((needs_ & kNeedsImages) != 0 && (needs_ & kPrivilegedNeeds) != 0) {
    for (const ObservationFeature* f : features_) {
      if ((f->needs & kPrivilegedNeeds) == 0) continue;
      throw std::invalid_argument(
          "a vision observation (image_features) cannot hold the simulator's object state or "
          "goal: '" +
          f->name +
          "' is not something a camera and the arm's sensors give; take "
          "it out of features");
    }
  }
}

std::vector<std::string> ObservationBuilder::feature_names() {
  return observation_feature_names();
}

// the sensor readings its features need
void ObservationBuilder::declare_extra(Declaration& d) const {
  declare_sensor_readings(d, needs_);
  if (needs_ & kNeedsImages) d.read<ImageFeatureLayout>();  // image_features' size and names
}

void ObservationBuilder::prepare(SystemContext& context) const {
  ObservationLayout& layout = context.emplace<ObservationLayout>();
  for (std::size_t i = 0; i < features_.size(); ++i) {
    const ObservationFeature* f = features_[i];
    const double scale = params_.scales.empty() ? 1.0 : params_.scales[i];
    if (f->size == 0) {  // image_features: one entry per camera, named with the encoder
      const ImageFeatureLayout& images = context.read<ImageFeatureLayout>();
      for (const ImageFeatureLayout::Camera& c : images.cameras) {
        layout.features.push_back({images.feature_name(c), layout.size, c.size, scale});
        layout.size += c.size;
      }
      continue;
    }
    layout.features.push_back({f->name, layout.size, f->size, scale});
    layout.size += f->size;
  }
  for (Observation& o : context.write<Observation>()) {
    o.values.assign(layout.size, 0.0);
    o.previous.assign(layout.size, 0.0);
  }
}

void ObservationBuilder::run(SystemContext& context, const View& data) const {
  const auto observations = data.get<Observation>();
  context.for_each_entity([&](Entity e) {
    const SensorReadings readings = sensor_readings(context, needs_, e);
    Observation& o = observations[e];
    // after a step, the observation it was decided on becomes `previous` (s) before the new one
    // is written (same sizes: no allocation); after a reset only the new one changes
    if (!context.after_reset()) std::copy(o.values.begin(), o.values.end(), o.previous.begin());
    double* out = o.values.data();
    for (std::size_t i = 0; i < features_.size(); ++i) {
      const ObservationFeature* f = features_[i];
      f->extract(readings, f->object, out);
      const std::size_t size = f->size > 0 ? f->size : readings.images->values.size();
      if (!params_.scales.empty() && params_.scales[i] != 1.0) {
        for (std::size_t k = 0; k < size; ++k) out[k] *= params_.scales[i];
      }
      out += size;
    }
  });
}

}  // namespace ohprl
