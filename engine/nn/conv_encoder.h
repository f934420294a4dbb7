// The project's own image encoder (issue 19): convolutions (conv2d.h) and a spatial softmax
// (spatial_softmax.h) that turn a normalised RGB image into 2 x (last layer's filters) keypoint
// coordinates. Frozen once trained: acting and the replay buffers see its features, never the
// pixels. Its file is safetensors with the architecture in the metadata and each layer's weights
// in PyTorch's [filters, channels, k, k] order, so Python reads them as a Conv2d's; the identity
// that observation layouts, checkpoints and demonstrations compare is the name and a CRC-32C of
// the architecture and weights (`id()`, "name@1a2b3c4d").
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/conv2d.h"
#include "engine/nn/parameters.h"
#include "engine/nn/spatial_softmax.h"

namespace ohprl::nn {

struct ConvLayerSpec {
  Eigen::Index filters = 16, kernel = 3, stride = 1, padding = 1;
  bool relu = true;
};

struct ConvEncoderSpec {
  std::string name = "encoder";
  Eigen::Index channels = 3, height = 64, width = 64;
  std::vector<ConvLayerSpec> layers;
  float temperature = 1.0f;
  // the image's normalisation per channel (R, G, B), after scaling the bytes to [0, 1]
  std::array<float, 3> mean = {0.5f, 0.5f, 0.5f};
  std::array<float, 3> deviation = {0.25f, 0.25f, 0.25f};

  /// "3x64x64 16k5s2p2r 32k3s2p1r 32k3s1p1 t1": what the file's metadata records.
  [[nodiscard]] std::string architecture() const;
};

/// What encoder training's linear head learned, kept with an encoder trained on one camera: each
/// label as a linear function of one image's features (its keypoints, then its last maps' means
/// over map_grid x map_grid cells), in the label's own units. A frozen encoder can give these
/// predictions as its features (a button's travel seen in the picture) instead of the keypoints.
struct EncoderLabelHead {
  std::vector<std::string> labels;
  Eigen::Index map_grid = 0;
  Matrix<float> weight;  // labels x features
  Matrix<float> bias;    // labels x 1
};

struct ConvEncoderTape {
  std::vector<Conv2dTape<float>> conv;
  SpatialSoftmaxTape<float> softmax;
};

class ConvEncoder {
 public:
  explicit ConvEncoder(ConvEncoderSpec spec);

  /// Reads an encoder file; throws RuntimeError naming the file and what is wrong.
  static ConvEncoder load(const std::string& path);
  /// Writes it atomically, with checksums.
  void save(const std::string& path) const;

  [[nodiscard]] const ConvEncoderSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] Eigen::Index inputs() const { return spec_.channels * spec_.height * spec_.width; }
  [[nodiscard]] Eigen::Index outputs() const { return softmax_.outputs(); }
  [[nodiscard]] const std::vector<Conv2d<float>>& layers() const noexcept { return convs_; }
  [[nodiscard]] Parameters<float>& parameters() noexcept { return params_; }
  [[nodiscard]] const Parameters<float>& parameters() const noexcept { return params_; }

  /// Layer `i`'s weights in PyTorch's [filters, channels, k, k] order (the file's and ONNX's).
  [[nodiscard]] std::vector<float> torch_weights(std::size_t layer) const;
  /// Layer `i`'s biases.
  [[nodiscard]] std::vector<float> biases(std::size_t layer) const;

  /// The name and the CRC-32C of the architecture and weights (and the head's, when it has one),
  /// "name@1a2b3c4d".
  [[nodiscard]] std::string id() const;

  /// The label head it was trained with, when kept (one camera); saved and loaded with it.
  [[nodiscard]] const std::optional<EncoderLabelHead>& head() const noexcept { return head_; }
  /// Throws std::invalid_argument for a head whose sizes do not fit this encoder's features.
  void set_head(EncoderLabelHead head);

  void initialize(RandomStream& rng);

  /// Normalised images (inputs() x batch, channel-major, as conv2d.h) to features
  /// (outputs() x batch), kept in the tape for backward.
  void forward(const Matrix<float>& images, ConvEncoderTape& tape) const;
  /// Accumulates d(loss)/d(parameters) into params().grads() from d(loss)/d(features) and,
  /// when given, d(loss)/d(the last layer's maps) from what else read them (GridMeans).
  void backward(ConvEncoderTape& tape, const Matrix<float>& d_features,
                const Matrix<float>* d_maps = nullptr);

  /// One H x W x 3 image of bytes (rows top to bottom, RGB) into column `column` of `out`,
  /// normalised and channel-major, as forward() takes it.
  void normalise(const std::uint8_t* rgb, Matrix<float>& out, Eigen::Index column) const;

 private:
  ConvEncoderSpec spec_;
  Parameters<float> params_;
  std::vector<Conv2d<float>> convs_;
  SpatialSoftmax<float> softmax_;
  std::optional<EncoderLabelHead> head_;
};

}  // namespace ohprl::nn
