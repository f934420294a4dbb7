// @system image_encoder
// Encodes the rgb_camera system's images with a frozen encoder (systems/vision/frozen_encoder.h)
// into ImageFeatures after every step and reset: what the observation's `image_features` and
// the reward_features source `images` read, and so what the replay buffers keep instead of
// pixels (2 x 32 keypoints a camera for the shipped encoder: 200000 transitions of three views
// are 0.3 GB). `encoder` is ohprl's own (.safetensors) or an ONNX network (.onnx, with its
// normalisation `mean`/`std` and its feature maps' `pool`). The layout names each camera's
// features with the encoder's id ("image_wrist[press_bell_keypoints@1a2b3c4d]"), so recorded
// demonstrations, checkpoints and reward classifiers made with another encoder are refused.
// Cameras of one image size are encoded in one call (a size-free ONNX network gets an instance
// per size; ohprl's own takes one size and refuses a camera of another by name).
// The file is loaded when the run is prepared (relative paths from the working directory, as a
// reward classifier's model), so a pipeline loads before its encoder is trained.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "components/camera.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/vision/frozen_encoder.h"

namespace ohprl {

class FrozenEncoder;

/// The encoders an image_encoder system loaded in its prepare(), one batch of cameras each, with
/// their scratch (run() writes it).
struct ImageEncoderModel {
  OHPRL_RESOURCE(ImageEncoderModel);
  /// Cameras of one image size, encoded in one call: where each one's features go.
  struct Batch {
    // its own instance of a size-free (ONNX) encoder: one network set up for one input shape
    std::shared_ptr<FrozenEncoder> encoder;
    int width = 0, height = 0;
    std::vector<std::size_t> views;    // their indices in CameraImages
    std::vector<std::size_t> offsets;  // where their features start in ImageFeatures
    std::size_t per_image = 0;
    std::vector<const std::uint8_t*> images;  // one entity's, reused every step
    std::vector<double> features;             // the call's output, then copied to the offsets
  };
  std::vector<Batch> batches;
};

class ImageEncoder final
    : public TypedSystem<Phase::observe, const CameraImages, ImageFeatures, ImageEncoderModel,
                         Created<ImageEncoderModel>, Created<ImageFeatureLayout>> {
 public:
  struct Params {
    std::string encoder;
    std::vector<std::string> cameras;
    std::vector<double> mean;
    std::vector<double> std;
    std::string pool = "mean";
    int map_grid = 0;
    template <class V>
    void visit(V& v) {
      v("encoder", encoder,
        Spec("the encoder file: ohprl's own (.safetensors, `ohprl encoder train`) or ONNX (.onnx)")
            .required());
      v("cameras", cameras, Spec("the rgb_camera's cameras to encode, in order; empty: all"));
      v("mean", mean,
        Spec("ONNX only: the per-channel mean after bytes / 255 (empty: ImageNet's)"));
      v("std", std,
        Spec("ONNX only: the per-channel deviation after bytes / 255 (empty: ImageNet's)"));
      v("pool", pool,
        Spec("ONNX only: how an [N, C, H, W] output becomes features")
            .one_of({"mean", "spatial_softmax"}));
      v("map_grid", map_grid,
        Spec("ohprl's own encoder only: each last-layer map's means over a G x G grid after its "
             "keypoints (0: none; the encoder's id then reads name+gridG@crc)")
            .range(0, 64));
    }
  };
  explicit ImageEncoder(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
  OnnxEncoderOptions onnx_;
  OwnEncoderOptions own_;
};

}  // namespace ohprl
