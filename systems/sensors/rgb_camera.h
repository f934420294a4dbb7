// @system rgb_camera
// Renders the scene's named cameras for every entity after each step (MuJoCo's renderer on
// OSMesa, scene_renderer.h), then crops, resizes and orders the colours with OpenCV: the
// images a vision policy and an image reward classifier see (issue 19), as the paper's three
// views (wrist, front, side). Rendering is at render_width x render_height (at most the scene's
// offscreen buffer), the crop [x, y, w, h] in those pixels (empty: all of it), then resized to
// width x height by pixel area. A camera listed in per_camera has its own sizes and crop: a closer
// look where the task's detail is small (the fingertips view of a button's travel), without
// paying for it in every view. Shadows are off unless asked for: a software GL's shadow pass
// costs several times the picture.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/camera.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class SceneRenderer;

/// The renderer an rgb_camera system draws with (one GL context), made in its prepare(), and
/// the picture it draws into (kept, so that a step allocates nothing).
struct CameraRenderer {
  OHPRL_RESOURCE(CameraRenderer);
  std::shared_ptr<SceneRenderer> renderer;
  std::vector<unsigned char> picture;
};

class RgbCamera final
    : public TypedSystem<Phase::observe, const MujocoScene, const SimState, CameraImages,
                         CameraRenderer, Created<CameraRenderer>, Created<CameraLayout>> {
 public:
  /// One camera's picture: rendered size, crop, and the image's size.
  struct Picture {
    std::string camera;
    int width = 0;          // 0: the system's
    int height = 0;         // 0: the system's
    int render_width = 0;   // 0: its own width if it sets one, else the system's render_width
    int render_height = 0;  // 0: its own height if it sets one, else the system's render_height
    std::vector<int> crop;  // empty: the system's crop (only at the system's render size)
    template <class V>
    void visit(V& v) {
      v("camera", camera, Spec("the camera these settings are for (one of cameras)").required());
      v("width", width, Spec("its image width, pixels (0: the system's width)").range(0, 4096));
      v("height", height, Spec("its image height, pixels (0: the system's height)").range(0, 4096));
      v("render_width", render_width,
        Spec("its rendered width, pixels (0: its width if set, else the system's render_width)")
            .range(0, 4096));
      v("render_height", render_height,
        Spec("its rendered height, pixels (0: its height if set, else the system's "
             "render_height)")
            .range(0, 4096));
      v("crop", crop,
        Spec("x, y, w, h of its rendered picture kept; empty: the system's crop, which needs "
             "the system's render size"));
    }
  };
  struct Params {
    std::vector<std::string> cameras = {"wrist", "front", "side"};
    int width = 128;
    int height = 128;
    int render_width = 0;   // 0: width
    int render_height = 0;  // 0: height
    std::vector<int> crop;  // x, y, w, h in rendered pixels; empty: the whole picture
    std::vector<Picture> per_camera;
    std::string order = "rgb";
    bool shadows = false;
    template <class V>
    void visit(V& v) {
      v("cameras", cameras, Spec("the scene's camera names, in the order the images are kept"));
      v("width", width, Spec("image width after crop and resize, pixels").range(1, 4096));
      v("height", height, Spec("image height after crop and resize, pixels").range(1, 4096));
      v("render_width", render_width,
        Spec("rendered width, pixels (0: width; at most the scene's offwidth)").range(0, 4096));
      v("render_height", render_height,
        Spec("rendered height, pixels (0: height; at most the scene's offheight)").range(0, 4096));
      v("crop", crop, Spec("x, y, w, h of the rendered picture kept; empty: all"));
      v("per_camera", per_camera,
        Spec("cameras with their own sizes or crop: {camera, width, height, render_width, "
             "render_height, crop}; the others take the settings above"));
      v("order", order, Spec("colour order of the pixels").one_of({"rgb", "bgr"}));
      v("shadows", shadows, Spec("draw shadows (slow on a software GL)"));
    }
  };
  explicit RgbCamera(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  // a camera's settings with the system's filled in
  struct CameraSettings {
    std::string camera;
    int width = 0, height = 0, render_width = 0, render_height = 0;
    std::vector<int> crop;
  };
  Params params_;
  std::vector<CameraSettings> views_;  // in cameras' order
};

}  // namespace ohprl
