// Checkpoints restore the learner exactly, and refuse truncated, corrupted or mismatched files
// without touching the world; non-finite losses skip their update.
#include "systems/learn/checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

#include "components/arm.h"
#include "components/episode.h"
#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/errors.h"
#include "engine/nn/safetensors.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

namespace fs = std::filesystem;

// the whole OHP-RL learner on a small problem
Pipeline ohp_learner(const std::string& hidden = "[16, 16]",
                     const std::vector<ConfigOverride>& overrides = {}) {
  return load_pipeline_text(
      "run: {entities: 0, ticks: 1, seed: 9}\n"
      "systems:\n"
      "  - {name: setup, type: learner_setup, params: {observation_size: 3, action_size: 2,\n"
      "     hidden: " +
          hidden +
          ", seed: 4}}\n"
          "  - {name: buffers, type: replay_buffers, params: {observation_size: 3, action_size: "
          "2,\n"
          "     online_capacity: 500, preference_capacity: 500}}\n"
          "  - {name: sample, type: replay_sample, params: {batch_size: 32, batches: 2}}\n"
          "  - {name: base, type: base_rl_update}\n"
          "  - {name: online_gate, type: online_gate_update}\n"
          "  - {name: preference_gate, type: preference_gate_update}\n"
          "  - {name: guided, type: gate_guided_actor_update}\n"
          "  - {name: actor_step, type: actor_step}\n"
          "  - {name: publish, type: policy_publish, period: 10}\n",
      "ohp-learner.yaml", builtin_registry(), overrides);
}

void fill(World& world, double reward_override = std::numeric_limits<double>::quiet_NaN(),
          bool override_reward = false, std::uint64_t seed = 17) {
  RandomStream rng(seed);
  ReplayRing& online = world.resource<OnlineBuffer>().ring;
  ReplayRing& prefs = world.resource<PreferenceBuffer>().ring;
  for (int i = 0; i < 300; ++i) {
    double s[3], n[3], a[2], w[2];
    for (double& x : s) x = rng.uniform(-1, 1);
    for (double& x : n) x = rng.uniform(-1, 1);
    for (double& x : a) x = rng.uniform(-1, 1);
    for (double& x : w) x = rng.uniform(-1, 1);
    const double r = override_reward ? reward_override : rng.uniform();
    online.push(s, a, nullptr, r, i % 17 == 0, n);
    prefs.push(s, a, w, r, false, n);
  }
}

struct LearnerState {
  nn::Buffer<float> actor, critic, target, gate, temperature, actor_m, critic_v, snapshot;
  std::int64_t iterations, critic_updates, actor_steps;
  std::size_t online_size, preference_size;
  bool operator==(const LearnerState& o) const {
    return actor == o.actor && critic == o.critic && target == o.target && gate == o.gate &&
           temperature == o.temperature && actor_m == o.actor_m && critic_v == o.critic_v &&
           snapshot == o.snapshot && iterations == o.iterations &&
           critic_updates == o.critic_updates && actor_steps == o.actor_steps &&
           online_size == o.online_size && preference_size == o.preference_size;
  }
};

LearnerState state_of(World& world) {
  const ActorNetwork& actor = world.resource<ActorNetwork>();
  const CriticNetworks& critic = world.resource<CriticNetworks>();
  return {actor.params.values(),
          critic.params.values(),
          critic.target.values(),
          world.resource<GateNetwork>().params.values(),
          world.resource<Temperature>().param.values(),
          actor.optimizer.first_moment(),
          critic.optimizer.second_moment(),
          world.resource<PolicySnapshot>().actor_values,
          actor.iterations,
          critic.updates,
          actor.optimizer.steps(),
          world.resource<OnlineBuffer>().ring.size(),
          world.resource<PreferenceBuffer>().ring.size()};
}

