#include "systems/sensors/rgb_camera.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

#include "engine/core/system_context.h"
#include "systems/sim/scene_renderer.h"

namespace ohprl {

namespace {

void check_crop(const std::vector<int>& c, int render_width, int render_height,
                const std::string& field) {
  if (c.empty()) return;
  if (c.size() != 4 || c[0] < 0 || c[1] < 0 || c[2] < 1 || c[3] < 1 || c[0] + c[2] > render_width ||
      c[1] + c[3] > render_height) {
    throw std::invalid_argument(field + ": give x, y, w, h inside the rendered " +
                                std::to_string(render_width) + "x" + std::to_string(render_height) +
                                " picture");
  }
}

}  // namespace

RgbCamera::RgbCamera(Params params) : params_(std::move(params)) {
  if (params_.cameras.empty()) throw std::invalid_argument("cameras: name at least one camera");
  const auto or_else = [](int given, int otherwise) { return given > 0 ? given : otherwise; };
  const int render_width = or_else(params_.render_width, params_.width);
  const int render_height = or_else(params_.render_height, params_.height);
  check_crop(params_.crop, render_width, render_height, "crop");
  for (const std::string& name : params_.cameras) {
    views_.push_back(
        {name, params_.width, params_.height, render_width, render_height, params_.crop});
  }
  std::vector<bool> seen(views_.size(), false);
  for (std::size_t i = 0; i < params_.per_camera.size(); ++i) {
    const Picture& p = params_.per_camera[i];
    const std::string field = "per_camera[" + std::to_string(i) + "]";
    const auto it = std::find(params_.cameras.begin(), params_.cameras.end(), p.camera);
    if (it == params_.cameras.end()) {
      throw std::invalid_argument(field + ".camera: '" + p.camera + "' is not one of cameras");
    }
    const auto k = static_cast<std::size_t>(it - params_.cameras.begin());
    if (seen[k]) throw std::invalid_argument(field + ".camera: '" + p.camera + "' is listed twice");
    seen[k] = true;
    CameraSettings& v = views_[k];
    v.width = or_else(p.width, params_.width);
    v.height = or_else(p.height, params_.height);
    // a picture's own size renders at that size unless told otherwise, as the system's does
    v.render_width = or_else(p.render_width, p.width > 0 ? p.width : render_width);
    v.render_height = or_else(p.render_height, p.height > 0 ? p.height : render_height);
    if (!p.crop.empty()) {
      v.crop = p.crop;
    } else if (!params_.crop.empty() &&
               (v.render_width != render_width || v.render_height != render_height)) {
      // the system's crop is in the system's pixels: elsewhere it would keep another part
      throw std::invalid_argument(
          field + ".crop: the system's crop is for its " + std::to_string(render_width) + "x" +
          std::to_string(render_height) + " picture; give " + p.camera + " its own for " +
          std::to_string(v.render_width) + "x" + std::to_string(v.render_height) + " ([0, 0, " +
          std::to_string(v.render_width) + ", " + std::to_string(v.render_height) +
          "] keeps all of it)");
    }
    check_crop(v.crop, v.render_width, v.render_height, field + ".crop");
  }
}

void RgbCamera::prepare(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* model = scene.model.get();
  int largest_width = 0, largest_height = 0;
  for (const CameraSettings& v : views_) {
    if (mj_name2id(model, mjOBJ_CAMERA, v.camera.c_str()) < 0) {
      throw std::invalid_argument("cameras: the scene " + scene.path + " has no camera named '" +
                                  v.camera + "'");
    }
    if (v.render_width > model->vis.global.offwidth ||
        v.render_height > model->vis.global.offheight) {
      throw std::invalid_argument(
          "camera " + v.camera + ": render_width x render_height " +
          std::to_string(v.render_width) + "x" + std::to_string(v.render_height) +
          " exceeds the scene's offscreen buffer " + std::to_string(model->vis.global.offwidth) +
          "x" + std::to_string(model->vis.global.offheight) +
          " (<visual><global offwidth offheight>)");
    }
    largest_width = std::max(largest_width, v.render_width);
    largest_height = std::max(largest_height, v.render_height);
  }
  CameraRenderer& r = context.write<CameraRenderer>();
  r.renderer = std::make_shared<SceneRenderer>(model, largest_width, largest_height);
  r.renderer->set_shadows(params_.shadows);
  CameraLayout& layout = context.emplace<CameraLayout>();
  layout.order = params_.order;
  for (const CameraSettings& v : views_) layout.views.push_back({v.camera, v.width, v.height});
}

void RgbCamera::run(SystemContext& /*context*/, const View& data) const {
  CameraRenderer& camera = data.get<CameraRenderer>();
  std::vector<unsigned char>& rendered = camera.picture;
  const auto states = data.get<SimState>();
  auto images = data.get<CameraImages>();
  for (std::size_t e = 0; e < states.size(); ++e) {
    std::vector<CameraImage>& views = images[e].views;
    views.resize(views_.size());
    for (std::size_t k = 0; k < views_.size(); ++k) {
      const CameraSettings& v = views_[k];
      camera.renderer->render(states[e].data.get(), v.camera, v.render_width, v.render_height,
                              rendered);
      cv::Mat picture(v.render_height, v.render_width, CV_8UC3, rendered.data());
      if (!v.crop.empty()) picture = picture(cv::Rect(v.crop[0], v.crop[1], v.crop[2], v.crop[3]));
      CameraImage& view = views[k];
      view.camera = v.camera;
      view.width = v.width;
      view.height = v.height;
      view.pixels.resize(static_cast<std::size_t>(v.width) * v.height * 3);
      cv::Mat out(v.height, v.width, CV_8UC3, view.pixels.data());
      if (picture.cols == v.width && picture.rows == v.height) {
        picture.copyTo(out);
      } else {
        cv::resize(picture, out, out.size(), 0, 0, cv::INTER_AREA);
      }
      if (params_.order == "bgr") cv::cvtColor(out, out, cv::COLOR_RGB2BGR);
    }
  }
}

}  // namespace ohprl
