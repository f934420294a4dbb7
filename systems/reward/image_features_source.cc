#include "systems/reward/image_features_source.h"

#include <algorithm>
#include <stdexcept>

#include "components/camera.h"

namespace ohprl {

ImageFeaturesSource::ImageFeaturesSource(std::vector<std::string> cameras)
    : cameras_(std::move(cameras)) {}

std::vector<RewardFeatureLayout::Feature> ImageFeaturesSource::features() const {
  return features_;
}

void ImageFeaturesSource::declare(Declaration& d) const {
  d.read<ImageFeatureLayout>().read<ImageFeatures>();
}

void ImageFeaturesSource::prepare(SystemContext& context) const {
  const ImageFeatureLayout& layout = context.read<ImageFeatureLayout>();
  features_.clear();
  std::size_t offset = 0;
  for (const ImageFeatureLayout::Camera& c : layout.cameras) {
    const bool chosen =
        cameras_.empty() || std::find(cameras_.begin(), cameras_.end(), c.name) != cameras_.end();
    // offset: where the camera's features sit in ImageFeatures (the caller lays out its own)
    if (chosen) features_.push_back({layout.feature_name(c), offset, c.size});
    offset += c.size;
  }
  for (const std::string& name : cameras_) {
    if (std::none_of(layout.cameras.begin(), layout.cameras.end(),
                     [&](const ImageFeatureLayout::Camera& c) { return c.name == name; })) {
      throw std::invalid_argument("reward_features: the image_encoder encodes no camera '" + name +
                                  "'");
    }
  }
}

void ImageFeaturesSource::extract(const SystemContext& context, Entity entity, double* out) const {
  const std::vector<double>& values = context.read<ImageFeatures>()[entity].values;
  for (const RewardFeatureLayout::Feature& f : features_) {
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(f.offset),
              values.begin() + static_cast<std::ptrdiff_t>(f.offset + f.size), out);
    out += f.size;
  }
}

}  // namespace ohprl
