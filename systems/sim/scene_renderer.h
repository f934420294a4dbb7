// Offscreen rendering of a MuJoCo scene without a display: an OSMesa (software GL) context, the
// model's render context and one camera. MuJoCo 2.2.2 links no GL library and finds
// OSMesaGetProcAddress in the process, so this library must be the only GL one linked (EGL and
// OSMesa together make mjr_makeContext fail; see the simulation notes).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace ohprl {

class SceneRenderer {
 public:
  /// width and height (the largest picture it draws) must not exceed the scene's <visual><global
  /// offwidth offheight>.
  SceneRenderer(const mjModel* model, int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  /// Shadows on or off (on by default, as MuJoCo draws them).
  void set_shadows(bool on) noexcept;

  /// RGB pixels, rows top to bottom, from the named fixed camera. Throws std::invalid_argument
  /// for an unknown camera.
  void render(const mjData* data, const std::string& camera, std::vector<unsigned char>& rgb);
  /// The same, drawn at width x height, at most the renderer's own size (a camera system's
  /// cameras may each have their own picture size).
  void render(const mjData* data, const std::string& camera, int width, int height,
              std::vector<unsigned char>& rgb);

 private:
  struct Gl;
  void make_current();
  void release() noexcept;
  const mjModel* model_;
  int width_;
  int height_;
  std::unique_ptr<Gl> gl_;
  std::vector<unsigned char> flipped_;
};

}  // namespace ohprl
