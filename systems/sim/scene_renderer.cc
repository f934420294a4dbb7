#include "systems/sim/scene_renderer.h"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>

#include "engine/core/errors.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl {

struct SceneRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's colour buffer
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext render;
};

SceneRenderer::SceneRenderer(const mjModel* model, int width, int height)
    : model_(model), width_(width), height_(height), gl_(std::make_unique<Gl>()) {
  install_mujoco_handlers();
  if (width > model->vis.global.offwidth || height > model->vis.global.offheight) {
    throw std::invalid_argument(
        "the scene's offscreen buffer (<visual><global offwidth, "
        "offheight>) is smaller than " +
        std::to_string(width) + "x" + std::to_string(height));
  }
  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl_->context == nullptr) throw RuntimeError("OSMesa could not create a GL context");
  gl_->buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  mjv_defaultScene(&gl_->scene);
  mjv_defaultCamera(&gl_->camera);
  mjv_defaultOption(&gl_->option);
  mjr_defaultContext(&gl_->render);
  try {
    make_current();
    mjv_makeScene(model, &gl_->scene, 2000);
    mjr_makeContext(model, &gl_->render, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &gl_->render);
  } catch (...) {
    release();
    throw;
  }
}

SceneRenderer::~SceneRenderer() {
  release();
}

void SceneRenderer::make_current() {
  if (!OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw RuntimeError("OSMesa could not make its GL context current");
  }
}

void SceneRenderer::release() noexcept {
  // the free functions need this renderer's context current (several renderers may exist)
  OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_);
  mjr_freeContext(&gl_->render);
  mjv_freeScene(&gl_->scene);
  OSMesaDestroyContext(gl_->context);
}

void SceneRenderer::set_shadows(bool on) noexcept {
  gl_->scene.flags[mjRND_SHADOW] = on ? 1 : 0;
}

void SceneRenderer::render(const mjData* data, const std::string& camera,
                           std::vector<unsigned char>& rgb) {
  render(data, camera, width_, height_, rgb);
}

void SceneRenderer::render(const mjData* data, const std::string& camera, int width, int height,
                           std::vector<unsigned char>& rgb) {
  if (width < 1 || height < 1 || width > width_ || height > height_) {
    throw std::invalid_argument("a " + std::to_string(width) + "x" + std::to_string(height) +
                                " picture from a renderer of at most " + std::to_string(width_) +
                                "x" + std::to_string(height_));
  }
  const int id = mj_name2id(model_, mjOBJ_CAMERA, camera.c_str());
  if (id < 0) throw std::invalid_argument("the scene has no camera named '" + camera + "'");
  make_current();
  gl_->camera.type = mjCAMERA_FIXED;
  gl_->camera.fixedcamid = id;
  mjv_updateScene(model_, const_cast<mjData*>(data), &gl_->option, nullptr, &gl_->camera, mjCAT_ALL,
                  &gl_->scene);
  const mjrRect viewport = {0, 0, width, height};
  mjr_render(viewport, &gl_->scene, &gl_->render);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  flipped_.resize(row * static_cast<std::size_t>(height));
  mjr_readPixels(flipped_.data(), nullptr, viewport, &gl_->render);
  rgb.resize(flipped_.size());
  for (int y = 0; y < height; ++y) {  // GL rows are bottom-up
    std::memcpy(&rgb[static_cast<std::size_t>(y) * row],
                &flipped_[static_cast<std::size_t>(height - 1 - y) * row], row);
  }
}

}  // namespace ohprl
