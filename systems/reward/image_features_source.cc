#include "systems/reward/image_features_source.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "components/camera.h"

namespace ohprl {

ImageFeaturesSource::ImageFeaturesSource(std::vector<std::string> cameras, OwnImageEncoding own)
    : cameras_(std::move(cameras)), own_(std::move(own)) {
  if (own_.encoder.empty() && (own_.map_grid != 0 || own_.labels)) {
    throw std::invalid_argument(
        "reward_features: map_grid and labels go with an encoder of its own");
  }
}

std::vector<RewardFeatureLayout::Feature> ImageFeaturesSource::features() const {
  return features_;
}

void ImageFeaturesSource::declare(Declaration& d) const {
  if (own_.encoder.empty()) {
    d.read<ImageFeatureLayout>().read<ImageFeatures>();
  } else {
    d.read<CameraLayout>().read<CameraImages>();
  }
}

void ImageFeaturesSource::prepare(SystemContext& context) const {
  if (!own_.encoder.empty()) {
    prepare_own(context);
    return;
  }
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

void ImageFeaturesSource::prepare_own(SystemContext& context) const {
  const CameraLayout& cameras = context.read<CameraLayout>();
  if (cameras.order != "rgb") {
    throw std::invalid_argument(
        "reward_features: the encoders take RGB images; the rgb_camera's "
        "order is '" +
        cameras.order + "'");
  }
  if (std::filesystem::path(own_.encoder).extension() == ".onnx" &&
      (own_.map_grid != 0 || own_.labels)) {
    throw std::invalid_argument(
        "reward_features: map_grid and labels are for ohprl's own "
        "encoder, not the ONNX '" +
        own_.encoder + "'");
  }
  OwnEncoderOptions options;
  options.map_grid = own_.map_grid;
  options.labels = own_.labels;
  encoder_ = open_frozen_encoder(own_.encoder, OnnxEncoderOptions{}, options);
  ImageFeatureLayout names;  // the image_encoder's naming: the encoder's id in every name
  names.encoder = encoder_->id();
  features_.clear();
  views_.clear();
  std::vector<std::string> chosen = cameras_;
  if (chosen.empty()) {
    for (const CameraLayout::View& v : cameras.views) chosen.push_back(v.camera);
  }
  for (const std::string& name : chosen) {
    const auto it = std::find_if(cameras.views.begin(), cameras.views.end(),
                                 [&](const CameraLayout::View& v) { return v.camera == name; });
    if (it == cameras.views.end()) {
      throw std::invalid_argument("reward_features: the rgb_camera renders no camera '" + name +
                                  "'");
    }
    if ((encoder_->width() > 0 && encoder_->width() != it->width) ||
        (encoder_->height() > 0 && encoder_->height() != it->height)) {
      throw std::invalid_argument("reward_features: the encoder '" + own_.encoder + "' takes " +
                                  std::to_string(encoder_->width()) + "x" +
                                  std::to_string(encoder_->height()) + " images; camera " + name +
                                  "'s are " + std::to_string(it->width) + "x" +
                                  std::to_string(it->height));
    }
    const std::size_t size = encoder_->outputs(it->width, it->height);
    features_.push_back({names.feature_name({name, size, 0}), 0, size});
    views_.push_back(static_cast<std::size_t>(it - cameras.views.begin()));
  }
}

void ImageFeaturesSource::extract(const SystemContext& context, Entity entity, double* out) const {
  if (encoder_ != nullptr) {
    const std::vector<CameraImage>& views = context.read<CameraImages>()[entity].views;
    const std::lock_guard<std::mutex> lock(encoding_);
    for (std::size_t i = 0; i < views_.size(); ++i) {
      const CameraImage& image = views[views_[i]];
      one_image_.assign(1, image.pixels.data());
      encoder_->encode(one_image_, image.width, image.height, out);
      out += features_[i].size;
    }
    return;
  }
  const std::vector<double>& values = context.read<ImageFeatures>()[entity].values;
  for (const RewardFeatureLayout::Feature& f : features_) {
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(f.offset),
              values.begin() + static_cast<std::ptrdiff_t>(f.offset + f.size), out);
    out += f.size;
  }
}

}  // namespace ohprl
