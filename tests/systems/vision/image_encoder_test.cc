// The image_encoder system on synthetic camera images: ohprl's own encoder and the same encoder
// exported to ONNX and run by OpenCV's dnn module give the six-loop reference's features (to
// 1e-4); an ONNX network ending in a feature map is pooled by mean or spatial softmax; the layout
// names the cameras and the encoder's id, and the observation builder lays image features out under
// those names; a vision observation refuses object state; the reward source `images` copies the
// cameras chosen, or encodes them with an encoder of its own; mismatching sizes, colour orders,
// cameras and files are clear errors.
#include "systems/vision/image_encoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "components/arm.h"
#include "components/camera.h"
#include "components/reward.h"
#include "engine/nn/onnx_writer.h"
#include "engine/testing/system_harness.h"
#include "systems/reward/reward_features.h"
#include "systems/sensors/observation_builder.h"
#include "tests/engine/nn/encoder_reference.h"

namespace ohprl::testing {
namespace {

namespace fs = std::filesystem;

class ImageEncoderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ohprl-image-encoder-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // a harness for the system with two 20x16 cameras of seeded random images, `entities` of them
  std::unique_ptr<SystemHarness> harness(ImageEncoder::Params p, std::size_t entities = 2,
                                         int width = 16, int height = 20,
                                         const std::string& order = "rgb") {
    return harness_of(std::move(p), {{"wrist", width, height}, {"front", width, height}}, entities,
                      order);
  }
  // the same with the cameras and sizes given
  std::unique_ptr<SystemHarness> harness_of(ImageEncoder::Params p,
                                            const std::vector<CameraLayout::View>& cameras,
                                            std::size_t entities = 2,
                                            const std::string& order = "rgb") {
    auto h = std::make_unique<SystemHarness>(
        std::make_shared<const ImageEncoder>(std::move(p)), entities, 0, "encoder", [=](World& w) {
          w.emplace_resource<CameraLayout>() = {cameras, order};
          // before prepare: the first observation is encoded right after it
          w.add_component<CameraImages>();
          for (std::size_t e = 0; e < entities; ++e) {
            std::vector<CameraImage>& views = w.components<CameraImages>()[e].views;
            views.resize(cameras.size());
            for (std::size_t k = 0; k < cameras.size(); ++k) {
              const CameraLayout::View& c = cameras[k];
              views[k] = {c.camera, c.width, c.height,
                          random_image(c.height, c.width, 100 + 10 * e + k)};
            }
          }
        });
    return h;
  }
  fs::path dir_;
};

// One seeded convolution (4 filters, 3x3, ReLU) on 20x16 images, written to `file` as an ONNX
// network that ends in its feature maps; with any_size its input and output shapes are free.
nn::ConvEncoder write_conv_only_onnx(const std::string& file, bool any_size) {
  nn::ConvEncoderSpec spec;
  spec.name = "conv_only";
  spec.height = 20;
  spec.width = 16;
  spec.layers = {{4, 3, 1, 1, true}};
  nn::ConvEncoder conv(spec);
  RandomStream rng(5);
  conv.initialize(rng);
  nn::OnnxGraph graph = nn::encoder_onnx_graph(conv);
  graph.nodes.resize(2);  // Conv, Relu
  if (any_size) graph.inputs[0].dims = {-1, 3, -1, -1};
  graph.outputs = {{"conv0.relu", any_size ? std::vector<std::int64_t>{-1, 4, -1, -1}
                                           : std::vector<std::int64_t>{-1, 4, 20, 16}}};
  graph.initializers.resize(2);
  nn::write_onnx(file, graph);
  return conv;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(ImageEncoderTest, OwnAndOnnxEncodersGiveTheReferenceFeatures) {
  const nn::ConvEncoder encoder = small_encoder();
  encoder.save(path("small.safetensors"));
  nn::write_onnx(path("small.onnx"), nn::encoder_onnx_graph(encoder));

  ImageEncoder::Params own;
  own.encoder = path("small.safetensors");
  ImageEncoder::Params onnx;
  onnx.encoder = path("small.onnx");
  const auto& s = encoder.spec();
  onnx.mean = {s.mean[0], s.mean[1], s.mean[2]};
  onnx.std = {s.deviation[0], s.deviation[1], s.deviation[2]};
  auto a = harness(own), b = harness(onnx);
  a->run();
  b->run();
  for (std::size_t e = 0; e < 2; ++e) {
    const std::vector<double>& native = a->component<ImageFeatures>(e).values;
    const std::vector<double>& dnn = b->component<ImageFeatures>(e).values;
    ASSERT_EQ(native.size(), 16u);  // 2 cameras x 2 x 4 keypoints
    ASSERT_EQ(dnn.size(), 16u);
    for (std::size_t k = 0; k < 2; ++k) {
      const std::vector<double> expected =
          reference_features(encoder, a->component<CameraImages>(e).views[k].pixels.data());
      for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_NEAR(native[8 * k + i], expected[i], 1e-4) << e << " " << k << " " << i;
        EXPECT_NEAR(dnn[8 * k + i], expected[i], 1e-4) << e << " " << k << " " << i;
      }
    }
  }
  // the two entities saw different images
  EXPECT_NE(a->component<ImageFeatures>(0).values, a->component<ImageFeatures>(1).values);

  const ImageFeatureLayout& layout = a->resource<ImageFeatureLayout>();
  EXPECT_EQ(layout.encoder, encoder.id());
  ASSERT_EQ(layout.cameras.size(), 2u);
  EXPECT_EQ(layout.feature_name(layout.cameras[1]), "image_front[" + encoder.id() + "]");
  EXPECT_EQ(b->resource<ImageFeatureLayout>().encoder.rfind("small@", 0), 0u);
  EXPECT_NE(b->resource<ImageFeatureLayout>().encoder, encoder.id());  // the file's checksum
}

TEST_F(ImageEncoderTest, GridCellMeansOfTheMapsFollowTheKeypointsUnderAnotherId) {
  // the small encoder's last maps are 10x8: a 3x3 grid has cells of 3 and 4 rows, 2 and 3 columns
  const nn::ConvEncoder encoder = small_encoder();
  encoder.save(path("small.safetensors"));
  ImageEncoder::Params p;
  p.encoder = path("small.safetensors");
  for (const int grid : {1, 3}) {
    p.map_grid = grid;
    auto h = harness(p);
    h->run();
    const std::size_t per_camera = 8 + 4 * grid * grid;  // 2 x 4 keypoints, 4 maps' cells
    for (std::size_t e = 0; e < 2; ++e) {
      const std::vector<double>& features = h->component<ImageFeatures>(e).values;
      ASSERT_EQ(features.size(), 2 * per_camera);
      for (std::size_t k = 0; k < 2; ++k) {
        const std::vector<double> expected =
            reference_features(encoder, h->component<CameraImages>(e).views[k].pixels.data(), grid);
        ASSERT_EQ(expected.size(), per_camera);
        for (std::size_t i = 0; i < per_camera; ++i) {
          EXPECT_NEAR(features[per_camera * k + i], expected[i], 1e-4)
              << grid << " " << e << " " << k << " " << i;
        }
      }
    }
    // "small@1a2b3c4d" becomes "small+grid3@1a2b3c4d": recorded keypoints alone are refused
    const std::string id = encoder.id();
    EXPECT_EQ(h->resource<ImageFeatureLayout>().encoder,
              "small+grid" + std::to_string(grid) + "@" + id.substr(id.find('@') + 1));
  }
  p.map_grid = 9;  // more cells than the maps' 8 columns
  EXPECT_NE(error_of([&] { harness(p); }).find("map_grid: 0 to 8"), std::string::npos);
  nn::write_onnx(path("small.onnx"), nn::encoder_onnx_graph(encoder));
  p.encoder = path("small.onnx");
  p.map_grid = 1;
  EXPECT_NE(error_of([&] { ImageEncoder e(p); }).find("map_grid is for ohprl's own encoder"),
            std::string::npos);
}

TEST_F(ImageEncoderTest, AnOnnxFeatureMapIsPooledByMeanOrSpatialSoftmaxAndTheChosenCamerasKept) {
  // one convolution, no softmax: [N, 4, H, W] out
  const nn::ConvEncoder conv = write_conv_only_onnx(path("conv.onnx"), false);
  const nn::ConvEncoderSpec& spec = conv.spec();
  ImageEncoder::Params p;
  p.encoder = path("conv.onnx");
  p.cameras = {"front"};
  p.mean = {spec.mean[0], spec.mean[1], spec.mean[2]};
  p.std = {spec.deviation[0], spec.deviation[1], spec.deviation[2]};
  auto h = harness(p, 1);
  h->run();
  const std::vector<double>& pooled = h->component<ImageFeatures>(0).values;
  ASSERT_EQ(pooled.size(), 4u);
  nn::Matrix<float> x(conv.inputs(), 1);
  conv.normalise(h->component<CameraImages>(0).views[1].pixels.data(), x, 0);  // front
  nn::Conv2dTape<float> tape;
  conv.layers()[0].forward(conv.parameters(), x, tape);
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(pooled[c], tape.output.col(0).segment(c * 320, 320).mean(), 1e-4) << c;
  }
  EXPECT_EQ(h->resource<ImageFeatureLayout>().cameras[0].view, 1u);

