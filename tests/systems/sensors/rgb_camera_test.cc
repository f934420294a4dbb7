// The camera system on a task scene: three views of the asked size, the crop and resize as
// OpenCV does them on the renderer's own picture, the colour order, images that follow the arm,
// a camera with its own sizes and crop, and clear errors for a camera the scene lacks, a crop
// outside the picture, per-camera settings for no camera or twice, and a picture larger than the
// scene's offscreen buffer.
#include "systems/sensors/rgb_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "components/camera.h"
#include "systems/sim/scene_renderer.h"
#include "tests/systems/tasks/scene_fixture.h"

namespace ohprl::testing {
namespace {

constexpr const char* kScene = "tasks/press_bell.xml";

cv::Mat as_mat(const CameraImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}

double mean_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0] + cv::mean(d)[1] + cv::mean(d)[2];
}

TEST(RgbCamera, ThreeViewsCroppedAndResizedAsOpenCvDoesOnTheRenderersPicture) {
  RgbCamera::Params p;
  p.width = 64;
  p.height = 48;
  p.render_width = 320;
  p.render_height = 240;
  p.crop = {40, 0, 240, 180};
  auto h = harness_on_scene<RgbCamera>(kScene, p);
  h->run();
  const std::vector<CameraImage>& views = h->component<CameraImages>(0).views;
  ASSERT_EQ(views.size(), 3u);
  EXPECT_EQ(views[0].camera, "wrist");
  EXPECT_EQ(views[2].camera, "side");
  for (const CameraImage& v : views) {
    EXPECT_EQ(v.width, 64);
    EXPECT_EQ(v.height, 48);
    EXPECT_EQ(v.pixels.size(), 64u * 48u * 3u);
  }
  // the front view, drawn again by a renderer of its own and cut down by hand
  const mjModel* m = h->resource<MujocoScene>().model.get();
  SceneRenderer renderer(m, 320, 240);
  renderer.set_shadows(false);
  std::vector<unsigned char> rgb;
  renderer.render(h->component<SimState>(0).data.get(), "front", rgb);
  cv::Mat full(240, 320, CV_8UC3, rgb.data()), expected;
  cv::resize(full(cv::Rect(40, 0, 240, 180)), expected, cv::Size(64, 48), 0, 0, cv::INTER_AREA);
  EXPECT_EQ(mean_difference(as_mat(views[1]), expected), 0.0);
  // the three views are three different pictures
  EXPECT_GT(mean_difference(as_mat(views[0]), as_mat(views[1])), 20.0);
  EXPECT_GT(mean_difference(as_mat(views[1]), as_mat(views[2])), 20.0);
}

TEST(RgbCamera, BgrOrderSwapsTheChannelsAndTheImagesFollowTheArm) {
  RgbCamera::Params rgb_params;
  rgb_params.cameras = {"wrist", "front"};
  rgb_params.width = rgb_params.height = 32;
  RgbCamera::Params bgr_params = rgb_params;
  bgr_params.order = "bgr";
  auto rgb = harness_on_scene<RgbCamera>(kScene, rgb_params);
  auto bgr = harness_on_scene<RgbCamera>(kScene, bgr_params);
  rgb->run();
  bgr->run();
  cv::Mat swapped;
  cv::cvtColor(as_mat(rgb->component<CameraImages>(0).views[1]), swapped, cv::COLOR_RGB2BGR);
  EXPECT_EQ(mean_difference(swapped, as_mat(bgr->component<CameraImages>(0).views[1])), 0.0);

  const cv::Mat wrist_before = as_mat(rgb->component<CameraImages>(0).views[0]).clone();
  const cv::Mat front_before = as_mat(rgb->component<CameraImages>(0).views[1]).clone();
  mjData* d = rgb->component<SimState>(0).data.get();
  const RobotIndex& r = rgb->resource<MujocoScene>().robot;
  d->qpos[r.qpos[0]] += 0.6;  // the arm turns about its base
  mj_forward(rgb->resource<MujocoScene>().model.get(), d);
  rgb->run();
  EXPECT_GT(mean_difference(as_mat(rgb->component<CameraImages>(0).views[0]), wrist_before), 10.0);
  EXPECT_GT(mean_difference(as_mat(rgb->component<CameraImages>(0).views[1]), front_before), 1.0);
}

