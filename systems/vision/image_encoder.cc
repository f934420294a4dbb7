#include "systems/vision/image_encoder.h"

#include <algorithm>
#include <stdexcept>

#include "engine/core/errors.h"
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
  own_.map_grid = params_.map_grid;
  if (is_onnx(params_.encoder) && params_.map_grid != 0) {
    throw std::invalid_argument("map_grid is for ohprl's own encoder; an ONNX one has pool");
  }
  for (const double d : params_.std) {
    if (!(d > 0)) throw std::invalid_argument("std: positive deviations");
  }
}

void ImageEncoder::declare_extra(Declaration& d) const {
  d.read<CameraLayout>();
}

void ImageEncoder::prepare(SystemContext& context) const {
  std::shared_ptr<FrozenEncoder> encoder = open_frozen_encoder(params_.encoder, onnx_, own_);
  const CameraLayout& cameras = context.read<CameraLayout>();
  if (cameras.order != "rgb") {
    throw std::invalid_argument("the encoders take RGB images; the rgb_camera's order is '" +
                                cameras.order + "'");
  }
  ImageFeatureLayout& layout = context.emplace<ImageFeatureLayout>();
  layout.encoder = encoder->id();
  ImageEncoderModel& model = context.emplace<ImageEncoderModel>();
  std::vector<std::string> chosen = params_.cameras;
  if (chosen.empty()) {
    for (const CameraLayout::View& v : cameras.views) chosen.push_back(v.camera);
  }
  for (const std::string& name : chosen) {
    const CameraLayout::View* view = cameras.find(name);
    if (view == nullptr) {
      throw std::invalid_argument("cameras: the rgb_camera renders no camera '" + name + "'");
    }
    if (std::any_of(layout.cameras.begin(), layout.cameras.end(),
                    [&](const ImageFeatureLayout::Camera& c) { return c.name == name; })) {
      throw std::invalid_argument("cameras: '" + name + "' is listed twice");
    }
    if (encoder->width() > 0 &&
        (encoder->width() != view->width || encoder->height() != view->height)) {
      throw std::invalid_argument(
          "encoder " + encoder->id() + " takes " + std::to_string(encoder->width()) + "x" +
          std::to_string(encoder->height()) + " images; the rgb_camera gives " + name + " at " +
          std::to_string(view->width) + "x" + std::to_string(view->height) +
          " (set the rgb_camera's width and height, or " + name +
          "'s in its per_camera, or leave " + name + " out of cameras)");
    }
    auto batch = std::find_if(model.batches.begin(), model.batches.end(),
                              [&](const ImageEncoderModel::Batch& b) {
                                return b.width == view->width && b.height == view->height;
                              });
    if (batch == model.batches.end()) {
      model.batches.push_back({});
      batch = model.batches.end() - 1;
      batch->encoder =
          model.batches.size() == 1
              ? encoder
              : std::shared_ptr<FrozenEncoder>(open_frozen_encoder(params_.encoder, onnx_, own_));
      batch->width = view->width;
      batch->height = view->height;
      batch->per_image = batch->encoder->outputs(view->width, view->height);
    }
    batch->views.push_back(static_cast<std::size_t>(view - cameras.views.data()));
    batch->offsets.push_back(layout.size);
    layout.cameras.push_back({name, batch->per_image, batch->views.back()});
    layout.size += batch->per_image;
  }
  for (ImageEncoderModel::Batch& b : model.batches) {
    b.images.resize(b.views.size());
    b.features.resize(b.views.size() * b.per_image);
  }
  for (ImageFeatures& f : context.write<ImageFeatures>()) f.values.assign(layout.size, 0.0);
}

void ImageEncoder::run(SystemContext& context, const View& data) const {
  const auto images = data.get<CameraImages>();
  const auto features = data.get<ImageFeatures>();
  ImageEncoderModel& model = data.get<ImageEncoderModel>();
  // serially (one chunk): the encoders' scratch is shared
  context.for_each_entity(
      [&](Entity e) {
        const std::vector<CameraImage>& views = images[e].views;
        double* out = features[e].values.data();
        for (ImageEncoderModel::Batch& b : model.batches) {
          for (std::size_t k = 0; k < b.views.size(); ++k) {
            const CameraImage& view = views.at(b.views[k]);
            if (view.width != b.width || view.height != b.height) {
              throw RuntimeError("camera " + view.camera + " gave a " + std::to_string(view.width) +
                                 "x" + std::to_string(view.height) + " image, not the layout's " +
                                 std::to_string(b.width) + "x" + std::to_string(b.height));
            }
            b.images[k] = view.pixels.data();
          }
          b.encoder->encode(b.images, b.width, b.height, b.features.data());
          for (std::size_t k = 0; k < b.views.size(); ++k) {
            std::copy_n(b.features.data() + k * b.per_image, b.per_image, out + b.offsets[k]);
          }
        }
      },
      ~std::size_t{0});
}

}  // namespace ohprl
