#include "systems/vision/image_encoder.h"

#include <algorithm>
#include <stdexcept>

#include "engine/core/system_context.h"
#include "systems/vision/frozen_encoder.h"

namespace ohprl {

namespace {

std::array<float, 3> three(const std::vector<double>& given, const std::array<float, 3>& otherwise,
                           const char* name) {
  if (given.empty()) return otherwise;
  if (given.size() != 3) {
    throw std::invalid_argument(std::string(name) + ": three numbers (R, G, B), or none");
  }
  return {static_cast<float>(given[0]), static_cast<float>(given[1]), static_cast<float>(given[2])};
}

bool is_onnx(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".onnx") == 0;
}

}  // namespace

ImageEncoder::ImageEncoder(Params params) : params_(std::move(params)) {
  onnx_.mean = three(params_.mean, onnx_.mean, "mean");
  onnx_.deviation = three(params_.std, onnx_.deviation, "std");
  onnx_.pool = params_.pool;
  if (!is_onnx(params_.encoder) &&
      (!params_.mean.empty() || !params_.std.empty() || params_.pool != "mean")) {
    throw std::invalid_argument(
        "mean, std and pool are for ONNX encoders; ohprl's own encoder file records its own");
  }
  for (const double d : params_.std) {
    if (!(d > 0)) throw std::invalid_argument("std: positive deviations");
  }
}

void ImageEncoder::declare_extra(Declaration& d) const {
  d.read<CameraLayout>();
}

void ImageEncoder::prepare(SystemContext& context) const {
  std::shared_ptr<FrozenEncoder> encoder = open_frozen_encoder(params_.encoder, onnx_);
  const CameraLayout& cameras = context.read<CameraLayout>();
  if (cameras.order != "rgb") {
    throw std::invalid_argument("the encoders take RGB images; the rgb_camera's order is '" +
                                cameras.order + "'");
  }
  if (encoder->width() > 0 &&
      (encoder->width() != cameras.width || encoder->height() != cameras.height)) {
    throw std::invalid_argument(
        "encoder " + encoder->id() + " takes " + std::to_string(encoder->width()) + "x" +
        std::to_string(encoder->height()) + " images; the rgb_camera gives " +
        std::to_string(cameras.width) + "x" + std::to_string(cameras.height) +
        " (set its width and height)");
  }
  ImageFeatureLayout& layout = context.emplace<ImageFeatureLayout>();
  layout.encoder = encoder->id();
  const std::vector<std::string>& chosen =
      params_.cameras.empty() ? cameras.cameras : params_.cameras;
  const std::size_t per_image = encoder->outputs(cameras.width, cameras.height);
  for (const std::string& name : chosen) {
    const auto it = std::find(cameras.cameras.begin(), cameras.cameras.end(), name);
    if (it == cameras.cameras.end()) {
      throw std::invalid_argument("cameras: the rgb_camera renders no camera '" + name + "'");
    }
    if (std::any_of(layout.cameras.begin(), layout.cameras.end(),
                    [&](const ImageFeatureLayout::Camera& c) { return c.name == name; })) {
      throw std::invalid_argument("cameras: '" + name + "' is listed twice");
    }
    layout.cameras.push_back(
        {name, per_image, static_cast<std::size_t>(it - cameras.cameras.begin())});
    layout.size += per_image;
  }
  for (ImageFeatures& f : context.write<ImageFeatures>()) f.values.assign(layout.size, 0.0);
  context.emplace<ImageEncoderModel>().encoder = std::move(encoder);
}

void ImageEncoder::run(SystemContext& context, const View& data) const {
  const ImageFeatureLayout& layout = data.get<ImageFeatureLayout>();
  const auto images = data.get<CameraImages>();
  const auto features = data.get<ImageFeatures>();
  ImageEncoderModel& model = data.get<ImageEncoderModel>();
  FrozenEncoder& encoder = *model.encoder;
  std::vector<const std::uint8_t*>& pixels = model.images;
  pixels.resize(layout.cameras.size());
  // serially (one chunk): the encoder's scratch is shared
  context.for_each_entity(
      [&](Entity e) {
        const std::vector<CameraImage>& views = images[e].views;
        int width = 0, height = 0;
        for (std::size_t k = 0; k < layout.cameras.size(); ++k) {
          const CameraImage& view = views.at(layout.cameras[k].view);
          pixels[k] = view.pixels.data();
          width = view.width;
          height = view.height;
        }
        encoder.encode(pixels, width, height, features[e].values.data());
      },
      ~std::size_t{0});
}

}  // namespace ohprl
