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

namespace {

// the readings a feature set needs, from the sensors' components
void declare_needs(Declaration& d, unsigned needs) {
  if (needs & kNeedsTcp) d.read<TcpState>();
  if (needs & kNeedsJoints) d.read<JointState>();
  if (needs & kNeedsGripper) d.read<GripperState>();
  if (needs & kNeedsWrench) d.read<FlangeWrench>();
  if (needs & kNeedsObjects) d.read<ObjectStates>();
  if (needs & kNeedsLayout) d.read<TaskLayout>();
}

template <class T>
const T* reading(const SystemContext& c, unsigned needs, unsigned bit, Entity e) {
  return (needs & bit) != 0 ? &c.read<T>()[e] : nullptr;
}

}  // namespace

ObservationBuilder::ObservationBuilder(Params params)
    : params_(std::move(params)),
      features_(find_observation_features(params_.features)),
      needs_(sensor_needs(features_)) {
  if (!params_.scales.empty() && params_.scales.size() != params_.features.size()) {
    throw std::invalid_argument("scales has " + std::to_string(params_.scales.size()) +
                                " numbers for " + std::to_string(params_.features.size()) +
                                " features: give one per feature, or none");
  }
}

std::vector<std::string> ObservationBuilder::feature_names() {
  return observation_feature_names();
}

void ObservationBuilder::declare(Declaration& d) const {
  d.in_phase(Phase::sense).write<Observation>().create<ObservationLayout>();
  declare_needs(d, needs_);
}

void ObservationBuilder::prepare(SystemContext& context) const {
  ObservationLayout& layout = context.emplace<ObservationLayout>();
  for (std::size_t i = 0; i < features_.size(); ++i) {
    const ObservationFeature* f = features_[i];
    const double scale = params_.scales.empty() ? 1.0 : params_.scales[i];
    layout.features.push_back({f->name, layout.size, f->size, scale});
    layout.size += f->size;
  }
  for (Observation& o : context.write<Observation>()) o.values.assign(layout.size, 0.0);
}

void ObservationBuilder::run(SystemContext& context) const {
  const auto observations = context.write<Observation>();
  context.for_each_entity([&](Entity e) {
    const SensorReadings readings{reading<TcpState>(context, needs_, kNeedsTcp, e),
                                  reading<JointState>(context, needs_, kNeedsJoints, e),
                                  reading<GripperState>(context, needs_, kNeedsGripper, e),
                                  reading<FlangeWrench>(context, needs_, kNeedsWrench, e),
                                  reading<ObjectStates>(context, needs_, kNeedsObjects, e),
                                  reading<TaskLayout>(context, needs_, kNeedsLayout, e)};
    double* out = observations[e].values.data();
    for (std::size_t i = 0; i < features_.size(); ++i) {
      const ObservationFeature* f = features_[i];
      f->extract(readings, f->object, out);
      if (!params_.scales.empty() && params_.scales[i] != 1.0) {
        for (std::size_t k = 0; k < f->size; ++k) out[k] *= params_.scales[i];
      }
      out += f->size;
    }
  });
}

}  // namespace ohprl
