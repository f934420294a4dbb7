// Camera images, one per camera a camera system lists: plain 8-bit RGB (or BGR) pixels, rows top
// to bottom, so that OpenCV can wrap them without a copy (cv::Mat(height, width, CV_8UC3, data)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"

namespace ohprl {

struct CameraImage {
  std::string camera;  // the scene's camera name
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3
};

/// This step's images of an entity, in the order the rgb_camera system lists its cameras.
struct CameraImages {
  OHPRL_COMPONENT(CameraImages);
  std::vector<CameraImage> views;
};

/// What an rgb_camera system renders: its cameras in order, each image's size (a camera may have
/// its own), and the colour order.
struct CameraLayout {
  OHPRL_RESOURCE(CameraLayout);
  struct View {
    std::string camera;
    int width = 0;
    int height = 0;
  };
  std::vector<View> views;
  std::string order = "rgb";
  /// The view of the named camera, or null.
  [[nodiscard]] const View* find(const std::string& camera) const {
    for (const View& v : views) {
      if (v.camera == camera) return &v;
    }
    return nullptr;
  }
};

/// This step's encoded images of an entity (the image_encoder system): every camera's features,
/// in the layout's camera order, concatenated. The replay buffers keep these, never the pixels.
struct ImageFeatures {
  OHPRL_COMPONENT(ImageFeatures);
  std::vector<double> values;
};

/// What ImageFeatures hold: the encoder that made them ("name@crc32c", the same id whatever file
/// it came from) and each camera's share, in order.
struct ImageFeatureLayout {
  OHPRL_RESOURCE(ImageFeatureLayout);
  struct Camera {
    std::string name;
    std::size_t size = 0;
    std::size_t view = 0;  // its index in CameraImages
  };
  std::string encoder;
  std::vector<Camera> cameras;
  std::size_t size = 0;
  /// The name a camera's features go by in observation and reward layouts, encoder included:
  /// recorded data made with another encoder then differs by name.
  [[nodiscard]] std::string feature_name(const Camera& camera) const {
    return "image_" + camera.name + "[" + encoder + "]";
  }
};

}  // namespace ohprl
