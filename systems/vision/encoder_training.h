// Training ohprl's own image encoder on simulator labels (`ohprl encoder train`): camera images
// of a task under a noisy expert, and what the simulator knows of the same instant (the objects'
// and the goal's features the state pipelines observe). One encoder is shared by every camera;
// a linear head on all cameras' keypoints (and, with map_grid, their maps' cell means) regresses
// the standardised labels: what is kept is an encoder whose features locate, and measure, what
// the task is about, and, trained on one camera, the head too (in the labels' units), so that a
// frozen encoder can give its predictions (reward_features' `labels`). Images
// are shifted by up to `random_shift` pixels (edges replicated, OpenCV), HIL-SERL's random-crop
// augmentation, since the frozen features in the replay buffers cannot be augmented later.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/conv_encoder.h"

namespace ohprl {

struct EncoderDataset {
  int width = 0, height = 0, cameras = 0;
  std::vector<std::uint8_t> images;  // sample-major, then camera: height x width x 3 RGB each
  std::vector<std::string> label_names;
  std::vector<double> labels;  // sample-major, label_names.size() each
  [[nodiscard]] std::size_t samples() const {
    return label_names.empty() ? 0 : labels.size() / label_names.size();
  }
  [[nodiscard]] const std::uint8_t* image(std::size_t sample, int camera) const {
    const std::size_t size = static_cast<std::size_t>(width) * height * 3;
    return images.data() + (sample * static_cast<std::size_t>(cameras) + camera) * size;
  }
};

struct EncoderTrainingSettings {
  std::string name = "encoder";
  std::vector<nn::ConvLayerSpec> layers = {
      {16, 5, 2, 2, true}, {32, 3, 2, 1, true}, {32, 3, 1, 1, false}};
  float temperature = 1.0f;
  int epochs = 10;
  int batch = 32;
  double learning_rate = 1e-3;
  int random_shift = 4;  // pixels; 0: none
  // the head also reads each last-layer map's means over map_grid x map_grid cells (0: only the
  // keypoints), so that what an image_encoder with this map_grid gives is what was trained
  int map_grid = 0;
  // half of every batch drawn from the training frames whose label `focus.label` lies in
  // [from, to] (none: no label named): where a label's detail decides (a press's last
  // millimetres), which uniform batches of mostly idle frames would see too seldom
  struct Focus {
    std::string label;
    double from = 0, to = 0;
  } focus;
  double holdout = 0.15;  // the last samples, only measured
  std::uint64_t seed = 0;
};

struct EncoderReport {
  struct Label {
    std::string name;
    double r2 = 0;          // on the held-out samples: 1 - SSE / SST
    double rmse = 0;        // in the label's own units
    bool constant = false;  // no spread in the training frames: not learned, not counted
  };
  std::vector<Label> labels;
  std::vector<double> epoch_loss;  // training MSE of the standardised labels, per epoch
  std::size_t training_samples = 0, holdout_samples = 0;
  /// Over the labels that are not constant.
  [[nodiscard]] double mean_r2() const;
};

/// The training frames (of the first `train`) whose focus label lies in its range; none without
/// a focus. Throws std::invalid_argument for a label the data lacks or a range no frame is in.
[[nodiscard]] std::vector<std::size_t> focus_frames(const EncoderDataset& data, std::size_t train,
                                                    const EncoderTrainingSettings::Focus& focus);
/// One batch: order[start, start + batch), its first half replaced by frames drawn from
/// `focused` when there are any.
void batch_frames(const std::vector<std::size_t>& order, std::size_t start, std::size_t batch,
                  const std::vector<std::size_t>& focused, RandomStream& rng,
                  std::vector<std::size_t>& out);

/// Trains an encoder on the dataset; `progress(epoch, loss)` after each epoch when given.
/// Throws std::invalid_argument for a dataset too small or inconsistent to train on.
nn::ConvEncoder train_encoder(const EncoderDataset& data, const EncoderTrainingSettings& settings,
                              EncoderReport& report,
                              const std::function<void(int, double)>& progress = {});

}  // namespace ohprl
