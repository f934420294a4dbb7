// Camera images, one per camera a camera system lists: plain 8-bit RGB (or BGR) pixels, rows top
// to bottom, so that OpenCV can wrap them without a copy (cv::Mat(height, width, CV_8UC3, data)).
#pragma once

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

}  // namespace ohprl
