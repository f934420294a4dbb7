#include "systems/sensors/rgb_camera.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "engine/core/system_context.h"
#include "systems/sim/scene_renderer.h"

namespace ohprl {

RgbCamera::RgbCamera(Params params) : params_(std::move(params)) {
  if (params_.cameras.empty()) throw std::invalid_argument("cameras: name at least one camera");
  if (!params_.crop.empty()) {
    const std::vector<int>& c = params_.crop;
    if (c.size() != 4 || c[0] < 0 || c[1] < 0 || c[2] < 1 || c[3] < 1 ||
        c[0] + c[2] > render_width() || c[1] + c[3] > render_height()) {
      throw std::invalid_argument("crop: give x, y, w, h inside the rendered " +
                                  std::to_string(render_width()) + "x" +
                                  std::to_string(render_height()) + " picture");
    }
  }
}

void RgbCamera::prepare(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const mjModel* model = scene.model.get();
  for (const std::string& name : params_.cameras) {
    if (mj_name2id(model, mjOBJ_CAMERA, name.c_str()) < 0) {
      throw std::invalid_argument("cameras: the scene " + scene.path + " has no camera named '" +
                                  name + "'");
    }
  }
  if (render_width() > model->vis.global.offwidth ||
      render_height() > model->vis.global.offheight) {
    throw std::invalid_argument(
        "render_width x render_height " + std::to_string(render_width()) + "x" +
        std::to_string(render_height()) + " exceeds the scene's offscreen buffer " +
        std::to_string(model->vis.global.offwidth) + "x" +
        std::to_string(model->vis.global.offheight) + " (<visual><global offwidth offheight>)");
  }
  CameraRenderer& r = context.write<CameraRenderer>();
  r.renderer = std::make_shared<SceneRenderer>(model, render_width(), render_height());
  r.renderer->set_shadows(params_.shadows);
  context.emplace<CameraLayout>() = {params_.cameras, params_.width, params_.height, params_.order};
}

void RgbCamera::run(SystemContext& /*context*/, const View& data) const {
  CameraRenderer& camera = data.get<CameraRenderer>();
  std::vector<unsigned char>& rendered = camera.picture;
  const auto states = data.get<SimState>();
  auto images = data.get<CameraImages>();
  for (std::size_t e = 0; e < states.size(); ++e) {
    std::vector<CameraImage>& views = images[e].views;
    views.resize(params_.cameras.size());
    for (std::size_t k = 0; k < params_.cameras.size(); ++k) {
      camera.renderer->render(states[e].data.get(), params_.cameras[k], rendered);
      cv::Mat picture(render_height(), render_width(), CV_8UC3, rendered.data());
      if (!params_.crop.empty()) {
        picture =
            picture(cv::Rect(params_.crop[0], params_.crop[1], params_.crop[2], params_.crop[3]));
      }
      CameraImage& view = views[k];
      view.camera = params_.cameras[k];
      view.width = params_.width;
      view.height = params_.height;
      view.pixels.resize(static_cast<std::size_t>(params_.width) * params_.height * 3);
      cv::Mat out(params_.height, params_.width, CV_8UC3, view.pixels.data());
      if (picture.cols == params_.width && picture.rows == params_.height) {
        picture.copyTo(out);
      } else {
        cv::resize(picture, out, out.size(), 0, 0, cv::INTER_AREA);
      }
      if (params_.order == "bgr") cv::cvtColor(out, out, cv::COLOR_RGB2BGR);
    }
  }
}

}  // namespace ohprl
