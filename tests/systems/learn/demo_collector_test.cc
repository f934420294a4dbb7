// Demonstrations recorded from the real Press Bell pipeline: only successful episodes are kept,
// their transitions chain, and a file recorded for one observation layout is refused by another.
#include "systems/learn/demo_collector.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "components/replay.h"
#include "engine/core/errors.h"
#include "engine/run/run_loop.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

learn::DemoCollector record(const std::string& task, const std::string& overlay, int episodes) {
  const Pipeline p = task_pipeline(task, overlay);
  PipelineRun run(p, nullptr);
  learn::DemoCollector c(run.world());
  run.run(2000, [&](std::uint64_t) {
    c.observe(run.world());
    return static_cast<int>(c.kept_episodes() + c.dropped_episodes()) < episodes;
  });
  return c;
}

TEST(Demonstrations, KeepOnlySuccessfulEpisodesAsChainedTransitions) {
  const learn::DemoCollector c = record("press_bell", "run: {policy: expert}\n", 3);
  ASSERT_EQ(c.kept_episodes(), 3u);
  const learn::Demonstrations& d = c.demonstrations();
  const std::size_t n = d.count(), s = d.observation_size;
  ASSERT_GT(n, 10u);
  int ends = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 0; a < d.action_size; ++a) {
      EXPECT_LE(std::abs(d.action[i * d.action_size + a]), 1.0f);  // normalised
    }
    if (d.done[i] > 0.5f) {
      ++ends;
      EXPECT_EQ(d.reward[i], 1.0f);  // every kept episode ends in success
      continue;
    }
    for (std::size_t k = 0; k < s; ++k) ASSERT_EQ(d.next_obs[i * s + k], d.obs[(i + 1) * s + k]) << i;
  }
  EXPECT_EQ(ends, 3);
}

TEST(Demonstrations, DropFailedEpisodes) {
  // a sweep through the bell at button height tips it: every episode fails
  const learn::DemoCollector c = record(
      "press_bell",
      press_bell_script("0.5, -0.15, 0.16, 0.0,  0.5, -0.15, 0.07, 0.0,  0.5, 0.2, 0.07, 0.0"),
      2);
  EXPECT_EQ(c.kept_episodes(), 0u);
  EXPECT_EQ(c.dropped_episodes(), 2u);
  EXPECT_EQ(c.demonstrations().count(), 0u);
}

TEST(Demonstrations, AFileOfAnotherLayoutIsRefusedSayingWhatDiffers) {
  const std::string path = (std::filesystem::temp_directory_path() / "ohprl-demos-test.safetensors").string();
  learn::write_demonstrations(path, record("press_bell", "run: {policy: expert}\n", 1).demonstrations());
  // push_ball observes the ball and the goal, not the bell
  const std::string prefill = "systems:\n  - name: buffers\n    type: replay_buffers\n"
                              "    params: {observation_size: 0, action_size: 0, demonstrations: " + path + "}\n";
  try {
    const Pipeline p = task_pipeline("push_ball", "run: {policy: expert}\n" + prefill);
    PipelineRun run(p, nullptr);
    FAIL() << "a press_bell file was accepted by push_ball";
  } catch (const std::exception& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("object0_orientation"), std::string::npos) << message;  // the bell's
    EXPECT_NE(message.find("goal_position"), std::string::npos) << message;        // the ball task's
  }
  // and the same task takes it, prefilling D_p
  const Pipeline p = task_pipeline("press_bell", "run: {policy: expert}\n" + prefill);
  PipelineRun run(p, nullptr);
  EXPECT_GT(run.world().resource<PreferenceBuffer>().ring.size(), 10u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ohprl::testing