TEST(RgbCamera, TheFingertipsCameraSeesTheTcpAndTheWristCameraDoesNot) {
  // the image classifier's view of a contact: the TCP 8.7 cm from the fingertips camera and
  // near its optical axis (it aims a little below, at the button under the fingertips); outside
  // the wrist camera's picture (fovy 60: 30 degrees from its axis at most)
  auto h = harness_on_scene<RgbCamera>(kScene, {});
  const mjModel* m = h->resource<MujocoScene>().model.get();
  const mjData* d = h->component<SimState>(0).data.get();
  const int tcp = mj_name2id(m, mjOBJ_SITE, "tcp");
  const auto angle_to_tcp = [&](const char* camera) {
    const int c = mj_name2id(m, mjOBJ_CAMERA, camera);
    const double* p = d->cam_xpos + 3 * c;
    const double* x = d->cam_xmat + 9 * c;  // rows: the camera's x, y, z axes in the world
    const double to[3] = {d->site_xpos[3 * tcp] - p[0], d->site_xpos[3 * tcp + 1] - p[1],
                          d->site_xpos[3 * tcp + 2] - p[2]};
    const double distance = std::sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
    // MuJoCo's camera looks along its -z axis (column 2 of cam_xmat)
    const double along = -(to[0] * x[2] + to[1] * x[5] + to[2] * x[8]) / distance;
    return std::pair{std::acos(std::min(1.0, along)) * 180.0 / M_PI, distance};
  };
  const auto [fingertips, distance] = angle_to_tcp("fingertips");
  EXPECT_LT(fingertips, 4.0);
  EXPECT_NEAR(distance, 0.087, 0.002);
  EXPECT_GT(angle_to_tcp("wrist").first, 30.0);
  // and in its picture: the dark fingertips at the centre, where the wrist view shows the table
  RgbCamera::Params p;
  p.cameras = {"fingertips", "wrist"};
  p.width = p.height = 64;
  auto pictures = harness_on_scene<RgbCamera>(kScene, p);
  pictures->run();
  const auto centre_brightness = [&](std::size_t view) {
    const cv::Mat image = as_mat(pictures->component<CameraImages>(0).views[view]);
    const cv::Scalar mean = cv::mean(image(cv::Rect(28, 28, 8, 8)));
    return (mean[0] + mean[1] + mean[2]) / 3;
  };
  EXPECT_GT(centre_brightness(1), 100.0);
  EXPECT_LT(centre_brightness(0), centre_brightness(1) / 2);
}

TEST(RgbCamera, ACameraWithItsOwnSizesAndCropIsDrawnAtThemAndTheOthersAtTheSystems) {
  // the fingertips view at twice the pixels, its centre kept; wrist and front as the system's
  RgbCamera::Params p;
  p.cameras = {"wrist", "fingertips", "front"};
  p.width = p.height = 32;
  p.per_camera = {{"fingertips", 48, 40, 128, 96, {32, 16, 64, 48}}};
  auto h = harness_on_scene<RgbCamera>(kScene, p);
  h->run();
  const std::vector<CameraImage>& views = h->component<CameraImages>(0).views;
  ASSERT_EQ(views.size(), 3u);
  EXPECT_EQ(views[0].width, 32);
  EXPECT_EQ(views[1].camera, "fingertips");
  EXPECT_EQ(views[1].width, 48);
  EXPECT_EQ(views[1].height, 40);
  EXPECT_EQ(views[1].pixels.size(), 48u * 40u * 3u);
  EXPECT_EQ(views[2].height, 32);
  const CameraLayout& layout = h->resource<CameraLayout>();
  ASSERT_EQ(layout.views.size(), 3u);
  EXPECT_EQ(layout.find("fingertips")->width, 48);
  EXPECT_EQ(layout.find("front")->width, 32);
  EXPECT_EQ(layout.find("side"), nullptr);

  // each view as a renderer of its own size draws it, cut down by hand
  const mjModel* m = h->resource<MujocoScene>().model.get();
  const mjData* d = h->component<SimState>(0).data.get();
  const auto drawn = [&](const char* camera, int width, int height) {
    SceneRenderer renderer(m, width, height);
    renderer.set_shadows(false);
    std::vector<unsigned char> rgb;
    renderer.render(d, camera, rgb);
    return cv::Mat(height, width, CV_8UC3, rgb.data()).clone();
  };
  cv::Mat fingertips;
  cv::resize(drawn("fingertips", 128, 96)(cv::Rect(32, 16, 64, 48)), fingertips, cv::Size(48, 40),
             0, 0, cv::INTER_AREA);
  EXPECT_EQ(mean_difference(as_mat(views[1]), fingertips), 0.0);
  EXPECT_EQ(mean_difference(as_mat(views[2]), drawn("front", 32, 32)), 0.0);
  EXPECT_EQ(mean_difference(as_mat(views[0]), drawn("wrist", 32, 32)), 0.0);

  // a size alone renders at that size
  RgbCamera::Params sized;
  sized.cameras = {"front"};
  sized.per_camera = {{"front", 40, 24, 0, 0, {}}};
  auto s = harness_on_scene<RgbCamera>(kScene, sized);
  s->run();
  EXPECT_EQ(mean_difference(as_mat(s->component<CameraImages>(0).views[0]), drawn("front", 40, 24)),
            0.0);

  // a renderer draws at most its own size
  SceneRenderer small(m, 32, 32);
  std::vector<unsigned char> rgb;
  EXPECT_THROW(small.render(d, "front", 64, 32, rgb), std::invalid_argument);
}

