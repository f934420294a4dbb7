// The "images" feature provider: the image_encoder system's features of the named cameras (all
// of them when none is named), for an image reward classifier as the paper's. Their sizes and
// names (with the encoder's id) are known once the encoder's layout exists, in prepare().
// Given an encoder file of its own, it encodes the named cameras' images itself instead: a
// classifier's encoder, trained for what decides success (a button's last millimetre), beside
// the policy's, which the observation keeps.
#pragma once

#include <memory>
#include <mutex>

#include "systems/reward/feature_provider.h"
#include "systems/vision/frozen_encoder.h"

namespace ohprl {

class ImageFeaturesSource final : public FeatureProvider {
 public:
  explicit ImageFeaturesSource(std::vector<std::string> cameras, OwnImageEncoding own = {});
  [[nodiscard]] std::string source() const override { return "images"; }
  [[nodiscard]] std::vector<RewardFeatureLayout::Feature> features() const override;
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void extract(const SystemContext& context, Entity entity, double* out) const override;

 private:
  void prepare_own(SystemContext& context) const;

  std::vector<std::string> cameras_;
  OwnImageEncoding own_;
  // filled by prepare() from the encoder's layout: each chosen camera's name, offset, size
  mutable std::vector<RewardFeatureLayout::Feature> features_;
  // with an encoder of its own: it, and each chosen camera's index in CameraImages
  mutable std::shared_ptr<FrozenEncoder> encoder_;
  mutable std::vector<std::size_t> views_;
  mutable std::vector<const std::uint8_t*> one_image_;  // encode()'s argument, kept
  mutable std::mutex encoding_;  // entities may be extracted on several workers
};

}  // namespace ohprl
