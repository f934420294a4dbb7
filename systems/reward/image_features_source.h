// The "images" feature provider: the image_encoder system's features of the named cameras (all
// of them when none is named), for an image reward classifier as the paper's. Their sizes and
// names (with the encoder's id) are known once the encoder's layout exists, in prepare().
#pragma once

#include "systems/reward/feature_provider.h"

namespace ohprl {

class ImageFeaturesSource final : public FeatureProvider {
 public:
  explicit ImageFeaturesSource(std::vector<std::string> cameras);
  [[nodiscard]] std::string source() const override { return "images"; }
  [[nodiscard]] std::vector<RewardFeatureLayout::Feature> features() const override;
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void extract(const SystemContext& context, Entity entity, double* out) const override;

 private:
  std::vector<std::string> cameras_;
  // filled by prepare() from the encoder's layout: each chosen camera's name, offset, size
  mutable std::vector<RewardFeatureLayout::Feature> features_;
};

}  // namespace ohprl
