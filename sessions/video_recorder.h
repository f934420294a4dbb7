// `ohprl run --video FILE.mp4`: entity 0 from the scene's front camera, one frame per control
// step, encoded by OpenCV at the control rate. Written to FILE.partial.mp4 and renamed when the
// run ends normally or is stopped by Ctrl-C; a failed run leaves only the .partial file. Frames
// are taken between ticks, after the record phase: a finished episode's last state is replaced
// by the next episode's start before it can be filmed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/core/world.h"

namespace cv {
class VideoWriter;
}

namespace ohprl {
class SceneRenderer;
}

namespace ohprl::sessions {

class VideoRecorder {
 public:
  /// The world must hold a MujocoScene. Throws RuntimeError when OpenCV cannot write mp4.
  VideoRecorder(std::string path, World& world, int width = 640, int height = 480);
  ~VideoRecorder();

  void add_frame();
  /// Closes the file and gives it its final name.
  void finish();

 private:
  std::string path_;
  std::string partial_;
  World& world_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<cv::VideoWriter> writer_;
  std::vector<unsigned char> rgb_;
  bool finished_ = false;
};

}  // namespace ohprl::sessions
