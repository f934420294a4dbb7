// The viewer's window: a GLFW window with MuJoCo's renderer, a camera the mouse moves (left drag
// turns, right drag pans, wheel zooms; the scene's front camera until then), the run's frames.
#pragma once

#include <bitset>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sessions/region_boxes.h"
#include "sessions/viewer_protocol.h"

struct GLFWwindow;

namespace ohprl::viewer {

class ViewerWindow {
 public:
  /// Loads the model and opens the window; throws std::runtime_error saying why it cannot.
  ViewerWindow(const std::string& model_path, const std::string& title);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  /// Async-signal-safe: the window closes at its next loop, as by its close button.
  static void request_close() noexcept;
  /// Until the window is closed (0) or the run hangs up (0).
  int run(Channel& channel);

 private:
  void handle(const Message& message, Channel& channel);
  void render();
  void add_region_geoms();
  void save_screenshot(const std::string& path);
  void free_the_camera();
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  static void on_move(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  GLFWwindow* window_ = nullptr;
  mjvScene scene_{};
  mjvCamera camera_{};
  mjvOption option_{};
  mjrContext context_{};
  Frame frame_;
  std::vector<RegionBox> boxes_;  // the unsafe region, merged
  std::bitset<kKeyCount> keys_;
  bool keys_changed_ = false;
  bool dirty_ = true;  // a new frame or region, the camera moved, the window exposed: draw
  bool dragging_left_ = false, dragging_right_ = false;
  double last_x_ = 0, last_y_ = 0;
};

}  // namespace ohprl::viewer
