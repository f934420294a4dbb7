// The encoder frame recorder: alone on synthetic components it keeps every entity's pictures and
// observation of every step in order; in Press Bell's press_frames mode it keeps the step that
// ends an episode as that step left the scene (the button pressed past the detector's travel),
// which the next episode's first picture would otherwise replace.
#include "systems/vision/encoder_frame_recorder.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "components/episode.h"
#include "engine/run/run_loop.h"
#include "engine/testing/system_harness.h"
#include "systems/register_builtin.h"

namespace ohprl::testing {
namespace {

TEST(EncoderFrameRecorder, KeepsEveryEntitysPicturesAndObservationOfEveryStepInOrder) {
  SystemHarness h(std::make_shared<const EncoderFrameRecorder>(EncoderFrameRecorder::Params{}), 2,
                  0, "frames", [](World& w) {
                    w.add_component<CameraImages>();
                    w.add_component<Observation>();
                  });
  const auto set = [&](std::uint8_t base) {
    for (Entity e = 0; e < 2; ++e) {
      CameraImages& images = h.component<CameraImages>(e);
      images.views = {{"a", 1, 1, {std::uint8_t(base + e), 1, 2}},
                      {"b", 1, 1, {std::uint8_t(base + 10 + e), 3, 4}}};
      h.component<Observation>(e).values = {double(base + e), -1.0};
    }
  };
  set(100);
  h.run();
  set(200);
  h.run();
  const EncoderFrames& frames = h.resource<EncoderFrames>();
  EXPECT_EQ(frames.samples, 4u);  // 2 steps x 2 entities
  const std::vector<std::uint8_t> images = {100, 1, 2, 110, 3, 4, 101, 1, 2, 111, 3, 4,
                                            200, 1, 2, 210, 3, 4, 201, 1, 2, 211, 3, 4};
  EXPECT_EQ(frames.images, images);
  EXPECT_EQ(frames.observations, (std::vector<double>{100, -1, 101, -1, 200, -1, 201, -1}));
}

TEST(EncoderFrameRecorder, KeepsThePressThatEndsAnEpisodeBeforeTheResetReplacesIt) {
  const std::string file =
      std::string(OHPRL_SOURCE_DIR) + "/pipelines/press_bell_vision_classifier.yaml";
  const Pipeline pipeline = load_pipeline(
      file, builtin_registry(),
      {{"run.policy", "noisy_expert", "test"}, {"run.entities", "1", "test"}}, "press_frames");
  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  std::vector<bool> success;       // of each step, as the judge decided it
  std::vector<double> after_tick;  // the button's height once the tick is over
  run.run(120, [&](std::uint64_t) {
    success.push_back(world.components<StepOutcome>()[0].success);
    after_tick.push_back(world.components<Observation>()[0].values[5]);
    return true;
  });
  run.finish();
  ASSERT_GT(std::count(success.begin(), success.end(), true), 0) << "no press in 120 steps";
  const EncoderFrames& frames = world.resource<EncoderFrames>();
  ASSERT_EQ(frames.samples, 120u);
  EXPECT_EQ(frames.images.size(), 120u * 64 * 64 * 3);  // the fingertips camera alone
  // the observation is [tcp_position (3), object1_in_object0 x 100 (3)]: the button's height in
  // the bell. A success's frame shows the press that made it, deeper than any other step's; the
  // next episode's first picture would show the button at rest, higher than any
  const ObservationLayout& layout = world.resource<ObservationLayout>();
  ASSERT_EQ(layout.size, 6u);
  double deepest_other = 1e9, highest_success = -1e9;
  for (std::size_t i = 0; i < frames.samples; ++i) {
    const double height = frames.observations[i * 6 + 5];
    if (success[i]) {
      highest_success = std::max(highest_success, height);
    } else {
      deepest_other = std::min(deepest_other, height);
    }
  }
  EXPECT_LT(highest_success, deepest_other);
  // once the tick is over, a success's entity shows its next episode: the button at rest
  for (std::size_t i = 0; i < frames.samples; ++i) {
    if (success[i]) {
      EXPECT_GT(after_tick[i], deepest_other) << "step " << i;
    }
  }
}

}  // namespace
}  // namespace ohprl::testing
