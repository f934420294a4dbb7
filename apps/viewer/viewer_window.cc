#include "apps/viewer/viewer_window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace ohprl::viewer {
namespace {

constexpr int kWidth = 640, kHeight = 480;  // the scenes' offscreen size: a screenshot compares
constexpr int kMaxRegionBoxes = 20000;
// the unsafe region is drawn in 2 cm cells: each box costs a software GL about 50 us a frame,
// and a table's inflated obstacle at the map's 1 cm is some 500 boxes even merged
constexpr double kRegionDisplayCell = 0.02;
// drawn at most 30 times a second (the run sends its frames at most at its control rate)
constexpr auto kFrameInterval = std::chrono::milliseconds(33);

static_assert(GLFW_KEY_LAST + 1 == kKeyCount, "keyboard.h numbers keys as GLFW does");
static_assert(GLFW_KEY_UP == 265 && GLFW_KEY_SPACE == 32 && GLFW_KEY_A == 65 &&
                  GLFW_KEY_LEFT_SHIFT == 340 && GLFW_KEY_KP_0 == 320,
              "keyboard.cc's key table is GLFW's");

volatile std::sig_atomic_t close_requested = 0;
std::string glfw_error;
void on_glfw_error(int /*code*/, const char* text) {
  glfw_error = text;
}

void on_mujoco_error(const char* text) {
  std::fprintf(stderr, "ohprl-viewer: MuJoCo: %s\n", text);
  std::exit(1);  // not MuJoCo's default, which waits for Enter
}

ViewerWindow* owner(GLFWwindow* w) {
  return static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w));
}

}  // namespace

ViewerWindow::ViewerWindow(const std::string& model_path, const std::string& title) {
  mju_user_error = on_mujoco_error;
  model_ = mj_loadModel(model_path.c_str(), nullptr);
  if (model_ == nullptr) throw std::runtime_error("cannot load the model '" + model_path + "'");
  data_ = mj_makeData(model_);
  glfwSetErrorCallback(on_glfw_error);
  const char* display = std::getenv("DISPLAY");
  if (glfwInit() != GLFW_TRUE) {
    throw std::runtime_error(std::string("cannot open a window on the X display '") +
                             (display ? display : "") + "' named by DISPLAY (GLFW: " + glfw_error +
                             ")");
  }
  glfwWindowHint(GLFW_SAMPLES, 0);  // software GL: multisampling would cost the run a core
  window_ = glfwCreateWindow(kWidth, kHeight, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    glfwTerminate();
    throw std::runtime_error("GLFW could not create an OpenGL window: " + glfw_error);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // never wait for a vertical blank: the loop paces itself
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_, &scene_, 2000 + kMaxRegionBoxes);
  mjr_makeContext(model_, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_WINDOW, &context_);
  const int front = mj_name2id(model_, mjOBJ_CAMERA, "front");
  if (front >= 0) {
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = front;
  } else {
    mjv_defaultFreeCamera(model_, &camera_);
  }
  mj_forward(model_, data_);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, on_key);
  glfwSetMouseButtonCallback(window_, on_button);
  glfwSetCursorPosCallback(window_, on_move);
  glfwSetScrollCallback(window_, on_scroll);
  glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
    if (focused == GLFW_FALSE && owner(w)->keys_.any()) {  // a key released elsewhere: let go
      owner(w)->keys_.reset();
      owner(w)->keys_changed_ = true;
    }
  });
  glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { owner(w)->dirty_ = true; });
}

ViewerWindow::~ViewerWindow() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  if (window_) glfwDestroyWindow(window_);
  // no glfwTerminate(): it unloads Mesa's driver, whose few leftover allocations would then be
  // reported by LeakSanitizer from an unknown module (scripts/lsan.supp names the driver)
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void ViewerWindow::on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
  if (key < 0 || key >= kKeyCount || action == GLFW_REPEAT) return;
  owner(w)->keys_[static_cast<std::size_t>(key)] = action == GLFW_PRESS;
  owner(w)->keys_changed_ = true;
}

void ViewerWindow::on_button(GLFWwindow* w, int button, int action, int /*mods*/) {
  ViewerWindow& v = *owner(w);
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) v.dragging_left_ = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) v.dragging_right_ = down;
  glfwGetCursorPos(w, &v.last_x_, &v.last_y_);
}

void ViewerWindow::on_move(GLFWwindow* w, double x, double y) {
  ViewerWindow& v = *owner(w);
  if (!v.dragging_left_ && !v.dragging_right_) return;
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  const double dx = x - v.last_x_, dy = y - v.last_y_;
  v.last_x_ = x;
  v.last_y_ = y;
  if (height <= 0) return;
  v.free_the_camera();
  const int action = v.dragging_left_ ? mjMOUSE_ROTATE_V : mjMOUSE_MOVE_V;
  mjv_moveCamera(v.model_, action, dx / height, dy / height, &v.scene_, &v.camera_);
  v.dirty_ = true;
}

void ViewerWindow::on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
  ViewerWindow& v = *owner(w);
  v.free_the_camera();
  mjv_moveCamera(v.model_, mjMOUSE_ZOOM, 0, -0.05 * dy, &v.scene_, &v.camera_);
  v.dirty_ = true;
}

