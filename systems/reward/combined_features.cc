#include "systems/reward/combined_features.h"

namespace ohprl {

CombinedFeatures::CombinedFeatures(std::vector<std::unique_ptr<FeatureProvider>> parts)
    : parts_(std::move(parts)) {}

std::string CombinedFeatures::source() const {
  std::string out;
  for (const auto& p : parts_) out += (out.empty() ? "" : "+") + p->source();
  return out;
}

std::vector<RewardFeatureLayout::Feature> CombinedFeatures::features() const {
  std::vector<RewardFeatureLayout::Feature> out;
  for (const auto& p : parts_) {
    for (const RewardFeatureLayout::Feature& f : p->features()) out.push_back(f);
  }
  return out;
}

void CombinedFeatures::declare(Declaration& d) const {
  for (const auto& p : parts_) p->declare(d);
}

void CombinedFeatures::prepare(SystemContext& context) const {
  sizes_.clear();
  for (const auto& p : parts_) {
    p->prepare(context);
    std::size_t size = 0;
    for (const RewardFeatureLayout::Feature& f : p->features()) size += f.size;
    sizes_.push_back(size);
  }
}

void CombinedFeatures::extract(const SystemContext& context, Entity entity, double* out) const {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    parts_[i]->extract(context, entity, out);
    out += sizes_[i];
  }
}

}  // namespace ohprl
