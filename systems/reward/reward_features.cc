#include "systems/reward/reward_features.h"

namespace ohprl {

RewardFeatureSystem::RewardFeatureSystem(Params params)
    : params_(std::move(params)),
      provider_(make_feature_provider(params_.source, params_.features, params_.proprioception,
                                      {params_.encoder, params_.map_grid, params_.labels})) {}

// what the provider reads depends on its features
void RewardFeatureSystem::declare_extra(Declaration& d) const {
  provider_->declare(d);
}

void RewardFeatureSystem::prepare(SystemContext& context) const {
  provider_->prepare(context);
  RewardFeatureLayout& layout = context.emplace<RewardFeatureLayout>();
  layout.provider = provider_->source();
  for (RewardFeatureLayout::Feature f : provider_->features()) {
    f.offset = layout.size;
    layout.size += f.size;
    layout.features.push_back(f);
  }
  for (RewardFeatures& r : context.write<RewardFeatures>()) r.values.assign(layout.size, 0.0);
}

void RewardFeatureSystem::run(SystemContext& context, const View& data) const {
  const auto features = data.get<RewardFeatures>();
  context.for_each_entity(
      [&](Entity e) { provider_->extract(context, e, features[e].values.data()); });
}

}  // namespace ohprl