class Checkpoints : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ohprl-ckpt-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // the episode log as a resumed run has it after `records` went through a checkpoint
  std::vector<EpisodeRecord> episodes_after_resume(const std::vector<EpisodeRecord>& records) {
    const Pipeline pipeline = ohp_learner();
    const std::string file = (dir_ / "episodes.safetensors").string();
    PipelineRun first(pipeline, nullptr);
    first.world().emplace_resource<EpisodeLog>().records = records;
    learn::save_checkpoint(file, first.world());
    PipelineRun resumed(pipeline, nullptr);
    resumed.world().emplace_resource<EpisodeLog>();
    learn::load_checkpoint(file, resumed.world());
    return resumed.world().resource<EpisodeLog>().records;
  }
  fs::path dir_;
};

TEST_F(Checkpoints, ResumeIsExact) {
  const Pipeline pipeline = ohp_learner();
  const std::string file = (dir_ / "half.safetensors").string();

  PipelineRun straight(pipeline, nullptr);
  fill(straight.world());
  straight.run(400);

  PipelineRun first(pipeline, nullptr);
  fill(first.world());
  first.run(200);
  learn::save_checkpoint(file, first.world());

  PipelineRun resumed(pipeline, nullptr);  // empty buffers, fresh networks
  learn::load_checkpoint(file, resumed.world());
  EXPECT_EQ(resumed.world().tick(), 200u);
  EXPECT_TRUE(state_of(resumed.world()) == state_of(first.world()));
  resumed.run(200);

  const LearnerState a = state_of(straight.world()), b = state_of(resumed.world());
  EXPECT_EQ(a.iterations, 400);
  EXPECT_EQ(a.critic_updates, 800);
  EXPECT_TRUE(a == b) << "200 + checkpoint + 200 differs from 400 straight";
  EXPECT_EQ(a.actor, b.actor);  // bit for bit, reported separately for a readable failure
  EXPECT_EQ(a.critic, b.critic);
  EXPECT_EQ(a.gate, b.gate);
}

TEST_F(Checkpoints, TheEpisodeLogKeepsTheRewardClassifiersColumns) {
  EpisodeRecord judged{10, 0, 3, 25, 1.0, true, TaskEvent::success, 4, 1};
  judged.classifier_judged = true;
  judged.true_success = false;  // a false success
  judged.reward_false_positives = 1;
  judged.reward_false_negatives = 2;
  const std::vector<EpisodeRecord> back = episodes_after_resume({judged});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].classifier_judged);
  EXPECT_FALSE(back[0].true_success);
  EXPECT_TRUE(back[0].success);
  EXPECT_EQ(back[0].reward_false_positives, 1);
  EXPECT_EQ(back[0].reward_false_negatives, 2);
  EXPECT_EQ(back[0].takeover_steps, 4);
}

TEST_F(Checkpoints, TheEpisodeLogKeepsTheTakeoversByCause) {
  EpisodeRecord r{10, 0, 3, 25, 1.0, true, TaskEvent::success, 9, 4};
  r.takeovers_unsafe = 1;
  r.takeovers_imminent = 0;
  r.takeovers_stall = 2;  // and one a person's, of no cause
  const std::vector<EpisodeRecord> back = episodes_after_resume({r});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].takeover_segments, 4);
  EXPECT_EQ(back[0].takeovers_unsafe, 1);
  EXPECT_EQ(back[0].takeovers_imminent, 0);
  EXPECT_EQ(back[0].takeovers_stall, 2);
}

