// make_fuzz_seeds DIR: writes small valid files of every kind the file targets read, one folder
// per target (DIR/<target>/), for scripts/fuzz.sh to start their corpora from (beside the
// shipped pipelines and reward model). Small, so that mutations reach every check quickly.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "bridge/robot_protocol.h"
#include "components/replay.h"
#include "engine/core/random.h"
#include "engine/nn/safetensors.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "fuzz/tiny_learner.h"
#include "systems/learn/checkpoint.h"
#include "systems/learn/demonstrations.h"
#include "systems/register_builtin.h"
#include "systems/reward/reward_labels.h"
#include "systems/reward/reward_model.h"

namespace {

using namespace ohprl;
namespace fs = std::filesystem;

void write_checkpoints(const fs::path& dir) {
  const Pipeline pipeline =
      load_pipeline_text(fuzz::kTinyLearnerPipeline, "tiny-learner.yaml", builtin_registry());
  PipelineRun run(pipeline, nullptr);
  learn::save_checkpoint((dir / "empty.safetensors").string(), run.world());
  RandomStream rng(5);
  ReplayRing& online = run.world().resource<OnlineBuffer>().ring;
  ReplayRing& prefs = run.world().resource<PreferenceBuffer>().ring;
  for (int i = 0; i < 11; ++i) {  // the online ring wraps, the preference ring does not
    double s[3], n[3], a[2], w[2];
    for (double* v : {s, n}) {
      for (int k = 0; k < 3; ++k) v[k] = rng.uniform(-1, 1);
    }
    for (double* v : {a, w}) {
      for (int k = 0; k < 2; ++k) v[k] = rng.uniform(-1, 1);
    }
    online.push(s, a, nullptr, rng.uniform(), i % 5 == 0, n);
    if (i < 5) prefs.push(s, a, w, rng.uniform(), false, n);
  }
  run.run(12);
  learn::save_checkpoint((dir / "trained.safetensors").string(), run.world());
}

void write_demonstrations(const fs::path& dir) {
  learn::Demonstrations d;
  d.observation_size = fuzz::kTinyObservationSize;
  d.action_size = fuzz::kTinyActionSize;
  d.observation_layout = "tcp_position:2,gripper_width:1";
  const double o[3] = {0.1, -0.2, 0.04}, a[2] = {0.5, -1.0}, next[3] = {0.12, -0.2, 0.03};
  for (int i = 0; i < 3; ++i) d.append(o, a, i == 2 ? 1.0 : 0.0, i == 2, next);
  learn::write_demonstrations((dir / "three.safetensors").string(), d);
}

void write_labels(const fs::path& dir) {
  RewardLabels l;
  l.source = "sensors";
  l.features = parse_features("flange_force:2,object1_in_object0:1");
  l.label_source = "detector";
  l.pipeline = "pipelines/press_bell_classifier.yaml";
  l.width = 3;
  const double rows[4][3] = {{0, 1, 2}, {0.5, 0.25, 1}, {-1, 0, 0}, {3, 2, 1}};
  for (int i = 0; i < 4; ++i) l.append(rows[i], i % 2 == 1, i / 2);
  write_reward_labels((dir / "four.safetensors").string(), l);
}

void write_model(const fs::path& dir) {
  RewardModel m("sensors", parse_features("flange_force:2,object1_in_object0:1"), {4});
  RandomStream rng(3);
  m.network().initialize(m.parameters(), rng);
  for (std::size_t k = 0; k < m.input_size(); ++k) {
    m.mean[k] = static_cast<float>(rng.uniform(-1, 1));
    m.inv_std[k] = static_cast<float>(rng.uniform(0.5, 2));
  }
  save_reward_model((dir / "tiny.safetensors").string(), m);
}

void write_plain_safetensors(const fs::path& dir) {
  // every dtype, a scalar and an empty tensor, with checksums and without (another tool's file)
  std::vector<nn::TensorRecord> t = {
      nn::tensor("a/f32", std::vector<float>{1, 2, 3, 4, 5, 6}, {2, 3}),
      nn::tensor("b/f64", std::vector<double>{0.5}, {}),
      nn::tensor("c/i64", std::vector<std::int64_t>{7, -8}, {2}),
      nn::tensor("d/empty", std::vector<float>{}, {0, 4})};
  nn::TensorRecord bytes{"e/u8", nn::DType::u8, {3}, {1, 2, 255}};
  t.push_back(bytes);
  nn::write_safetensors((dir / "dtypes.safetensors").string(), t, {{"format", "test"}});
  nn::write_safetensors((dir / "unchecked.safetensors").string(), t, {}, nn::Checksums::skip);
}

// one of each robot protocol message, encoded
void write_robot_messages(const fs::path& dir) {
  using namespace bridge;
  HelloReply hello;
  hello.robot = {
      "sim", {0.3, -0.3, 0.0}, {0.7, 0.3, 0.4}, 0.05, 500, 0.5, {{"wrist", "rgb8", 2, 2}}, true};
  RobotState state;
  state.tcp_pose = {0.5, 0, 0.3, 1, 0, 0, 0};
  CameraFrames frames;
  frames.frames = {{"wrist", "rgb8", 2, 2, 0.1, std::vector<std::uint8_t>(12, 9)}};
  const std::vector<Message> messages = {
      Hello{kProtocolMajor, kProtocolMinor, "seed"},
      hello,
      StateRequest{},
      state,
      ImpedanceTarget{1, {0.5, 0, 0.2, 0, 0, 0, 1}, {2000, 2000, 2000, 150, 150, 150}},
      GripperCommand{0.02, 0.1, 20},
      ResetCommand{{0, -0.8, 0, -2.4, 0, 1.6, 0.8}, 30},
      ClearError{},
      CameraRequest{{"wrist"}},
      frames,
      SimStateRequest{},
      SimState{{{"ball", {0.5, 0, 0.03, 0, 0, 0, 1}}}},
      Reply{1, true, true, ""}};
  for (const Message& m : messages) {
    const std::vector<std::uint8_t> bytes = encode(m);
    std::ofstream(dir / (std::string(message_type(m)) + ".msgpack"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds DIR\n");
    return 2;
  }
  try {
    const fs::path root = argv[1];
    const auto folder = [&root](const char* target) {
      fs::create_directories(root / target);
      return root / target;
    };
    write_checkpoints(folder("checkpoint"));
    write_demonstrations(folder("demonstrations"));
    write_labels(folder("reward_labels"));
    write_model(folder("reward_model"));
    write_plain_safetensors(folder("safetensors"));
    write_robot_messages(folder("robot_protocol"));
    // the safetensors reader sees every kind of file
    for (const char* kind : {"checkpoint", "demonstrations", "reward_labels", "reward_model"}) {
      for (const fs::directory_entry& e : fs::directory_iterator(root / kind)) {
        fs::copy_file(
            e.path(),
            root / "safetensors" / (std::string(kind) + "-" + e.path().filename().string()),
            fs::copy_options::overwrite_existing);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