  // the same maps pooled to keypoints: the reference's spatial softmax of that one layer
  p.pool = "spatial_softmax";
  auto k = harness(p, 1);
  k->run();
  const std::vector<double>& keypoints = k->component<ImageFeatures>(0).values;
  const std::vector<double> expected =
      reference_features(conv, k->component<CameraImages>(0).views[1].pixels.data());
  ASSERT_EQ(keypoints.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(keypoints[i], expected[i], 1e-4) << i;
  EXPECT_NE(k->resource<ImageFeatureLayout>().encoder.find("+ssm@"), std::string::npos);
}

TEST_F(ImageEncoderTest, CamerasOfDifferentSizesAreEncodedAtTheirOwnSizeInTheLayoutsOrder) {
  // a size-free ONNX network (one convolution, mean-pooled) on wrist and side at 16x20 and front
  // at 24x28 between them: each camera's features are those of the convolution at its size
  const nn::ConvEncoder conv = write_conv_only_onnx(path("conv.onnx"), true);
  const nn::ConvEncoderSpec& spec = conv.spec();
  ImageEncoder::Params p;
  p.encoder = path("conv.onnx");
  p.mean = {spec.mean[0], spec.mean[1], spec.mean[2]};
  p.std = {spec.deviation[0], spec.deviation[1], spec.deviation[2]};
  auto h = harness_of(p, {{"wrist", 16, 20}, {"front", 24, 28}, {"side", 16, 20}});
  h->run();
  const auto pooled_by_hand = [&](const CameraImage& image) {
    nn::ConvEncoderSpec sized = spec;
    sized.width = image.width;
    sized.height = image.height;
    nn::ConvEncoder at_size(sized);
    at_size.parameters() = conv.parameters();
    nn::Matrix<float> x(at_size.inputs(), 1);
    at_size.normalise(image.pixels.data(), x, 0);
    nn::Conv2dTape<float> tape;
    at_size.layers()[0].forward(at_size.parameters(), x, tape);
    const long pixels = static_cast<long>(image.width) * image.height;
    std::vector<double> means;
    for (long c = 0; c < 4; ++c)
      means.push_back(tape.output.col(0).segment(c * pixels, pixels).mean());
    return means;
  };
  for (std::size_t e = 0; e < 2; ++e) {
    const std::vector<double>& features = h->component<ImageFeatures>(e).values;
    ASSERT_EQ(features.size(), 12u);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::vector<double> expected = pooled_by_hand(h->component<CameraImages>(e).views[k]);
      for (std::size_t c = 0; c < 4; ++c) {
        EXPECT_NEAR(features[4 * k + c], expected[c], 1e-4) << e << " " << k << " " << c;
      }
    }
  }
  const ImageFeatureLayout& layout = h->resource<ImageFeatureLayout>();
  ASSERT_EQ(layout.cameras.size(), 3u);
  EXPECT_EQ(layout.cameras[1].name, "front");
  EXPECT_EQ(layout.cameras[1].view, 1u);