// learner.csv of a resumed run still holds the rows from before the resume
TEST_F(Checkpoints, TheLearnerLogRowsComeBack) {
  const Pipeline pipeline = ohp_learner();
  const std::string file = (dir_ / "learner-log.safetensors").string();
  PipelineRun first(pipeline, nullptr);
  LearnerRow a{100, 50, {}}, b{200, 100, {}};
  a.stats.critic_loss = 1.5;
  a.stats.entropy = -9.5;
  a.stats.beta_target = 0.55;
  a.stats.beta_by_source = {0.1, 0.2, 0.3, 0.4, std::nan(""), 0.6};
  a.stats.target_by_source = {0.7, 0.8, std::nan(""), 0.9, 1.0, 0.05};
  a.stats.terms = {0.5, -0.2, 0.3, std::nan(""), std::nan(""), std::nan(""), std::nan("")};
  b.stats.critic_loss = 0.75;
  b.stats.beta_target = 0.125;
  first.world().emplace_resource<LearnerLog>().rows = {a, b};
  learn::save_checkpoint(file, first.world());
  PipelineRun resumed(pipeline, nullptr);
  resumed.world().emplace_resource<LearnerLog>();
  learn::load_checkpoint(file, resumed.world());
  const auto& rows = resumed.world().resource<LearnerLog>().rows;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].step, 100u);
  EXPECT_EQ(rows[0].iterations, 50);
  EXPECT_DOUBLE_EQ(rows[0].stats.entropy, -9.5);
  EXPECT_DOUBLE_EQ(rows[0].stats.beta_target, 0.55);
  for (std::size_t i = 0; i < LearnerStats::kSources; ++i) {
    for (const auto& [got, want] :
         {std::pair{rows[0].stats.beta_by_source[i], a.stats.beta_by_source[i]},
          std::pair{rows[0].stats.target_by_source[i], a.stats.target_by_source[i]},
          std::pair{rows[0].stats.terms[i], a.stats.terms[i]},
          std::pair{rows[0].stats.terms[LearnerStats::kTerms - 1],
                    a.stats.terms[LearnerStats::kTerms - 1]}}) {
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << i;
      } else {
        EXPECT_DOUBLE_EQ(got, want) << i;
      }
    }
  }
  EXPECT_EQ(rows[1].step, 200u);
  EXPECT_DOUBLE_EQ(rows[1].stats.critic_loss, 0.75);
  EXPECT_DOUBLE_EQ(rows[1].stats.beta_target, 0.125);
}

// learner logs of older files: 10 columns (before the gate's values by source) and 22 (before
// the baselines' terms); what they lack comes back NaN
TEST_F(Checkpoints, OlderLearnerLogWidthsStillLoad) {
  const Pipeline pipeline = ohp_learner();
  const std::string file = (dir_ / "older-log.safetensors").string();
  PipelineRun first(pipeline, nullptr);
  LearnerRow a{100, 50, {}};
  a.stats.critic_loss = 1.5;
  a.stats.beta_by_source[1] = 0.4;
  a.stats.terms[0] = 0.6;
  first.world().emplace_resource<LearnerLog>().rows = {a};
  learn::save_checkpoint(file, first.world());
  for (const std::size_t width : {LearnerStats::kScalars, LearnerStats::kWithSources}) {
    const nn::SafetensorsFile f(file);
    std::vector<nn::TensorRecord> tensors;
    for (const std::string& name : f.names()) {
      if (name != "learner_log/stats") {
        tensors.push_back(f.record(name));
        continue;
      }
      std::vector<double> v = f.f64(name, LearnerStats::kCount);
      v.resize(width);
      tensors.push_back(nn::tensor(name, v, {1, static_cast<std::int64_t>(width)}));
    }
    const std::string older = (dir_ / ("older-" + std::to_string(width) + ".safetensors")).string();
    nn::write_safetensors(older, tensors, f.metadata());
    PipelineRun resumed(pipeline, nullptr);
    resumed.world().emplace_resource<LearnerLog>();
    learn::load_checkpoint(older, resumed.world());
    const LearnerStats& back = resumed.world().resource<LearnerLog>().rows.at(0).stats;
    EXPECT_DOUBLE_EQ(back.critic_loss, 1.5) << width;
    if (width == LearnerStats::kScalars) {
      EXPECT_TRUE(std::isnan(back.beta_by_source[1]));
    } else {
      EXPECT_DOUBLE_EQ(back.beta_by_source[1], 0.4);
    }
    EXPECT_TRUE(std::isnan(back.terms[0])) << width;
  }
}

