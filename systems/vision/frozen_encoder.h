// The frozen image encoders behind one interface (issue 19), chosen by the file an image_encoder
// system names: ".safetensors" is ohprl's own convolutional encoder (engine/nn/conv_encoder.h,
// trained by `ohprl encoder train`), ".onnx" any ONNX network run by OpenCV's dnn module (a
// ResNet-10 exported from HIL-SERL's weights, or ohprl's own encoder exported by `ohprl encoder
// export`). Both take RGB byte images and give a fixed number of features per image; an ONNX
// network that ends in a feature map [N, C, H, W] is pooled to C numbers (global average) or 2C
// (spatial softmax keypoints); ohprl's own gives 2C keypoints, and with map_grid its last-layer
// maps' means over a grid of cells after them, or with labels what its training head predicts.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ohprl {

class FrozenEncoder {
 public:
  virtual ~FrozenEncoder() = default;
  /// "name@crc32c": the name and a checksum of what computes the features.
  [[nodiscard]] virtual std::string id() const = 0;
  /// The image size it takes (0: any size; ONNX networks are asked at their first image).
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
  /// Features per image, for images of width x height.
  [[nodiscard]] virtual std::size_t outputs(int width, int height) = 0;
  /// Encodes images of width x height x 3 bytes (RGB, rows top to bottom) into out, one image's
  /// outputs() after the other. Not thread-safe: it keeps its scratch between calls.
  virtual void encode(const std::vector<const std::uint8_t*>& images, int width, int height,
                      double* out) = 0;
};

struct OnnxEncoderOptions {
  // the normalisation the network was trained with, after bytes / 255 (ImageNet's by default)
  std::array<float, 3> mean = {0.485f, 0.456f, 0.406f};
  std::array<float, 3> deviation = {0.229f, 0.224f, 0.225f};
  std::string pool = "mean";  // for [N, C, H, W] outputs: mean or spatial_softmax
};

struct OwnEncoderOptions {
  // also each last-layer map averaged over map_grid x map_grid cells after the keypoints (C x
  // grid^2 more numbers an image; 0: none): how much a filter sees, and roughly where, where
  // the keypoints say only where its strongest response is
  Eigen::Index map_grid = 0;
  // the encoder's label head's predictions instead (the labels it was trained on, in their
  // units; the head reads the grid it was trained with): for an encoder trained on one camera
  bool labels = false;
};

/// Opens the encoder `path` names (by its extension); throws std::invalid_argument naming the
/// file and what is wrong.
[[nodiscard]] std::unique_ptr<FrozenEncoder> open_frozen_encoder(const std::string& path,
                                                                 const OnnxEncoderOptions& onnx,
                                                                 const OwnEncoderOptions& own = {});

}  // namespace ohprl