  // ohprl's own encoder takes one size: the camera of another size is named
  const nn::ConvEncoder own = small_encoder();
  own.save(path("small.safetensors"));
  ImageEncoder::Params fixed;
  fixed.encoder = path("small.safetensors");
  const std::string refused = error_of([&] {
    harness_of(fixed, {{"wrist", 16, 20}, {"front", 24, 28}});
  });
  EXPECT_NE(refused.find("gives front at 24x28"), std::string::npos) << refused;
  fixed.cameras = {"wrist"};  // the cameras of its size alone
  auto wrist_only = harness_of(fixed, {{"wrist", 16, 20}, {"front", 24, 28}});
  wrist_only->run();
  EXPECT_EQ(wrist_only->component<ImageFeatures>(0).values.size(), 8u);
}

TEST_F(ImageEncoderTest, TheObservationLaysImageFeaturesOutPerCameraAndRefusesObjectState) {
  ImageFeatureLayout layout;
  layout.encoder = "enc@0badf00d";
  layout.cameras = {{"wrist", 2, 0}, {"side", 2, 2}};
  layout.size = 4;
  ObservationBuilder::Params p;
  p.features = {"image_features", "gripper_width"};
  p.scales = {2.0, 1.0};
  SystemHarness h(std::make_shared<const ObservationBuilder>(p), 1, 0, "observation",
                  [&](World& w) {
                    w.emplace_resource<ImageFeatureLayout>() = layout;
                    w.add_component<ImageFeatures>();
                  });
  h.component<ImageFeatures>(0).values = {0.1, 0.2, 0.3, 0.4};
  h.component<GripperState>(0).width = 0.05;
  h.run();
  const ObservationLayout& o = h.resource<ObservationLayout>();
  ASSERT_EQ(o.features.size(), 3u);
  EXPECT_EQ(o.features[0].name, "image_wrist[enc@0badf00d]");
  EXPECT_EQ(o.features[1].name, "image_side[enc@0badf00d]");
  EXPECT_EQ(o.features[1].offset, 2u);
  EXPECT_EQ(o.size, 5u);
  EXPECT_EQ(h.component<Observation>(0).values, (std::vector<double>{0.2, 0.4, 0.6, 0.8, 0.05}));

  ObservationBuilder::Params privileged;
  privileged.features = {"image_features", "tcp_position", "object0_position"};
  const std::string refused = error_of([&] { ObservationBuilder b(privileged); });
  EXPECT_NE(refused.find("'object0_position'"), std::string::npos) << refused;
  privileged.features = {"image_features", "goal_from_tcp"};
  EXPECT_NE(error_of([&] { ObservationBuilder b(privileged); }).find("goal_from_tcp"),
            std::string::npos);
}