TEST_F(Checkpoints, TheFileIsPlainSafetensors) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  fill(run.world());
  run.run(3);
  const std::string file = (dir_ / "c.safetensors").string();
  learn::save_checkpoint(file, run.world());
  std::ifstream in(file, std::ios::binary);
  unsigned char length[8];
  in.read(reinterpret_cast<char*>(length), 8);
  std::uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | length[i];
  std::string header(n, '\0');
  in.read(header.data(), static_cast<std::streamsize>(n));
  EXPECT_EQ(header.front(), '{');
  EXPECT_EQ(n % 8, 0u);
  EXPECT_NE(header.find("\"actor/actor.hidden0.weight\":{\"dtype\":\"F32\",\"shape\":[3,16]"),
            std::string::npos)
      << header.substr(0, 300);
  EXPECT_NE(header.find("\"format\":\"ohprl-checkpoint\""), std::string::npos);
}

std::string load_error(const std::string& file, World& world) {
  try {
    learn::load_checkpoint(file, world);
  } catch (const RuntimeError& e) {
    return e.what();
  }
  return "";
}

TEST_F(Checkpoints, TruncatedCorruptedAndMismatchedFilesAreRefusedAndChangeNothing) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  fill(run.world());
  run.run(5);
  const std::string good = (dir_ / "good.safetensors").string();
  learn::save_checkpoint(good, run.world());

  PipelineRun other(pipeline, nullptr);
  fill(other.world());
  const LearnerState before = state_of(other.world());

  const std::string truncated = (dir_ / "truncated.safetensors").string();
  fs::copy_file(good, truncated);
  fs::resize_file(truncated, fs::file_size(good) - 100);
  EXPECT_NE(load_error(truncated, other.world()).find("beyond the end of the file (truncated?)"),
            std::string::npos)
      << load_error(truncated, other.world());

  const std::string corrupted = (dir_ / "corrupted.safetensors").string();
  fs::copy_file(good, corrupted);
  {
    std::fstream f(corrupted, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(9);
    f.write("}}}}", 4);
  }
  EXPECT_NE(load_error(corrupted, other.world()).find("corrupted header"), std::string::npos)
      << load_error(corrupted, other.world());

  const std::string tiny = (dir_ / "tiny.safetensors").string();
  std::ofstream(tiny) << "abc";
  EXPECT_NE(load_error(tiny, other.world()).find("truncated"), std::string::npos);

  const Pipeline wider = ohp_learner("[16, 32]");
  PipelineRun mismatched(wider, nullptr);
  const std::string message = load_error(good, mismatched.world());
  EXPECT_NE(message.find("saved from a learner with obs 3, actions 2, hidden 16x16"),
            std::string::npos)
      << message;

  const Pipeline smaller =
      ohp_learner("[16, 16]", {{"systems.buffers.params.online_capacity", "400", ""}});
  PipelineRun resized(smaller, nullptr);
  const std::string capacity = load_error(good, resized.world());
  EXPECT_NE(capacity.find("replay buffer 'online' of another capacity (500, this pipeline's 400)"),
            std::string::npos)
      << capacity;

  EXPECT_TRUE(state_of(other.world()) == before) << "a refused file changed the learner";
}

