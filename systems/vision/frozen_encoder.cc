#include "systems/vision/frozen_encoder.h"

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "engine/core/crc32c.h"
#include "engine/nn/conv_encoder.h"
#include "engine/nn/grid_means.h"
#include "engine/nn/spatial_softmax.h"

namespace ohprl {

namespace {

class OwnEncoder final : public FrozenEncoder {
 public:
  OwnEncoder(nn::ConvEncoder encoder, OwnEncoderOptions options, const std::string& path)
      : encoder_(std::move(encoder)),
        id_(encoder_.id()),
        grid_(options.map_grid),
        labels_(options.labels) {
    if (labels_) {
      if (!encoder_.head()) {
        throw std::invalid_argument("encoder '" + path +
                                    "': labels, but it keeps no label head (ohprl encoder train "
                                    "keeps one for an encoder trained on one camera)");
      }
      if (grid_ != 0) {
        throw std::invalid_argument("encoder '" + path +
                                    "': map_grid with labels (its head reads the grid it was "
                                    "trained with, " +
                                    std::to_string(encoder_.head()->map_grid) + ")");
      }
      grid_ = encoder_.head()->map_grid;
    }
    const nn::Conv2dShape& last = encoder_.layers().back().shape();
    if (grid_ < 0 || grid_ > std::min(last.out_height(), last.out_width())) {
      throw std::invalid_argument(
          "map_grid: 0 to " + std::to_string(std::min(last.out_height(), last.out_width())) +
          " (the last layer's maps are " + std::to_string(last.out_height()) + "x" +
          std::to_string(last.out_width()) + "), not " + std::to_string(grid_));
    }
    cells_ = grid_ * grid_ * last.filters;
    if (grid_ > 0) {
      means_.emplace(last.filters, last.out_height(), last.out_width(), grid_);
    }
    // another feature set, another name (before the checksum, as ONNX's +ssm): layouts made
    // without the cells refuse these features
    if (labels_) {
      id_.insert(id_.rfind('@'), "+labels");
    } else if (grid_ > 0) {
      id_.insert(id_.rfind('@'), "+grid" + std::to_string(grid_));
    }
  }
  [[nodiscard]] std::string id() const override { return id_; }
  [[nodiscard]] int width() const override { return static_cast<int>(encoder_.spec().width); }
  [[nodiscard]] int height() const override { return static_cast<int>(encoder_.spec().height); }
  [[nodiscard]] std::size_t outputs(int, int) override {
    return labels_ ? encoder_.head()->labels.size()
                   : static_cast<std::size_t>(encoder_.outputs() + cells_);
  }
  void encode(const std::vector<const std::uint8_t*>& images, int, int, double* out) override {
    const auto n = static_cast<Eigen::Index>(images.size());
    input_.resize(encoder_.inputs(), n);
    for (Eigen::Index i = 0; i < n; ++i) encoder_.normalise(images[i], input_, i);
    encoder_.forward(input_, tape_);
    const nn::Matrix<float>& keypoints = tape_.softmax.output;
    const Eigen::Index per_image = keypoints.rows() + cells_;
    features_.resize(per_image);
    for (Eigen::Index i = 0; i < n; ++i) {
      double* f = labels_ ? features_.data() : out;
      for (Eigen::Index k = 0; k < keypoints.rows(); ++k) f[k] = keypoints(k, i);
      if (grid_ > 0) means_->forward(tape_.conv.back().output, i, f + keypoints.rows());
      if (!labels_) {
        out += per_image;
        continue;
      }
      // the head's predictions, in the labels' units
      const nn::EncoderLabelHead& head = *encoder_.head();
      for (Eigen::Index r = 0; r < head.weight.rows(); ++r) {
        double sum = head.bias(r, 0);
        for (Eigen::Index k = 0; k < per_image; ++k) sum += head.weight(r, k) * features_(k);
        *out++ = sum;
      }
    }
  }

 private:
  nn::ConvEncoder encoder_;
  std::string id_;
  Eigen::Index grid_;
  bool labels_;
  Eigen::Index cells_ = 0;
  std::optional<nn::GridMeans<float>> means_;
  Eigen::VectorXd features_;  // one image's, when the head reads them
  nn::Matrix<float> input_;
  nn::ConvEncoderTape tape_;
};

class OnnxEncoder final : public FrozenEncoder {
 public:
  OnnxEncoder(const std::string& path, OnnxEncoderOptions options) : options_(std::move(options)) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw std::invalid_argument("cannot read the encoder '" + path + "'");
    try {
      net_ = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
    } catch (const cv::Exception& e) {
      throw std::invalid_argument("encoder '" + path +
                                  "': OpenCV cannot load it as ONNX: " + e.msg);
    }
    if (net_.empty()) throw std::invalid_argument("encoder '" + path + "': an empty network");
    net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    if (options_.pool != "mean" && options_.pool != "spatial_softmax") {
      throw std::invalid_argument("pool: mean or spatial_softmax, not '" + options_.pool + "'");
    }
    const std::string pooled = options_.pool == "mean" ? "" : "+ssm";
    char hex[9];
    std::snprintf(hex, sizeof(hex), "%08x", crc32c(bytes.data(), bytes.size()));
    id_ = std::filesystem::path(path).stem().string() + pooled + "@" + hex;
  }
  [[nodiscard]] std::string id() const override { return id_; }
  [[nodiscard]] int width() const override { return 0; }
  [[nodiscard]] int height() const override { return 0; }
  [[nodiscard]] std::size_t outputs(int width, int height) override {
    if (outputs_ == 0 || width != width_ || height != height_) {
      const std::vector<std::uint8_t> black(static_cast<std::size_t>(width) * height * 3, 0);
      run({black.data()}, width, height);
      outputs_ = pooled_size();
      width_ = width;
      height_ = height;
    }
    return outputs_;
  }
  void encode(const std::vector<const std::uint8_t*>& images, int width, int height,
              double* out) override {
    run(images, width, height);
    pool(out, images.size());
  }