TEST_F(ImageEncoderTest, TheImagesRewardSourceCopiesTheChosenCamerasUnderTheirNames) {
  ImageFeatureLayout layout;
  layout.encoder = "enc@0badf00d";
  layout.cameras = {{"wrist", 2, 0}, {"front", 3, 1}, {"side", 1, 2}};
  layout.size = 6;
  RewardFeatureSystem::Params p;
  p.source = "images";
  p.features = {"side", "wrist"};  // the encoder's order is kept
  SystemHarness h(std::make_shared<const RewardFeatureSystem>(p), 1, 0, "reward_features",
                  [&](World& w) {
                    w.emplace_resource<ImageFeatureLayout>() = layout;
                    w.add_component<ImageFeatures>();
                    w.components<ImageFeatures>()[0].values = {1, 2, 3, 4, 5, 6};
                  });
  h.run();
  const RewardFeatureLayout& r = h.resource<RewardFeatureLayout>();
  EXPECT_EQ(r.provider, "images");
  ASSERT_EQ(r.features.size(), 2u);
  EXPECT_EQ(r.features[0].name, "image_wrist[enc@0badf00d]");
  EXPECT_EQ(r.features[1].name, "image_side[enc@0badf00d]");
  EXPECT_EQ(h.component<RewardFeatures>(0).values, (std::vector<double>{1, 2, 6}));

  p.features = {"top"};
  const std::string refused = error_of([&] {
    SystemHarness bad(std::make_shared<const RewardFeatureSystem>(p), 1, 0, "reward_features",
                      [&](World& w) {
                        w.emplace_resource<ImageFeatureLayout>() = layout;
                        w.add_component<ImageFeatures>();
                      });
  });
  EXPECT_NE(refused.find("no camera 'top'"), std::string::npos) << refused;
  p.source = "sensors";
  p.features = {"image_features"};
  EXPECT_NE(error_of([&] { RewardFeatureSystem s(p); }).find("source: images"), std::string::npos);
}