TEST_F(Checkpoints, AnotherEncodersObservationsAreRefusedByName) {
  // same sizes, other names: a vision observation whose features came from another encoder
  const auto layout = [](const std::string& encoder) {
    ObservationLayout l;
    l.features = {{"image_wrist[" + encoder + "]", 0, 2, 1.0}, {"gripper_width", 2, 1, 1.0}};
    l.size = 3;
    return l;
  };
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  run.world().emplace_resource<ObservationLayout>() = layout("keypoints@1a2b3c4d");
  fill(run.world());
  run.run(3);
  const std::string path = (dir_ / "vision.safetensors").string();
  learn::save_checkpoint(path, run.world());

  PipelineRun other(pipeline, nullptr);
  other.world().emplace_resource<ObservationLayout>() = layout("keypoints@99999999");
  const std::string refused = load_error(path, other.world());
  EXPECT_NE(refused.find("trained on observations [image_wrist[keypoints@1a2b3c4d]:2,"),
            std::string::npos)
      << refused;
  EXPECT_NE(refused.find("observes [image_wrist[keypoints@99999999]:2,"), std::string::npos)
      << refused;

  PipelineRun same(pipeline, nullptr);
  same.world().emplace_resource<ObservationLayout>() = layout("keypoints@1a2b3c4d");
  EXPECT_EQ(load_error(path, same.world()), "");
}

TEST_F(Checkpoints, TheEpisodeLogKeepsTheTakeoversByKind) {
  EpisodeRecord r{10, 0, 3, 25, 1.0, true, TaskEvent::success, 9, 4};
  r.takeovers_by_kind = {1, 2, 0, 0, 1};
  const std::vector<EpisodeRecord> back = episodes_after_resume({r});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].takeovers_by_kind, r.takeovers_by_kind);
}

// every D_p row's kind of correction comes back; a kind that is none of them is refused
TEST_F(Checkpoints, BufferRowsKeepTheirKindOfCorrection) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  ReplayRing& prefs = run.world().resource<PreferenceBuffer>().ring;
  const double s[3] = {0.1, 0.2, 0.3}, a[2] = {0.5, -0.5}, w[2] = {0.0, 0.1};
  for (std::uint8_t k = 0; k < 5; ++k)
    prefs.push(s, a, w, 0.0, false, s, RowFlags{false, false, k});
  const std::string file = (dir_ / "kinds.safetensors").string();
  learn::save_checkpoint(file, run.world());
  PipelineRun resumed(pipeline, nullptr);
  learn::load_checkpoint(file, resumed.world());
  const ReplayRing& back = resumed.world().resource<PreferenceBuffer>().ring;
  ASSERT_EQ(back.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(back.kind[i], static_cast<float>(i));
  // a row of kind 7: the file names the buffer and the row, and nothing is loaded
  prefs.kind[3] = 7.0f;
  learn::save_checkpoint(file, run.world());
  PipelineRun refused(pipeline, nullptr);
  try {
    learn::load_checkpoint(file, refused.world());
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("row 3 has a correction kind"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(refused.world().resource<PreferenceBuffer>().ring.size(), 0u);
}

TEST_F(Checkpoints, BuffersKeepOnlyTheirFilledSlots) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  fill(run.world());
  const std::string file = (dir_ / "slots.safetensors").string();
  learn::save_checkpoint(file, run.world());
  const nn::SafetensorsFile f(file);
  const std::size_t filled = run.world().resource<OnlineBuffer>().ring.size();
  ASSERT_LT(filled, 500u);
  EXPECT_EQ(f.record("online/obs").shape,
            (std::vector<std::int64_t>{static_cast<std::int64_t>(filled), 3}));
  EXPECT_EQ(f.i64("online/capacity", 1)[0], 500);
}

TEST(NumericalSafety, NonFiniteLossesSkipTheirUpdateAndLeaveTheParametersIntact) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  fill(run.world(), std::numeric_limits<double>::quiet_NaN(), true);  // every reward NaN
  const CriticNetworks& net = run.world().resource<CriticNetworks>();
  const auto critic = net.params.values();
  run.run(10);
  EXPECT_EQ(net.params.values(), critic);
  EXPECT_EQ(net.updates, 0);
  EXPECT_GE(net.skipped, 20);  // two critic batches per iteration
  for (float v : run.world().resource<ActorNetwork>().params.values())
    ASSERT_TRUE(std::isfinite(v));
  for (float v : run.world().resource<GateNetwork>().params.values()) ASSERT_TRUE(std::isfinite(v));
}

