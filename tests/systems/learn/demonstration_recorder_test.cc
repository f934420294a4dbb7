// Demonstrations recorded from the real Press Bell pipeline in its demonstrate mode: only
// successful episodes are kept, their transitions chain and each ends with its true s', the
// recorder stops the run when it has what it was asked for, and a file recorded for one
// observation layout is refused by another.
#include "systems/learn/demonstration_recorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <vector>

#include "components/replay.h"
#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "engine/run/run_loop.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

struct Recorded {
  DemonstrationRecording recording;
  std::uint64_t ticks = 0;
  std::string reason;
};

Recorded record(const std::string& task, const std::string& overlay, int episodes,
                int attempts = 0) {
  const Pipeline p = task_pipeline(
      task, overlay +
                "  - {name: demonstrations, type: demonstration_recorder, params: "
                "{episodes: " +
                std::to_string(episodes) + ", max_attempts: " + std::to_string(attempts) + "}}\n");
  PipelineRun run(p, nullptr);
  Recorded out;
  out.ticks = run.run(5000);  // the recorder stops it long before
  out.reason = run.stop_reason();
  out.recording = run.world().resource<DemonstrationRecording>();
  return out;
}

TEST(Demonstrations, KeepOnlySuccessfulEpisodesAsChainedTransitionsEndingInTheirTrueNextState) {
  const Recorded r = record("press_bell", "run: {policy: expert}\nsystems:\n", 3);
  EXPECT_EQ(r.reason, "3 demonstrations recorded");
  ASSERT_EQ(r.recording.kept_episodes, 3);
  const learn::Demonstrations& d = r.recording.kept;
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
      // the press moved the arm: the last step's s' is the state it left, not its s
      bool moved = false;
      for (std::size_t k = 0; k < s; ++k)
        moved = moved || d.next_obs[i * s + k] != d.obs[i * s + k];
      EXPECT_TRUE(moved) << "transition " << i << " stores s' = s";
      continue;
    }
    for (std::size_t k = 0; k < s; ++k) {
      ASSERT_EQ(d.next_obs[i * s + k], d.obs[(i + 1) * s + k]) << i;
    }
  }
  EXPECT_EQ(ends, 3);
}

TEST(Demonstrations, DropFailedEpisodesAndGiveUpAfterTheAttemptsAllowed) {
  // a sweep through the bell at button height tips it: every episode fails
  const Recorded r = record(
      "press_bell",
      press_bell_script("0.5, -0.15, 0.16, 0.0,  0.5, -0.15, 0.07, 0.0,  0.5, 0.2, 0.07, 0.0"), 2,
      2);
  EXPECT_EQ(r.recording.kept_episodes, 0);
  EXPECT_EQ(r.recording.dropped_episodes, 2);
  EXPECT_EQ(r.recording.kept.count(), 0u);
  EXPECT_EQ(r.reason, "gave up after 2 episodes with 0 of 2 successes");
}

TEST(Demonstrations, AFileOfAnotherLayoutIsRefusedSayingWhatDiffers) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ohprl-demos-test.safetensors").string();
  learn::write_demonstrations(
      path, record("press_bell", "run: {policy: expert}\nsystems:\n", 1).recording.kept);
  // push_ball observes the ball and the goal, not the bell
  const std::string prefill =
      "systems:\n  - name: buffers\n    type: replay_buffers\n"
      "    params: {observation_size: 0, action_size: 0, demonstrations: " +
      path + "}\n";
  try {
    const Pipeline p = task_pipeline("push_ball", "run: {policy: expert}\n" + prefill);
    PipelineRun run(p, nullptr);
    FAIL() << "a press_bell file was accepted by push_ball";
  } catch (const std::exception& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("object0_orientation"), std::string::npos) << message;  // the bell's
    EXPECT_NE(message.find("goal_position"), std::string::npos) << message;  // the ball task's
  }
  // and the same task takes it, prefilling D_p
  const Pipeline p = task_pipeline("press_bell", "run: {policy: expert}\n" + prefill);
  PipelineRun run(p, nullptr);
  EXPECT_GT(run.world().resource<PreferenceBuffer>().ring.size(), 10u);
  std::filesystem::remove(path);
}

// found by fuzzing (fuzz/demonstrations_fuzz.cc): a size in the metadata that is not a number
// escaped the reader as std::invalid_argument ("stoul"), naming neither the file nor the key
TEST(Demonstrations, MetadataSizesThatAreNotSizesAreRefusedNamingTheFileAndKey) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ohprl-demos-sizes.safetensors").string();
  learn::Demonstrations d;
  d.observation_size = 2;
  d.action_size = 1;
  d.observation_layout = "tcp_position:2";
  const double o[2] = {0.1, 0.2}, a[1] = {0.5}, next[2] = {0.1, 0.3};
  d.append(o, a, 1.0, true, next);
  learn::write_demonstrations(path, d);
  const nn::SafetensorsFile good(path);
  std::vector<nn::TensorRecord> tensors;
  for (const std::string& name : good.names()) tensors.push_back(good.record(name));
  for (const char* key : {"observation_size", "action_size"}) {
    for (const char* value : {"two", "-1", "3x", "", "99999999999999999999999"}) {
      std::map<std::string, std::string> metadata = good.metadata();
      metadata[key] = value;
      nn::write_safetensors(path, tensors, metadata);  // checksummed: only the value is wrong
      try {
        (void)learn::read_demonstrations(path, "", 2, 1);
        FAIL() << key << " = '" << value << "' was accepted";
      } catch (const RuntimeError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(key), std::string::npos) << message;
      }
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ohprl::testing