TEST_F(ImageEncoderTest, TheImagesRewardSourceWithAnEncoderOfItsOwnEncodesTheCamerasItself) {
  // no image_encoder system and no ImageFeatures: the source reads the images and encodes them
  const nn::ConvEncoder encoder = small_encoder();
  encoder.save(path("classifier.safetensors"));
  RewardFeatureSystem::Params p;
  p.source = "images";
  p.features = {"front"};
  p.encoder = path("classifier.safetensors");
  p.map_grid = 3;
  const std::vector<CameraLayout::View> cameras = {{"wrist", 16, 20}, {"front", 16, 20}};
  const auto with_images = [&](std::size_t entities) {
    return [=](World& w) {
      w.emplace_resource<CameraLayout>() = {cameras, "rgb"};
      w.add_component<CameraImages>();
      for (std::size_t e = 0; e < entities; ++e) {
        std::vector<CameraImage>& views = w.components<CameraImages>()[e].views;
        for (std::size_t k = 0; k < cameras.size(); ++k) {
          views.push_back({cameras[k].camera, 16, 20, random_image(20, 16, 300 + 10 * e + k)});
        }
      }
    };
  };
  // what preparing the system on one entity's images says, or "no error"
  const auto refusal = [&](const RewardFeatureSystem::Params& params) {
    return error_of([&] {
      SystemHarness bad(std::make_shared<const RewardFeatureSystem>(params), 1, 0,
                        "reward_features", with_images(1));
    });
  };
  SystemHarness h(std::make_shared<const RewardFeatureSystem>(p), 2, 0, "reward_features",
                  with_images(2));
  h.run();
  const RewardFeatureLayout& r = h.resource<RewardFeatureLayout>();
  ASSERT_EQ(r.features.size(), 1u);
  const std::string id = encoder.id();
  EXPECT_EQ(r.features[0].name, "image_front[small+grid3@" + id.substr(id.find('@') + 1) + "]");
  const std::size_t per_camera = 8 + 4 * 9;
  ASSERT_EQ(r.size, per_camera);
  for (std::size_t e = 0; e < 2; ++e) {  // each entity its own front picture, the wrist's unread
    const std::vector<double> expected =
        reference_features(encoder, h.component<CameraImages>(e).views[1].pixels.data(), 3);
    const std::vector<double>& got = h.component<RewardFeatures>(e).values;
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < per_camera; ++i) EXPECT_NEAR(got[i], expected[i], 1e-4) << e << i;
  }

  // labels: what the encoder's head predicts from the keypoints and the grid it was trained with
  nn::ConvEncoder headed = small_encoder();
  nn::EncoderLabelHead head;
  head.labels = {"travel", "depth"};
  head.map_grid = 2;
  head.weight.resize(2, 8 + 16);
  head.bias.resize(2, 1);
  RandomStream rng(8);
  for (Eigen::Index k = 0; k < head.weight.size(); ++k) head.weight.data()[k] = rng.uniform(-1, 1);
  head.bias << 0.5f, -2.0f;
  headed.set_head(head);
  headed.save(path("headed.safetensors"));
  RewardFeatureSystem::Params q = p;
  q.encoder = path("headed.safetensors");
  q.map_grid = 0;
  q.labels = true;
  SystemHarness predicted(std::make_shared<const RewardFeatureSystem>(q), 2, 0, "reward_features",
                          with_images(2));
  predicted.run();
  const std::string headed_id = headed.id();
  EXPECT_EQ(predicted.resource<RewardFeatureLayout>().features[0].name,
            "image_front[small+labels@" + headed_id.substr(headed_id.find('@') + 1) + "]");
  for (std::size_t e = 0; e < 2; ++e) {
    const std::vector<double> f =
        reference_features(headed, predicted.component<CameraImages>(e).views[1].pixels.data(), 2);
    ASSERT_EQ(f.size(), 24u);
    const std::vector<double>& got = predicted.component<RewardFeatures>(e).values;
    ASSERT_EQ(got.size(), 2u);
    for (Eigen::Index r = 0; r < 2; ++r) {
      double expected = head.bias(r, 0);
      for (std::size_t k = 0; k < 24; ++k) expected += head.weight(r, Eigen::Index(k)) * f[k];
      EXPECT_NEAR(got[static_cast<std::size_t>(r)], expected, 1e-4) << e << " " << r;
    }
  }
  q.map_grid = 3;  // the head fixes its grid
  EXPECT_NE(refusal(q).find("map_grid with labels"), std::string::npos);
  q.map_grid = 0;
  q.encoder = path("resnet.onnx");  // an ONNX network has no head and no grid of ours
  EXPECT_NE(refusal(q).find("are for ohprl's own encoder, not the ONNX"), std::string::npos);
  q.encoder = path("classifier.safetensors");  // headless
  EXPECT_NE(refusal(q).find("keeps no label head"), std::string::npos);

  p.features = {"top"};
  EXPECT_NE(refusal(p).find("the rgb_camera renders no camera 'top'"), std::string::npos);
  p.features = {"front"};
  p.encoder = path("none.safetensors");
  EXPECT_NE(refusal(p).find("none.safetensors"), std::string::npos);
  p.encoder.clear();  // the cells go with an encoder of its own
  EXPECT_NE(error_of([&] { RewardFeatureSystem s(p); }).find("map_grid and labels go with an"),
            std::string::npos);
  p.source = "sensors";
  p.features = {"tcp_position"};
  p.encoder = path("classifier.safetensors");
  p.map_grid = 0;
  EXPECT_NE(error_of([&] { RewardFeatureSystem s(p); }).find("go with source: images"),
            std::string::npos);
}