// The ring positions come back too: transitions pushed after a resume land where they would have.
TEST_F(Checkpoints, TransitionsPushedAfterAResumeLandInTheSameSlots) {
  const Pipeline pipeline = ohp_learner();
  const std::string file = (dir_ / "ring.safetensors").string();
  const auto second_half = [](PipelineRun& run) {
    fill(run.world(), 0, false, 23);  // 300 more: the 500-slot rings wrap
    run.run(50);
  };

  PipelineRun straight(pipeline, nullptr);
  fill(straight.world());
  straight.run(50);
  second_half(straight);

  PipelineRun first(pipeline, nullptr);
  fill(first.world());
  first.run(50);
  learn::save_checkpoint(file, first.world());
  PipelineRun resumed(pipeline, nullptr);
  learn::load_checkpoint(file, resumed.world());
  second_half(resumed);

  EXPECT_EQ(straight.world().resource<OnlineBuffer>().ring.next_slot(), 100u);
  EXPECT_EQ(resumed.world().resource<OnlineBuffer>().ring.next_slot(), 100u);
  EXPECT_EQ(straight.world().resource<OnlineBuffer>().ring.obs,
            resumed.world().resource<OnlineBuffer>().ring.obs);
  EXPECT_TRUE(state_of(straight.world()) == state_of(resumed.world()));
}

// A fault found in the last tensor read must still leave every earlier part untouched.
TEST_F(Checkpoints, AFaultInTheLastBufferLeavesTheNetworksUntouched) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  fill(run.world());
  run.run(5);
  const std::string good = (dir_ / "good.safetensors").string();
  learn::save_checkpoint(good, run.world());

  const nn::SafetensorsFile original(good);
  std::vector<nn::TensorRecord> records;
  for (const std::string& name : original.names()) records.push_back(original.record(name));
  bool edited = false;
  for (nn::TensorRecord& r : records) {
    if (r.name != "preference/position") continue;
    r = nn::tensor(r.name, std::vector<std::int64_t>{300, 7, 300});  // not wrapped, slot 7?
    edited = true;
  }
  ASSERT_TRUE(edited);
  const std::string bad = (dir_ / "bad.safetensors").string();
  nn::write_safetensors(bad, records, original.metadata());

  PipelineRun other(pipeline, nullptr);
  const LearnerState before = state_of(other.world());
  const std::string message = load_error(bad, other.world());
  EXPECT_NE(message.find("replay buffer 'preference' has an impossible position"),
            std::string::npos)
      << message;
  EXPECT_TRUE(state_of(other.world()) == before) << "a refused file changed the learner";
  EXPECT_EQ(other.world().tick(), 0u);
}

