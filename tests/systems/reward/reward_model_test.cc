// The classifier's file and loss: a model survives a round trip bit for bit; a damaged, truncated,
// foreign or newer file is refused with a message naming it; the binary cross entropy matches
// its formula, stays finite for large logits, and its gradient matches finite differences.
#include "systems/reward/reward_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "engine/core/errors.h"
#include "engine/core/random.h"
#include "engine/nn/safetensors.h"
#include "systems/reward/classifier_training.h"
#include "systems/reward/reward_labels.h"

namespace ohprl {
namespace {

namespace fs = std::filesystem;

class RewardModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ohprl-reward-model-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    path_ = (dir_ / "model.safetensors").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static RewardModel random_model() {
    RewardModel m("sensors", {{"flange_force", 0, 3}, {"object1_in_object0", 3, 3}}, {8, 8});
    RandomStream rng(3);
    m.network().initialize(m.parameters(), rng);
    for (std::size_t k = 0; k < 6; ++k) {
      m.mean[k] = static_cast<float>(rng.uniform(-1, 1));
      m.inv_std[k] = static_cast<float>(rng.uniform(0.5, 2));
    }
    m.threshold = 0.8;
    return m;
  }

  void expect_refused(const std::string& fragment) {
    try {
      (void)load_reward_model(path_);
      FAIL() << "accepted a file that should say: " << fragment;
    } catch (const RuntimeError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path_), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(RewardModelFile, RoundTripGivesTheSameProbabilities) {
  const RewardModel m = random_model();
  save_reward_model(path_, m);
  const RewardModel back = load_reward_model(path_);
  EXPECT_EQ(describe_features(back.features()), "flange_force:3,object1_in_object0:3");
  EXPECT_EQ(back.hidden(), m.hidden());
  EXPECT_DOUBLE_EQ(back.threshold, 0.8);
  nn::MlpTape<float> tape;
  nn::Matrix<float> scratch;
  RandomStream rng(5);
  for (int i = 0; i < 20; ++i) {
    double row[6];
    for (double& v : row) v = rng.uniform(-2, 2);
    EXPECT_EQ(back.probability(row, tape, scratch), m.probability(row, tape, scratch));
  }
}

TEST_F(RewardModelFile, AFlippedBitIsCaughtByTheChecksum) {
  save_reward_model(path_, random_model());
  std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(-5, std::ios::end);  // inside the last tensor's bytes
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  f.seekp(-5, std::ios::end);
  f.write(&c, 1);
  f.close();
  expect_refused("checksum");
}

TEST_F(RewardModelFile, AnEditedThresholdOrSizeIsCaughtByTheChecksum) {
  save_reward_model(path_, random_model());
  const nn::SafetensorsFile saved(path_);
  std::vector<nn::TensorRecord> tensors;
  for (const std::string& name : saved.names()) tensors.push_back(saved.record(name));
  std::map<std::string, std::string> meta = saved.metadata();
  meta["threshold"] = "0.51";
  nn::write_safetensors(path_, tensors, meta);
  expect_refused("checksum");
  meta = saved.metadata();
  meta["features"] = "flange_force:3,object1_in_object0:100000000";
  nn::write_safetensors(path_, tensors, meta);
  expect_refused("checksum");
}

TEST(RewardModelSizes, MalformedOrOversizedFeatureListsAreRefused) {
  for (const char* bad : {"x:-1", "x:0", "x:8x", "x", ":3", "x:100000000"}) {
    EXPECT_THROW((void)parse_features(bad), std::invalid_argument) << bad;
  }
  EXPECT_EQ(parse_features("a:2,b:1").back().offset, 2u);
}

TEST_F(RewardModelFile, AModelWithNonFiniteWeightsIsNotWritten) {
  RewardModel m = random_model();
  m.parameters().values()[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(save_reward_model(path_, m), RuntimeError);
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(RewardModelFile, ATruncatedFileIsRefused) {
  save_reward_model(path_, random_model());
  fs::resize_file(path_, fs::file_size(path_) - 40);
  try {
    (void)load_reward_model(path_);
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
  }
}

TEST_F(RewardModelFile, ALabelFileOrANewerVersionIsNotAModel) {
  RewardLabels labels;
  labels.source = "sensors";
  labels.features = {{"x", 0, 1}};
  labels.width = 1;
  labels.append(std::vector<double>{0.5}.data(), true, 0);
  write_reward_labels(path_, labels);
  expect_refused("not a reward classifier (format 'ohprl-reward-labels')");
  nn::write_safetensors(path_, {nn::tensor("x", std::vector<float>{1.0f}, {1})},
                        {{"format", kRewardModelFormat}, {"version", "99"}});
  expect_refused("version 99");
}

TEST(RewardLabelFile, RoundTripAndLabelsOtherThanZeroOrOneAreRefused) {
  const fs::path dir = fs::temp_directory_path() / ("ohprl-labels-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "labels.safetensors").string();
  RewardLabels l;
  l.source = "sensors";
  l.features = {{"a", 0, 2}, {"b", 2, 1}};
  l.width = 3;
  l.label_source = "detector";
  l.pipeline = "p.yaml";
  const double rows[2][3] = {{1, 2, 3}, {4, 5, 6}};
  l.append(rows[0], false, 7);
  l.append(rows[1], true, 8);
  write_reward_labels(path, l);
  const RewardLabels back = read_reward_labels(path);
  EXPECT_EQ(back.rows, l.rows);
  EXPECT_EQ(back.labels, l.labels);
  EXPECT_EQ(back.episodes, l.episodes);
  EXPECT_EQ(back.width, 3u);
  EXPECT_EQ(back.label_source, "detector");
  EXPECT_EQ(back.positives(), 1u);

  nn::write_safetensors(path,
                        {nn::tensor("features", std::vector<double>{1.0}, {1, 1}),
                         nn::tensor("label", std::vector<std::int64_t>{2}, {1}),
                         nn::tensor("episode", std::vector<std::int64_t>{0}, {1})},
                        {{"format", kRewardLabelFormat},
                         {"version", "1"},
                         {"source", "sensors"},
                         {"features", "x:1"},
                         {"label_source", "detector"},
                         {"pipeline", "p"}});
  try {
    (void)read_reward_labels(path);
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("not 0 or 1"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(BinaryCrossEntropy, MatchesItsFormulaStaysFiniteAndItsGradientMatchesFiniteDifferences) {
  nn::Matrix<float> z(1, 6);
  z << -3.0f, -0.5f, 0.0f, 0.7f, 2.5f, 4.0f;
  const std::vector<float> y = {0, 1, 1, 0, 1, 0};
  nn::Matrix<float> grad;
  const double loss = binary_cross_entropy(z, y, &grad);
  double expected = 0;
  for (int c = 0; c < 6; ++c) {
    const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(z(0, c))));
    expected -= y[static_cast<std::size_t>(c)] * std::log(p) +
                (1 - y[static_cast<std::size_t>(c)]) * std::log(1 - p);
  }
  EXPECT_NEAR(loss, expected / 6, 1e-9);
  const float eps = 1.0f / 256;  // exact in float, so z +- eps is exact
  for (int c = 0; c < 6; ++c) {
    nn::Matrix<float> up = z, down = z;
    up(0, c) += eps;
    down(0, c) -= eps;
    const double numeric =
        (binary_cross_entropy(up, y, nullptr) - binary_cross_entropy(down, y, nullptr)) / (2 * eps);
    EXPECT_NEAR(grad(0, c), numeric, 1e-5) << "logit " << c;
  }
  nn::Matrix<float> huge(1, 2);
  huge << -200.0f, 200.0f;
  const double extreme = binary_cross_entropy(huge, {1, 0}, &grad);
  EXPECT_NEAR(extreme, 200.0, 1e-6);  // log(1 + e^200) without overflow
  EXPECT_TRUE(grad.allFinite());
}

}  // namespace
}  // namespace ohprl