TEST_F(ImageEncoderTest, ProprioceptionFollowsTheCamerasAndObjectStateIsRefused) {
  ImageFeatureLayout layout;
  layout.encoder = "enc@0badf00d";
  layout.cameras = {{"wrist", 2, 0}, {"side", 1, 1}};
  layout.size = 3;
  RewardFeatureSystem::Params p;
  p.source = "images";
  p.features = {"wrist"};
  p.proprioception = {"tcp_position", "gripper_width"};
  SystemHarness h(std::make_shared<const RewardFeatureSystem>(p), 2, 0, "reward_features",
                  [&](World& w) {
                    w.emplace_resource<ImageFeatureLayout>() = layout;
                    w.add_component<ImageFeatures>();
                    w.components<ImageFeatures>()[0].values = {1, 2, 3};
                    w.components<ImageFeatures>()[1].values = {4, 5, 6};
                  });
  h.component<TcpState>(0).position = {0.5, -0.25, 0.125};
  h.component<GripperState>(0).width = 0.04;
  h.component<TcpState>(1).position = {0.1, 0.2, 0.3};
  h.component<GripperState>(1).width = 0.07;
  h.run();
  const RewardFeatureLayout& r = h.resource<RewardFeatureLayout>();
  EXPECT_EQ(r.provider, "images+sensors");  // a model of images alone is refused by name
  ASSERT_EQ(r.features.size(), 3u);
  EXPECT_EQ(r.features[0].name, "image_wrist[enc@0badf00d]");
  EXPECT_EQ(r.features[1].name, "tcp_position");
  EXPECT_EQ(r.features[1].offset, 2u);
  EXPECT_EQ(r.features[2].name, "gripper_width");
  EXPECT_EQ(r.size, 6u);
  EXPECT_EQ(h.component<RewardFeatures>(0).values,
            (std::vector<double>{1, 2, 0.5, -0.25, 0.125, 0.04}));
  EXPECT_EQ(h.component<RewardFeatures>(1).values,
            (std::vector<double>{4, 5, 0.1, 0.2, 0.3, 0.07}));

  p.proprioception = {"tcp_position", "object1_in_object0"};
  const std::string privileged = error_of([&] { RewardFeatureSystem s(p); });
  EXPECT_NE(privileged.find("'object1_in_object0' is not the robot's own"), std::string::npos)
      << privileged;
  p.proprioception = {"goal_from_tcp"};
  EXPECT_NE(error_of([&] { RewardFeatureSystem s(p); }).find("goal_from_tcp"), std::string::npos);
  p.source = "sensors";
  p.features = {"tcp_position"};
  p.proprioception = {"flange_force"};
  EXPECT_NE(error_of([&] { RewardFeatureSystem s(p); }).find("goes with source: images"),
            std::string::npos);
}