TEST_F(Checkpoints, SavingWhileAnActorGradientIsPendingIsRefused) {
  const Pipeline pipeline = ohp_learner();
  PipelineRun run(pipeline, nullptr);
  run.world().resource<ActorGradient>().state = ActorGradient::State::ready;
  const std::string file = (dir_ / "mid.safetensors").string();
  try {
    learn::save_checkpoint(file, run.world());
    ADD_FAILURE() << "saved in the middle of an iteration";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("an actor gradient is waiting for actor_step"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

// the learner's update modules as listed, on filled buffers, for 3 iterations: the error, or ""
std::string run_error(const std::string& modules, Pipeline* kept = nullptr,
                      std::unique_ptr<PipelineRun>* run_out = nullptr) {
  const std::string text =
      "run: {entities: 0, ticks: 1, seed: 9}\n"
      "systems:\n"
      "  - {name: setup, type: learner_setup, params: {observation_size: 3, action_size: 2,\n"
      "     hidden: [8], seed: 4}}\n"
      "  - {name: buffers, type: replay_buffers, params: {observation_size: 3, action_size: 2,\n"
      "     online_capacity: 500, preference_capacity: 500}}\n"
      "  - {name: sample, type: replay_sample, params: {batch_size: 16}}\n" +
      modules;
  Pipeline local;
  Pipeline& pipeline = kept != nullptr ? *kept : local;
  pipeline = load_pipeline_text(text, "handoff.yaml", builtin_registry());
  auto run = std::make_unique<PipelineRun>(pipeline, nullptr);
  fill(run->world());
  std::string error;
  try {
    run->run(3);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (run_out != nullptr) *run_out = std::move(run);
  return error;
}

const char* const kBase = "  - {name: base, type: base_rl_update}\n";
const char* const kGuided = "  - {name: guided, type: gate_guided_actor_update}\n";
const char* const kStep = "  - {name: actor_step, type: actor_step}\n";

TEST(ActorGradientHandOff, AGradientNobodyAppliesIsAnError) {
  const std::string error = run_error(std::string(kBase) + kGuided);
  EXPECT_NE(error.find("was never applied: add actor_step"), std::string::npos) << error;
}

TEST(ActorGradientHandOff, EveryIterationTakesExactlyOneActorStepOnTheSumOfItsTerms) {
  Pipeline pipeline;
  std::unique_ptr<PipelineRun> run;
  const char* const gate = "  - {name: preference_gate, type: preference_gate_update}\n";
  ASSERT_EQ(run_error(std::string(kBase) + gate + kGuided + kStep, &pipeline, &run), "");
  const ActorNetwork& actor = run->world().resource<ActorNetwork>();
  EXPECT_EQ(actor.iterations, 3);
  EXPECT_EQ(actor.optimizer.steps(), 3);
  const ActorGradient& gradient = run->world().resource<ActorGradient>();
  EXPECT_EQ(gradient.state, ActorGradient::State::empty);
  EXPECT_FALSE(gradient.kept.kept()) << "base's kept sample was differentiated and spent";
  EXPECT_EQ(gradient.tick, 2u) << "the last tick's terms";
  // the guided term and the gate took base's sample, never one of their own
  EXPECT_EQ(gradient.guided_noise.size(), 0);
  EXPECT_EQ(run->world().resource<GateNetwork>().noise.size(), 0);
  EXPECT_EQ(gradient.skipped, 0);
  for (float g : gradient.values) ASSERT_EQ(g, 0.0f) << "actor_step clears what it applied";
}

TEST(ActorGradientHandOff, EitherTermAloneAlsoTrainsTheActor) {
  EXPECT_EQ(run_error(std::string(kBase) + kStep), "");
  EXPECT_EQ(run_error(std::string(kGuided) + kStep), "");  // the gate as initialised
}

// Column blocks and critic members run as parallel jobs under tbb; the result must be the
// serial executor's, bit for bit, whatever the worker count.
TEST(LearnerWorkers, TwoWorkersGiveTheSerialResultBitForBit) {
  const std::vector<ConfigOverride> blocks = {{"systems.setup.params.batch_blocks", "3", ""}};
  std::vector<ConfigOverride> parallel = blocks;
  parallel.push_back({"run.executor", "tbb", ""});
  parallel.push_back({"run.workers", "2", ""});
  const Pipeline serial_pipeline = ohp_learner("[16, 16]", blocks);
  const Pipeline parallel_pipeline = ohp_learner("[16, 16]", parallel);
  PipelineRun serial(serial_pipeline, nullptr), two(parallel_pipeline, nullptr);
  fill(serial.world());
  fill(two.world());
  serial.run(30);
  two.run(30);
  EXPECT_EQ(serial.world().resource<ActorNetwork>().iterations, 30);
  EXPECT_TRUE(state_of(serial.world()) == state_of(two.world()));
  EXPECT_EQ(state_of(serial.world()).actor, state_of(two.world()).actor);
  EXPECT_EQ(state_of(serial.world()).critic, state_of(two.world()).critic);
}

}  // namespace
}  // namespace ohprl