// the first mouse move turns the fixed front camera into a free one at the same place, looking
// at the same point, so that the view does not jump
void ViewerWindow::free_the_camera() {
  if (camera_.type == mjCAMERA_FREE) return;
  const mjvGLCamera& gl = scene_.camera[0];
  const double fz = gl.forward[2];
  const double distance = fz < -0.05 ? std::min(3.0, (gl.pos[2] - 0.1) / -fz) : 1.5;
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = gl.pos[i] + distance * gl.forward[i];
  camera_.distance = distance;
  camera_.azimuth = std::atan2(gl.forward[1], gl.forward[0]) * 180.0 / M_PI;
  camera_.elevation = std::asin(std::clamp(static_cast<double>(fz), -1.0, 1.0)) * 180.0 / M_PI;
}

void ViewerWindow::handle(const Message& message, Channel& channel) {
  switch (message.type) {
    case MessageType::frame: {
      Frame f = decode_frame(message.payload);
      if (f.qpos.size() != static_cast<std::size_t>(model_->nq) ||
          f.mocap.size() != static_cast<std::size_t>(7 * model_->nmocap)) {
        throw std::runtime_error("a frame of " + std::to_string(f.qpos.size()) +
                                 " joint positions for a model with " + std::to_string(model_->nq));
      }
      frame_ = std::move(f);
      dirty_ = true;
      break;
    }
    case MessageType::region: {
      boxes_ = merge_cells(decode_region(message.payload), kRegionDisplayCell);
      dirty_ = true;
      break;
    }
    case MessageType::screenshot: {
      std::string error;
      try {
        save_screenshot(payload_text(message.payload));
      } catch (const std::exception& e) {
        error = e.what();
      }
      channel.send(MessageType::screenshot_done, text_payload(error));
      channel.flush(1000);
      break;
    }
    default:
      break;  // nothing else is sent to the window
  }
}

void ViewerWindow::add_region_geoms() {
  const float keep_out[4] = {0.9f, 0.1f, 0.1f, 0.22f};
  const float obstacle[4] = {1.0f, 0.55f, 0.0f, 0.12f};
  for (const RegionBox& box : boxes_) {
    if (scene_.ngeom >= scene_.maxgeom) break;
    mjvGeom* g = scene_.geoms + scene_.ngeom++;
    mjv_initGeom(g, mjGEOM_BOX, box.half_size.data(), box.centre.data(), nullptr,
                 box.label >= Region::kFirstKeepOut ? keep_out : obstacle);
    g->category = mjCAT_DECOR;
  }
}

void ViewerWindow::render() {
  if (!frame_.qpos.empty()) {
    mju_copy(data_->qpos, frame_.qpos.data(), model_->nq);
    for (int b = 0; b < model_->nmocap; ++b) {
      mju_copy(data_->mocap_pos + 3 * b, &frame_.mocap[7 * b], 3);
      mju_copy(data_->mocap_quat + 4 * b, &frame_.mocap[7 * b + 3], 4);
    }
    // positions only: what the picture needs, not the dynamics
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_camlight(model_, data_);
  }
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  const mjrRect viewport = {0, 0, width, height};
  mjv_updateScene(model_, data_, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  add_region_geoms();
  mjr_render(viewport, &scene_, &context_);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, frame_.status.c_str(),
              frame_.status_values.c_str(), &context_);
  if (frame_.takeover) mjr_text(mjFONT_BIG, "OPERATOR", &context_, 0.78f, 0.93f, 1.0f, 0.2f, 0.2f);
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, viewport,
              "turn: left drag  pan: right drag  zoom: wheel", nullptr, &context_);
}

void ViewerWindow::save_screenshot(const std::string& path) {
  render();
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, {0, 0, width, height}, &context_);
  cv::Mat up(height, width, CV_8UC3, rgb.data());
  cv::Mat flipped, bgr;
  cv::flip(up, flipped, 0);  // GL rows are bottom-up
  cv::cvtColor(flipped, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(path, bgr)) throw std::runtime_error("cannot write '" + path + "'");
  glfwSwapBuffers(window_);
}

void ViewerWindow::request_close() noexcept {
  close_requested = 1;
}

int ViewerWindow::run(Channel& channel) {
  auto last_draw = std::chrono::steady_clock::now() - kFrameInterval;
  while (glfwWindowShouldClose(window_) == GLFW_FALSE) {
    glfwPollEvents();
    if (close_requested != 0) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    if (keys_changed_) {
      channel.send(MessageType::keys, encode(keys_));
      keys_changed_ = false;
    }
    // wait briefly for the run, then take everything that came
    for (auto m = channel.receive(10); m; m = channel.receive(0)) handle(*m, channel);
    if (channel.closed()) return 0;  // the run ended
    const auto now = std::chrono::steady_clock::now();
    if (dirty_ && now - last_draw >= kFrameInterval) {
      render();
      glfwSwapBuffers(window_);
      dirty_ = false;
      last_draw = now;
    }
  }
  return 0;  // closed by the person: the hang-up tells the run
}

}  // namespace ohprl::viewer