 private:
  // the network's output for the images, in output_
  void run(const std::vector<const std::uint8_t*>& images, int width, int height) {
    const int n = static_cast<int>(images.size());
    const int shape[4] = {n, 3, height, width};
    blob_.create(4, shape, CV_32F);
    for (int i = 0; i < n; ++i) {
      // HWC bytes to normalised CHW floats: one OpenCV pass per channel
      const cv::Mat hwc(height, width, CV_8UC3, const_cast<std::uint8_t*>(images[i]));
      cv::Mat planes[3];
      for (int c = 0; c < 3; ++c) {
        planes[c] = cv::Mat(height, width, CV_32F, blob_.ptr<float>(i, c));
      }
      hwc.convertTo(as_float_, CV_32FC3, 1.0 / 255.0);
      cv::split(as_float_, planes_);
      for (int c = 0; c < 3; ++c) {
        planes_[c].convertTo(planes[c], CV_32F, 1.0 / options_.deviation[c],
                             -options_.mean[c] / options_.deviation[c]);
      }
    }
    net_.setInput(blob_);
    try {
      output_ = net_.forward();
    } catch (const cv::Exception& e) {
      throw std::invalid_argument("encoder " + id_ + ": cannot run on " + std::to_string(width) +
                                  "x" + std::to_string(height) + " images: " + e.msg);
    }
  }
  [[nodiscard]] std::size_t pooled_size() const {
    if (output_.dims == 2) return static_cast<std::size_t>(output_.size[1]);
    if (output_.dims == 4) {
      const auto channels = static_cast<std::size_t>(output_.size[1]);
      return options_.pool == "mean" ? channels : 2 * channels;
    }
    throw std::invalid_argument("encoder " + id_ + ": an output of " +
                                std::to_string(output_.dims) +
                                " dimensions; features are [N, F] or [N, C, H, W]");
  }
  void pool(double* out, std::size_t n) {
    const float* y = output_.ptr<float>();
    if (output_.dims == 2) {
      const std::size_t f = static_cast<std::size_t>(output_.size[1]);
      for (std::size_t k = 0; k < n * f; ++k) out[k] = y[k];
      return;
    }
    const int channels = output_.size[1], h = output_.size[2], w = output_.size[3];
    if (options_.pool == "spatial_softmax") {
      // engine/nn/spatial_softmax.h at temperature 1: a sample's [C, H, W] maps are already one
      // channel-major column
      const nn::SpatialSoftmax<float> softmax(channels, h, w);
      maps_ =
          Eigen::Map<const nn::Matrix<float>>(y, softmax.inputs(), static_cast<Eigen::Index>(n));
      softmax.forward(maps_, softmax_tape_);
      const nn::Matrix<float>& keypoints = softmax_tape_.output;
      for (Eigen::Index k = 0; k < keypoints.size(); ++k) out[k] = keypoints.data()[k];
      return;
    }
    const int pixels = h * w;
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < channels; ++c) {
        const float* map = y + (i * channels + c) * pixels;
        double sum = 0;
        for (int p = 0; p < pixels; ++p) sum += map[p];
        *out++ = sum / pixels;
      }
    }
  }

  OnnxEncoderOptions options_;
  cv::dnn::Net net_;
  std::string id_;
  cv::Mat blob_, output_, as_float_;  // kept: a step allocates nothing once sizes are known
  cv::Mat planes_[3];
  nn::Matrix<float> maps_;
  nn::SpatialSoftmaxTape<float> softmax_tape_;
  std::size_t outputs_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace

std::unique_ptr<FrozenEncoder> open_frozen_encoder(const std::string& path,
                                                   const OnnxEncoderOptions& onnx,
                                                   const OwnEncoderOptions& own) {
  const std::string extension = std::filesystem::path(path).extension().string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw std::invalid_argument("no encoder file '" + path + "'");
  }
  if (extension == ".safetensors") {
    try {
      return std::make_unique<OwnEncoder>(nn::ConvEncoder::load(path), own, path);
    } catch (const std::exception& e) {
      throw std::invalid_argument(e.what());
    }
  }
  if (extension == ".onnx") return std::make_unique<OnnxEncoder>(path, onnx);
  throw std::invalid_argument("encoder '" + path +
                              "': .safetensors (ohprl's own encoder) or .onnx, not '" + extension +
                              "'");
}

}  // namespace ohprl
