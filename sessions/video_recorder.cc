#include "sessions/video_recorder.h"

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "systems/sim/scene_renderer.h"

namespace ohprl::sessions {

VideoRecorder::VideoRecorder(std::string path, World& world, int width, int height)
    : path_(std::move(path)), world_(world) {
  if (!world.has<MujocoScene>()) {
    throw RuntimeError("--video needs a pipeline with a MuJoCo scene (mujoco_physics)");
  }
  if (world.entities() == 0) throw RuntimeError("--video records entity 0: the run has none");
  const std::string suffix = ".mp4";
  const bool mp4 = path_.size() > suffix.size() &&
                   path_.compare(path_.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (!mp4) throw RuntimeError("--video writes mp4: give a file name ending in .mp4");
  partial_ = path_.substr(0, path_.size() - suffix.size()) + ".partial.mp4";
  const MujocoScene& scene = world.resource<MujocoScene>();
  renderer_ = std::make_unique<SceneRenderer>(scene.model.get(), width, height);
  const double fps = 1.0 / scene.control_dt;
  writer_ = std::make_unique<cv::VideoWriter>(partial_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                                              fps, cv::Size(width, height));
  if (!writer_->isOpened()) {
    throw RuntimeError("OpenCV cannot open '" + partial_ + "' for mp4 video");
  }
}

VideoRecorder::~VideoRecorder() {
  if (!finished_ && writer_) writer_->release();  // an aborted run keeps only the .partial file
}

void VideoRecorder::add_frame() {
  const mjData* data = world_.components<SimState>()[0].data.get();
  renderer_->render(data, "front", rgb_);
  cv::Mat frame(renderer_->height(), renderer_->width(), CV_8UC3, rgb_.data());
  cv::Mat bgr;
  cv::cvtColor(frame, bgr, cv::COLOR_RGB2BGR);
  writer_->write(bgr);
}

void VideoRecorder::finish() {
  writer_->release();
  sync_file(partial_);
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    throw RuntimeError("cannot rename '" + partial_ + "' to '" + path_ + "'");
  }
  finished_ = true;
}

}  // namespace ohprl::sessions