TEST_F(ImageEncoderTest, MismatchesAreClearErrors) {
  const nn::ConvEncoder encoder = small_encoder();
  encoder.save(path("small.safetensors"));
  ImageEncoder::Params p;
  p.encoder = path("small.safetensors");
  EXPECT_NE(error_of([&] { harness(p, 1, 32, 32); }).find("takes 16x20 images"), std::string::npos);
  EXPECT_NE(error_of([&] { harness(p, 1, 16, 20, "bgr"); }).find("RGB"), std::string::npos);
  p.cameras = {"wrist", "side"};
  EXPECT_NE(error_of([&] { harness(p, 1); }).find("no camera 'side'"), std::string::npos);
  p.cameras = {};
  p.mean = {0.5, 0.5, 0.5};
  EXPECT_NE(error_of([&] { ImageEncoder e(p); }).find("for ONNX encoders"), std::string::npos);
  p.mean = {};
  // the file is read when the run is prepared
  p.encoder = path("missing.safetensors");
  EXPECT_NE(error_of([&] { harness(p, 1); }).find("no encoder file"), std::string::npos);
  std::ofstream(path("junk.onnx")) << "not a protobuf";
  p.encoder = path("junk.onnx");
  EXPECT_NE(error_of([&] { harness(p, 1); }).find("cannot load it as ONNX"), std::string::npos);
  std::ofstream(path("weights.bin")) << "x";
  p.encoder = path("weights.bin");
  EXPECT_NE(error_of([&] { harness(p, 1); }).find(".onnx"), std::string::npos);
}

}  // namespace
}  // namespace ohprl::testing
