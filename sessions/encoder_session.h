// ohprl encoder as one call each: train ohprl's own image encoder on a task's camera images and
// simulator labels (systems/vision/encoder_training.h), collected by running a pipeline's
// `encoder_frames` mode (its rgb_camera, and an observation of the objects and the goal: the
// labels), and save it with a report beside it; or export an encoder to ONNX.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sessions/session.h"
#include "systems/vision/encoder_training.h"

namespace ohprl::sessions {

struct EncoderTrainRequest {
  PipelineChoice pipeline;  // mode "encoder_frames" unless named
  std::string out;          // the encoder file to write (.safetensors)
  std::int64_t steps = 6000;
  EncoderTrainingSettings settings;  // its name: the file's stem unless set
};

/// Collects, trains, prints the held-out report, saves the encoder and FILE.report.yaml.
int train_encoder_file(const EncoderTrainRequest& request);

/// The frames and labels of `steps` ticks of the pipeline (every entity, every tick).
[[nodiscard]] EncoderDataset collect_encoder_frames(const PipelineChoice& choice,
                                                    std::int64_t steps);

struct CameraFramesRequest {
  PipelineChoice pipeline;  // mode "encoder_frames" unless named
  std::string out;          // the folder the pictures go in
  std::int64_t steps = 200;
  std::int64_t every = 10;  // a picture of each camera every this many ticks of the run
};

/// What the rgb_camera gives entity 0, as PNG files OUT/tick-NNNNNN_CAMERA.png: to see what a
/// vision policy and its encoder see (after the crop and resize).
int write_camera_frames(const CameraFramesRequest& request);

/// Writes the encoder in `encoder_file` as ONNX to `onnx_file`, and prints the normalisation an
/// image_encoder needs for it.
int export_encoder_onnx(const std::string& encoder_file, const std::string& onnx_file);

}  // namespace ohprl::sessions