TEST(RgbCamera, RefusesAMissingCameraABadCropAndAPictureLargerThanTheBuffer) {
  RgbCamera::Params missing;
  missing.cameras = {"front", "ceiling"};
  try {
    auto h = harness_on_scene<RgbCamera>(kScene, missing);
    FAIL() << "a camera the scene lacks was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("'ceiling'"), std::string::npos) << e.what();
  }
  RgbCamera::Params crop;
  crop.crop = {100, 0, 64, 64};  // past the 128-pixel width
  EXPECT_THROW(RgbCamera{crop}, std::invalid_argument);
  const auto error_of = [](const RgbCamera::Params& p) -> std::string {
    try {
      RgbCamera camera(p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  RgbCamera::Params own;
  own.per_camera = {{"ceiling", 64, 64, 0, 0, {}}};
  EXPECT_NE(error_of(own).find("per_camera[0].camera: 'ceiling' is not one of cameras"),
            std::string::npos)
      << error_of(own);
  own.per_camera = {{"front", 64, 64, 0, 0, {}}, {"front", 32, 32, 0, 0, {}}};
  EXPECT_NE(error_of(own).find("per_camera[1].camera: 'front' is listed twice"), std::string::npos)
      << error_of(own);
  own.per_camera = {{"side", 64, 64, 0, 0, {0, 0, 80, 64}}};  // past its own 64 pixels
  EXPECT_NE(error_of(own).find("per_camera[0].crop: give x, y, w, h inside the rendered 64x64"),
            std::string::npos)
      << error_of(own);
  own.crop = {0, 0, 40, 40};  // the system's, in its 128x128 picture: not for side's 64x64
  own.per_camera = {{"side", 64, 64, 0, 0, {}}};
  EXPECT_NE(error_of(own).find("per_camera[0].crop: the system's crop is for its 128x128 picture; "
                               "give side its own for 64x64 ([0, 0, 64, 64] keeps all of it)"),
            std::string::npos)
      << error_of(own);
  own.per_camera = {{"side", 32, 32, 128, 128, {}}};  // at the system's render size it is taken
  EXPECT_EQ(error_of(own), "no error");
  RgbCamera::Params large;
  large.width = 1024;
  large.height = 768;
  try {
    auto h = harness_on_scene<RgbCamera>(kScene, large);
    FAIL() << "a picture larger than the offscreen buffer was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("offscreen buffer"), std::string::npos) << e.what();
  }
  RgbCamera::Params one_large;  // one camera's own render size past the buffer
  one_large.per_camera = {{"side", 64, 64, 2048, 2048, {}}};
  try {
    auto h = harness_on_scene<RgbCamera>(kScene, one_large);
    FAIL() << "a camera's picture larger than the offscreen buffer was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("camera side: render_width x render_height 2048x2048"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ohprl::testing
