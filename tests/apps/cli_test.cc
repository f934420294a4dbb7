// The ohprl program end to end: exit codes, outputs, repeating a run from its resolved file,
// and a clean stop on SIGTERM.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "engine/nn/gemm_backend.h"
#include "engine/nn/safetensors.h"
#include "tests/support/shell_command.h"

namespace {

namespace fs = std::filesystem;

using ohprl::testing::read_whole_file;
using ohprl::testing::run_command;
using Result = ohprl::testing::CommandResult;

Result ohprl(const std::string& args) {
  return run_command(std::string(OHPRL_BINARY) + " " + args);
}

std::string read_file(const std::string& path) {
  return read_whole_file(path);
}

std::string pipeline(const std::string& name) {
  return std::string(OHPRL_SOURCE_DIR) + "/pipelines/" + name;
}

// Starts `ohprl ARGS` (output discarded), waits until OUT/pipeline.yaml exists (written before the
// first tick) and then `running` longer, sends SIGTERM; the exit code, or -1 when the run never
// started or did not exit normally.
int stopped_by_sigterm(const std::vector<std::string>& args, const std::string& out,
                       std::chrono::milliseconds running) {
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>("ohprl")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(OHPRL_BINARY, argv.data());
    ::_exit(99);
  }
  for (int i = 0; i < 2400 && !fs::exists(out + "/pipeline.yaml"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  const bool started = fs::exists(out + "/pipeline.yaml");
  if (started) std::this_thread::sleep_for(running);
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  return started && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("ohprl-cli-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(Cli, HelpListsOnlyWorkingCommandsAndEachHasHelp) {
  const Result help = ohprl("help");
  EXPECT_EQ(help.code, 0);
  for (const char* command :
       {"validate", "profile", "run", "demos", "train", "eval", "beta-field", "record-rewards",
        "reward-classifier", "systems", "methods", "experiment", "encoder"}) {
    // the name, then at least two spaces: a long name never runs into its summary
    EXPECT_NE(help.output.find("  " + std::string(command) + "  "), std::string::npos) << command;
    const Result own = ohprl(std::string(command) + " --help");
    EXPECT_EQ(own.code, 0) << command;
    EXPECT_NE(own.output.find("usage: ohprl " + std::string(command)), std::string::npos);
  }
  EXPECT_EQ(ohprl("").code, 2);
  EXPECT_EQ(ohprl("fly").code, 2);
  EXPECT_EQ(ohprl("run").code, 2);  // missing PIPELINE
  EXPECT_EQ(ohprl("validate " + pipeline("demo/reach.yaml") + " --bogus").code, 2);
}

TEST_F(Cli, ValidateExitsZeroOnAGoodFileAndTwoWithFileLineColumnOnABadOne) {
  const Result good = ohprl("validate " + pipeline("demo/reach.yaml"));
  EXPECT_EQ(good.code, 0) << good.output;
  // six systems and the observe phase's run after resets (observe@reset)
  EXPECT_NE(good.output.find("ok, 7 systems"), std::string::npos) << good.output;

  const std::string bad = dir_ + "/bad.yaml";
  std::ofstream(bad) << "include: " << pipeline("demo/reach_base.yaml") << "\n"
                     << "systems:\n  - name: policy\n    params: {kp: -3}\n";
  const Result result = ohprl("validate " + bad);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.output.find(bad + ":4:18: error: systems[policy].params.kp: value -3.0 is out "
                                     "of range"),
            std::string::npos)
      << result.output;

  const Result missing = ohprl("validate " + dir_ + "/nothing.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("cannot open the pipeline file"), std::string::npos);
}

TEST_F(Cli, EncoderTrainsOnAVisionPipelinesFramesAndExportsToOnnxThatThePipelineRuns) {
  // the ONNX file's folder does not exist yet: it is made
  const std::string encoder = dir_ + "/tiny_encoder.safetensors", onnx = dir_ + "/onnx/tiny.onnx";
  const Result trained =
      ohprl("encoder train " + pipeline("press_bell_vision.yaml") +
            " --policy frames_expert --steps 60 --epochs 1 --batch 8 --out " + encoder);
  ASSERT_EQ(trained.code, 0) << trained.output;
  EXPECT_NE(trained.output.find("60 frames of 3 cameras at 64x64, 6 labels"), std::string::npos)
      << trained.output;
  EXPECT_NE(trained.output.find("object1_from_tcp[2]  R^2"), std::string::npos) << trained.output;
  std::ifstream report(dir_ + "/tiny_encoder.report.yaml");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("encoder: tiny_encoder@"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("holdout_mean_r2: "), std::string::npos) << text.str();

  const Result exported = ohprl("encoder export " + encoder + " " + onnx);
  ASSERT_EQ(exported.code, 0) << exported.output;
  EXPECT_NE(exported.output.find("output features [N, 64]"), std::string::npos) << exported.output;
  // both encoders in the vision pipeline, prepared as a run is
  for (const std::string& file : {encoder, onnx}) {
    const Result valid = ohprl("validate " + pipeline("press_bell_vision.yaml") +
                               " --set systems.encoder.params.encoder=" + file);
    EXPECT_EQ(valid.code, 0) << valid.output;
  }
  EXPECT_EQ(ohprl("encoder train " + pipeline("press_bell_vision.yaml") + " --out x.bin").code, 2);
  const Result focus = ohprl("encoder train " + pipeline("press_bell_vision.yaml") +
                             " --focus travel:5 --out " + encoder);
  EXPECT_EQ(focus.code, 2) << focus.output;
  EXPECT_NE(focus.output.find("--focus LABEL:FROM:TO (FROM <= TO), not 'travel:5'"),
            std::string::npos)
      << focus.output;
  const Result missing = ohprl("validate " + pipeline("press_bell_vision.yaml") +
                               " --set systems.encoder.params.encoder=" + dir_ + "/none.onnx");
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("press_bell_vision.yaml:"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("no encoder file"), std::string::npos) << missing.output;
}

TEST_F(Cli, EncoderFramesWritesWhatEachCameraSeesAsPictures) {
  const std::string out = dir_ + "/frames";
  const Result r = ohprl("encoder frames " + pipeline("press_bell_vision.yaml") +
                         " --policy frames_expert --steps 20 --every 10 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("9 pictures in"), std::string::npos) << r.output;  // ticks 0, 10, 20
  for (const char* camera : {"wrist", "front", "side"}) {
    const cv::Mat picture = cv::imread(out + "/tick-000010_" + camera + ".png");
    ASSERT_FALSE(picture.empty()) << camera;
    EXPECT_EQ(picture.cols, 64);
    EXPECT_EQ(picture.rows, 64);
    // a rendered scene, not a blank picture
    cv::Scalar mean, spread;
    cv::meanStdDev(picture, mean, spread);
    EXPECT_GT(spread[0] + spread[1] + spread[2], 5.0) << camera;
  }
  // a camera of its own size, set from the command line: its picture has it, and an encoder
  // (one image size) refuses to train on the mixed views
  const std::string side_smaller =
      " --set 'systems.cameras.params.per_camera=[{camera: side, width: 32, height: 24}]'";
  const Result sized =
      ohprl("encoder frames " + pipeline("press_bell_vision.yaml") +
            " --policy frames_expert --steps 10 --every 10 --out " + out + "/sized" + side_smaller);
  ASSERT_EQ(sized.code, 0) << sized.output;
  const cv::Mat side = cv::imread(out + "/sized/tick-000010_side.png");
  EXPECT_EQ(side.cols, 32);
  EXPECT_EQ(side.rows, 24);
  EXPECT_EQ(cv::imread(out + "/sized/tick-000010_front.png").cols, 64);
  const Result mixed = ohprl("encoder train " + pipeline("press_bell_vision.yaml") +
                             " --policy frames_expert --steps 10 --epochs 1 --out " + dir_ +
                             "/mixed.safetensors" + side_smaller);
  EXPECT_EQ(mixed.code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("an encoder trains on images of one size; camera wrist is 64x64, "
                              "side 32x24"),
            std::string::npos)
      << mixed.output;
  const Result none = ohprl("encoder frames " + pipeline("press_bell.yaml") +
                            " --mode evaluate --out " + out);  // the state pipeline: no cameras
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("it has no rgb_camera system"), std::string::npos) << none.output;
}

TEST_F(Cli, RunWritesItsOutputsAndTheResolvedFileRepeatsIt) {
  const std::string first = dir_ + "/first", second = dir_ + "/second";
  const Result a = ohprl("run " + pipeline("demo/reach.yaml") + " --ticks 400 --out " + first);
  ASSERT_EQ(a.code, 0) << a.output;
  for (const char* f : {"pipeline.yaml", "metrics.csv", "summary.json", "profile.txt",
                        "profile.csv", "plots/success_rate.png", "plots/episode_length.png"}) {
    EXPECT_TRUE(fs::exists(first + "/" + f)) << f;
  }
  EXPECT_NE(read_file(first + "/pipeline.yaml").find("ticks: 400"), std::string::npos);

  const Result b = ohprl("run " + first + "/pipeline.yaml --out " + second);
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string metrics = read_file(first + "/metrics.csv");
  EXPECT_GT(metrics.size(), 100u);
  EXPECT_EQ(metrics, read_file(second + "/metrics.csv"));

  // the same seed under the serial executor gives the same episodes too
  const Result c = ohprl("run " + first + "/pipeline.yaml --executor serial --workers 1 --out " +
                         dir_ + "/serial");
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_EQ(metrics, read_file(dir_ + "/serial/metrics.csv"));

  // a different seed does not
  const Result d = ohprl("run " + first + "/pipeline.yaml --seed 77 --out " + dir_ + "/other");
  ASSERT_EQ(d.code, 0) << d.output;
  EXPECT_NE(metrics, read_file(dir_ + "/other/metrics.csv"));
}

TEST_F(Cli, RunRefusesAnOutputDirectoryThatHoldsFiles) {
  fs::create_directories(dir_ + "/used");
  std::ofstream(dir_ + "/used/keep.txt") << "precious";
  const Result r =
      ohprl("run " + pipeline("demo/reach.yaml") + " --ticks 5 --out " + dir_ + "/used");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(read_file(dir_ + "/used/keep.txt"), "precious");
}

TEST_F(Cli, ProfilePrintsATableAndWritesATrace) {
  const std::string trace = dir_ + "/trace.json";
  const Result r =
      ohprl("profile " + pipeline("demo/reach.yaml") + " --ticks 200 --workers 2 --trace " + trace);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* column : {"system", "share", "p50 us", "p99 us", "max us", "runs per worker"}) {
    EXPECT_NE(r.output.find(column), std::string::npos) << column;
  }
  // one row per system, each run on all 200 ticks
  for (const auto& [name, type] : {std::pair{"observe ", "reach_observe"},
                                   {"policy ", "pd_policy"},
                                   {"log ", "episode_log"}}) {
    const auto at = r.output.find("\n" + std::string(name));
    ASSERT_NE(at, std::string::npos) << name << "\n" << r.output;
    const std::string line = r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(type), std::string::npos) << line;
    EXPECT_NE(line.find(" 200 "), std::string::npos) << line;
  }
  EXPECT_NE(r.output.find("executor tbb with 2 worker(s)"), std::string::npos) << r.output;
  const std::string json = read_file(trace);
  EXPECT_EQ(json.rfind("{\"displayTimeUnit\"", 0), 0u);
  EXPECT_NE(json.find("\"ph\":\"X\""), std::string::npos);
  EXPECT_TRUE(fs::exists(trace + ".pipeline.yaml"));
}

TEST_F(Cli, SigtermStopsARunAtATickBoundaryAndKeepsItsOutputs) {
  const std::string out = dir_ + "/stopped";
  EXPECT_EQ(
      stopped_by_sigterm({"run", pipeline("demo/reach.yaml"), "--ticks", "100000000", "--out", out},
                         out, std::chrono::milliseconds(500)),
      130);
  const std::string summary = read_file(out + "/summary.json");
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos) << summary;
  const std::string metrics = read_file(out + "/metrics.csv");
  EXPECT_EQ(metrics.rfind("end_tick,", 0), 0u);
  EXPECT_EQ(metrics.back(), '\n');  // whole lines only
  EXPECT_TRUE(fs::exists(out + "/profile.txt"));
}

TEST_F(Cli, ExpertEpisodesWithJsonVideoAndAnExactRepeat) {
  const std::string out = dir_ + "/bell", json = dir_ + "/bell.json", video = dir_ + "/bell.mp4";
  const Result r = ohprl("run " + pipeline("tasks/press_bell.yaml") +
                         " --policy expert --episodes 3 --seed 4 --json " + json + " --video " +
                         video + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("3 episodes, success rate 100.0%, mean execution time"),
            std::string::npos)
      << r.output;
  const std::string summary = read_file(json);
  EXPECT_EQ(summary.rfind("{\"episodes\": 3, \"success_rate\": 1.0, \"mean_time_s\": ", 0), 0u)
      << summary;
  // one frame per control step plus the first, rendered (not blank)
  cv::VideoCapture capture(video);
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  double brightest = 0;
  for (cv::Mat frame; capture.read(frame); ++frames) {
    double low, high;
    cv::minMaxLoc(frame.reshape(1), &low, &high);
    brightest = std::max(brightest, high - low);
  }
  const std::string ticks = read_file(out + "/summary.json");
  const auto at = ticks.find("\"ticks\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(frames, std::stoi(ticks.substr(at + 9)) + 1);
  EXPECT_GT(brightest, 100.0) << "the frames are flat";
  EXPECT_FALSE(fs::exists(dir_ + "/bell.partial.mp4"));
  // the resolved file keeps the policies, the chosen one and the episode count
  const std::string resolved = read_file(out + "/pipeline.yaml");
  EXPECT_NE(resolved.find("policy: expert"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("episodes: 3"), std::string::npos);
  const Result again = ohprl("run " + out + "/pipeline.yaml --out " + dir_ + "/again");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(read_file(out + "/metrics.csv"), read_file(dir_ + "/again/metrics.csv"));

  const Result unknown = ohprl("run " + pipeline("tasks/press_bell.yaml") +
                               " --policy oracle --out " + dir_ + "/unknown");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("unknown policy 'oracle'"), std::string::npos) << unknown.output;
}

// sync mode: the same seed gives the same run to the bit (2 workers included), another does not
TEST_F(Cli, SyncTrainingRepeatsToTheBitForASeed) {
  const std::string base =
      "train " + pipeline("press_bell.yaml") + " --ticks 280 --demos 2 --workers 2";
  const Result first = ohprl(base + " --seed 1 --out " + dir_ + "/a");
  const Result same = ohprl(base + " --seed 1 --out " + dir_ + "/b");
  const Result other = ohprl(base + " --seed 2 --out " + dir_ + "/c");
  ASSERT_EQ(first.code, 0) << first.output;
  ASSERT_EQ(same.code, 0) << same.output;
  ASSERT_EQ(other.code, 0) << other.output;
  EXPECT_TRUE(read_file(dir_ + "/a/checkpoint.safetensors") ==
              read_file(dir_ + "/b/checkpoint.safetensors"));
  EXPECT_FALSE(read_file(dir_ + "/a/checkpoint.safetensors") ==
               read_file(dir_ + "/c/checkpoint.safetensors"));
}

TEST_F(Cli, Bf16SyncTrainingRepeatsToTheBitOnTwoWorkersAndIsNotFp32s) {
  if (!ohprl::nn::bf16_products_available()) GTEST_SKIP() << "no bf16 products on this machine";
  const std::string base = "train " + pipeline("press_bell.yaml") +
                           " --ticks 280 --demos 2 --workers 2 --seed 1 --out " + dir_;
  const std::string bf16 = " --set systems.learner.params.precision=bf16";
  const Result first = ohprl(base + "/a" + bf16);
  const Result same = ohprl(base + "/b" + bf16);
  const Result fp32 = ohprl(base + "/c");
  ASSERT_EQ(first.code, 0) << first.output;
  ASSERT_EQ(same.code, 0) << same.output;
  ASSERT_EQ(fp32.code, 0) << fp32.output;
  EXPECT_TRUE(read_file(dir_ + "/a/checkpoint.safetensors") ==
              read_file(dir_ + "/b/checkpoint.safetensors"));
  EXPECT_FALSE(read_file(dir_ + "/a/checkpoint.safetensors") ==
               read_file(dir_ + "/c/checkpoint.safetensors"));
  EXPECT_NE(read_file(dir_ + "/a/summary.json").find("\"learner_precision\": \"bf16\""),
            std::string::npos);
}

TEST_F(Cli, TrainCheckpointsEvaluatesAndResumes) {
  const std::string base =
      "train " + pipeline("press_bell.yaml") + " --ticks 300 --demos 3 --workers 2";
  const Result first = ohprl(base + " --seed 1 --out " + dir_ + "/a");
  ASSERT_EQ(first.code, 0) << first.output;
  for (const char* f : {"checkpoint.safetensors", "demos.safetensors", "pipeline.yaml",
                        "metrics.csv", "plots/success_rate.png", "profile.txt", "learner.csv",
                        "plots/learner_losses.png", "plots/beta.png"}) {
    EXPECT_TRUE(fs::exists(dir_ + "/a/" + f)) << f;
  }
  const std::string learner = read_file(dir_ + "/a/learner.csv");
  EXPECT_EQ(learner.rfind("tick,iterations,critic_loss,actor_loss,", 0), 0u)
      << learner.substr(0, 200);
  EXPECT_NE(learner.find("\n300,"), std::string::npos) << learner;  // a row every 100 ticks

  const Result eval =
      ohprl("eval " + dir_ + "/a/checkpoint.safetensors --episodes 2 --json " + dir_ +
            "/eval.json --out " + dir_ + "/eval --video " + dir_ + "/eval.mp4");
  ASSERT_EQ(eval.code, 0) << eval.output;
  EXPECT_NE(eval.output.find("2 episodes, success rate"), std::string::npos) << eval.output;
  EXPECT_NE(read_file(dir_ + "/eval.json").find("\"success_rate\""), std::string::npos);
  // the evaluation's own episodes only, not the training's the checkpoint keeps
  const std::string eval_metrics = read_file(dir_ + "/eval/metrics.csv");
  EXPECT_EQ(std::count(eval_metrics.begin(), eval_metrics.end(), '\n'), 3) << eval_metrics;
  cv::VideoCapture clip(dir_ + "/eval.mp4");
  ASSERT_TRUE(clip.isOpened());
  EXPECT_GE(clip.get(cv::CAP_PROP_FRAME_COUNT), 20);  // a frame per step of two episodes

  const Result field =
      ohprl("beta-field " + dir_ + "/a/checkpoint.safetensors --resolution 8 --out " + dir_ +
            "/beta.png --csv " + dir_ + "/beta.csv");
  ASSERT_EQ(field.code, 0) << field.output;
  EXPECT_FALSE(cv::imread(dir_ + "/beta.png").empty());
  const std::string cells = read_file(dir_ + "/beta.csv");
  EXPECT_EQ(std::count(cells.begin(), cells.end(), '\n'), 1 + 64) << cells.substr(0, 200);
  EXPECT_EQ(ohprl("beta-field " + dir_ + "/a/checkpoint.safetensors").code, 2);  // no --out
  // a checkpoint moved away from its run's pipeline.yaml: said so, not a crash
  fs::copy_file(dir_ + "/a/checkpoint.safetensors", dir_ + "/alone.safetensors");
  const Result alone = ohprl("eval " + dir_ + "/alone.safetensors --episodes 1");
  EXPECT_EQ(alone.code, 2) << alone.output;
  EXPECT_NE(alone.output.find("no pipeline.yaml beside it"), std::string::npos) << alone.output;
  // the run's directory stands for its checkpoint; a directory without one is said so
  const Result by_directory = ohprl("eval " + dir_ + "/a --episodes 1 --out " + dir_ + "/eval_dir");
  ASSERT_EQ(by_directory.code, 0) << by_directory.output;
  EXPECT_NE(by_directory.output.find("1 episodes, success rate"), std::string::npos)
      << by_directory.output;
  // --sample: the policy acts as in training (OHP-RL samples), written in the evaluation's
  // pipeline, and the mean action stays the default
  const Result sampled =
      ohprl("eval " + dir_ + "/a --sample --episodes 1 --out " + dir_ + "/eval_sampled");
  ASSERT_EQ(sampled.code, 0) << sampled.output;
  const std::string sampled_pipeline = read_file(dir_ + "/eval_sampled/pipeline.yaml");
  const std::string mean_pipeline = read_file(dir_ + "/eval_dir/pipeline.yaml");
  const auto learned_mode = [](const std::string& text) {
    const std::size_t at = text.find("type: learned_policy");
    const std::size_t mode = text.find("mode: ", at);
    return text.substr(mode + 6, text.find_first_of(",}\n", mode) - mode - 6);
  };
  EXPECT_EQ(learned_mode(sampled_pipeline), "sample") << sampled_pipeline.substr(0, 3000);
  EXPECT_EQ(learned_mode(mean_pipeline), "mean");
  fs::create_directories(dir_ + "/empty_run");
  const Result empty = ohprl("eval " + dir_ + "/empty_run --episodes 1");
  EXPECT_EQ(empty.code, 2) << empty.output;
  EXPECT_NE(empty.output.find("without checkpoint.safetensors"), std::string::npos) << empty.output;

  const Result resumed = ohprl("train --resume " + dir_ + "/a --ticks 400");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("400 ticks"), std::string::npos) << resumed.output;
  EXPECT_EQ(ohprl("train --resume " + dir_ + "/nothing").code, 2);
}

// Evaluation, demonstrations and the beta field are modes of the pipeline file, not lists of
// system names in the program: a training pipeline whose systems are all named otherwise than
// pipelines/base/ohp.yaml's, with modes of its own, trains, evaluates and draws its gate.
TEST_F(Cli, EvalRunsOnAPipelineWhoseSystemsAreNamedDifferently) {
  const std::string file = dir_ + "/renamed.yaml";
  std::ofstream(file) << "include: " << pipeline("tasks/press_bell.yaml") << "\n"
                      << R"(
run: {policy: mine, training: sync, updates_per_step: 1}
policies:
  mine: {type: learned_policy, params: {mode: sample}}
systems:
  - {name: guide, type: press_bell_expert, params: {output: reference}}
  - {name: person, type: simulated_operator, after: [unsafe_check, guide],
     params: {mode: trajectory, reaction_delay: 2, min_segment: 3, max_segment: 20}}
  - {name: arbiter, params: {operator: true}}
  - {name: log, params: {interventions: true}}
  - {name: keep, type: transition_recorder, before: [reset]}
  - {name: nets, type: learner_setup, params: {observation_size: 0, action_size: 0,
     hidden: [32, 32]}}
  - {name: memory, type: replay_buffers, params: {observation_size: 0, action_size: 0,
     online_capacity: 5000, preference_capacity: 5000}}
  - {name: draw, type: replay_sample, params: {batch_size: 32, start_after: 64}}
  - {name: critics, type: base_rl_update}
  - {name: calm_gate, type: online_gate_update}
  - {name: fit_gate, type: preference_gate_update}
  - {name: pull, type: gate_guided_actor_update, params: {lambda_pref: 20}}
  - {name: step, type: actor_step}
  - {name: share, type: policy_publish, period: 5}
modes:
  evaluate:
    policies:
      mine: {params: {mode: mean}}
    systems:
      - {name: person, enabled: false}
      - {name: guide, enabled: false}
      - {name: keep, enabled: false}
      - {name: memory, enabled: false}
      - {name: draw, enabled: false}
      - {name: critics, enabled: false}
      - {name: calm_gate, enabled: false}
      - {name: fit_gate, enabled: false}
      - {name: pull, enabled: false}
      - {name: step, enabled: false}
      - {name: share, enabled: false}
      - {name: arbiter, params: {operator: false}}
      - {name: log, params: {interventions: false}}
  demonstrate: {extends: [evaluate]}
)";
  const std::string run = dir_ + "/renamed";
  const Result train = ohprl("train " + file + " --ticks 200 --demos 2 --out " + run);
  ASSERT_EQ(train.code, 0) << train.output;
  const Result eval =
      ohprl("eval " + run + "/checkpoint.safetensors --episodes 2 --out " + dir_ + "/renamed-eval");
  ASSERT_EQ(eval.code, 0) << eval.output;
  EXPECT_NE(eval.output.find("2 episodes, success rate"), std::string::npos) << eval.output;
  // the evaluated pipeline: the person and the learner's updates are gone, the policy's mean acts
  const std::string resolved = read_file(dir_ + "/renamed-eval/pipeline.yaml");
  EXPECT_NE(resolved.find("Mode 'evaluate' is applied"), std::string::npos);
  const std::string evaluated = resolved.substr(0, resolved.find("\nmodes:"));  // the systems
  EXPECT_EQ(evaluated.find("name: person"), std::string::npos) << evaluated;
  EXPECT_EQ(evaluated.find("name: critics"), std::string::npos) << evaluated;
  EXPECT_NE(evaluated.find("mode: mean"), std::string::npos) << evaluated;
  const Result field = ohprl("beta-field " + run + "/checkpoint.safetensors --resolution 6 --out " +
                             dir_ + "/renamed-beta.png");
  EXPECT_EQ(field.code, 0) << field.output;
  EXPECT_NE(field.output.find("press_bell, vertical plane through the bell"), std::string::npos)
      << field.output;
  // a pipeline without an evaluate mode is refused, the modes it has named
  const Result none = ohprl("eval " + run + "/checkpoint.safetensors --pipeline " +
                            pipeline("tasks/press_bell.yaml") + " --out " + dir_ + "/none");
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("unknown mode 'evaluate'"), std::string::npos) << none.output;
}

// every method of pipelines/methods trains a few hundred steps, checkpoints, resumes from it,
// evaluates; its run says which method it was and every learner system's settings
// one test per method (each within the test timeout under the sanitizers): it trains with a
// learner update on every step from step 150 to 200, resumes to 250 and evaluates
class CliMethod : public Cli, public ::testing::WithParamInterface<std::string> {};

TEST_P(CliMethod, TrainsResumesAndEvaluates) {
  const std::string& m = GetParam();
  const Result list = ohprl("methods");
  ASSERT_EQ(list.code, 0) << list.output;
  EXPECT_NE(list.output.find("  " + m + " "), std::string::npos) << m << "\n" << list.output;
  const std::string run = dir_ + "/" + m;
  const Result train = ohprl("train " + pipeline("press_bell.yaml") + " --method " + m +
                             " --ticks 200 --demos 2 --set run.updates_per_step=1"
                             " --set systems.sample.params.start_after=150 --out " +
                             run);
  ASSERT_EQ(train.code, 0) << m << "\n" << train.output;
  const std::string summary = read_file(run + "/summary.json");
  EXPECT_NE(summary.find("\"method\": \"" + m + "\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"method_settings\""), std::string::npos);
  const std::string metrics = read_file(run + "/metrics.csv");
  EXPECT_NE(metrics.find("," + m + "\n"), std::string::npos) << m;
  EXPECT_NE(read_file(run + "/pipeline.yaml").find("method: " + m), std::string::npos);
  const Result resumed = ohprl("train --resume " + run + " --ticks 250");
  ASSERT_EQ(resumed.code, 0) << m << "\n" << resumed.output;
  const Result eval =
      ohprl("eval " + run + "/checkpoint.safetensors --episodes 1 --out " + run + "/eval");
  ASSERT_EQ(eval.code, 0) << m << "\n" << eval.output;
  EXPECT_NE(eval.output.find("1 episodes, success rate"), std::string::npos) << eval.output;
}

INSTANTIATE_TEST_SUITE_P(Methods, CliMethod,
                         ::testing::Values("ohp_rl", "hil_serl", "silri", "hg_dagger", "haco",
                                           "pvp_star", "ohp_rl_fixed_beta", "ohp_rl_off_target",
                                           "ohp_rl_without_rl"));

TEST_F(Cli, KeysWritesACurvePairAndNeverOverwritesOne) {
  const Result made = ohprl("keys " + dir_ + "/keys --name learner");
  ASSERT_EQ(made.code, 0) << made.output;
  const std::string pub = read_file(dir_ + "/keys/learner.pub");
  EXPECT_NE(pub.find("CURVE public key"), std::string::npos) << pub;
  EXPECT_EQ(std::filesystem::status(dir_ + "/keys/learner.key").permissions() &
                std::filesystem::perms::group_read,
            std::filesystem::perms::none);
  const Result again = ohprl("keys " + dir_ + "/keys --name learner");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("not overwritten"), std::string::npos) << again.output;
  EXPECT_EQ(read_file(dir_ + "/keys/learner.pub"), pub);
}

TEST_F(Cli, AnUnknownMethodIsRefusedByName) {
  const Result unknown =
      ohprl("train " + pipeline("press_bell.yaml") + " --method hal --out " + dir_ + "/hal");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("unknown method 'hal'"), std::string::npos) << unknown.output;
}

TEST_F(Cli, RewardLabelsTrainAClassifierThatRewardsTrainingAndEvaluationScores) {
  EXPECT_EQ(ohprl("record-rewards " + pipeline("press_bell.yaml") + " --episodes 2 --out " + dir_ +
                  "/none.safetensors")
                .code,
            2);  // no reward_features to label
  const std::string labels = dir_ + "/labels.safetensors", model = dir_ + "/model.safetensors";
  const Result record = ohprl("record-rewards " + pipeline("press_bell_classifier.yaml") +
                              " --policy noisy_expert --episodes 40 --out " + labels);
  ASSERT_EQ(record.code, 0) << record.output;
  EXPECT_NE(record.output.find("(40 successes) from 40 episodes"), std::string::npos)
      << record.output;  // the noisy expert still presses every time
  EXPECT_NE(read_file(labels).find("ohprl-reward-labels"), std::string::npos);
  const Result trained = ohprl("reward-classifier train " + labels + " --steps 400 --out " + model);
  ASSERT_EQ(trained.code, 0) << trained.output;
  EXPECT_NE(trained.output.find("held out: "), std::string::npos) << trained.output;
  EXPECT_NE(trained.output.find("precision"), std::string::npos) << trained.output;
  const Result scored = ohprl("reward-classifier evaluate " + model + " " + labels);
  ASSERT_EQ(scored.code, 0) << scored.output;
  EXPECT_NE(scored.output.find("recall"), std::string::npos) << scored.output;
  EXPECT_EQ(ohprl("reward-classifier guess " + labels).code, 2);

  // a label file where a model belongs: refused at start, naming the file
  const std::string base =
      "train " + pipeline("press_bell_classifier.yaml") + " --ticks 200 --demos 2";
  const Result wrong = ohprl(base + " --set systems.reward_classifier.params.model=" + labels +
                             " --out " + dir_ + "/wrong");
  EXPECT_EQ(wrong.code, 1) << wrong.output;
  EXPECT_NE(wrong.output.find(labels + ": not a reward classifier"), std::string::npos)
      << wrong.output;

  const Result train = ohprl(base + " --set systems.reward_classifier.params.model=" + model +
                             " --out " + dir_ + "/run");
  ASSERT_EQ(train.code, 0) << train.output;
  const std::string metrics = read_file(dir_ + "/run/metrics.csv");
  EXPECT_NE(metrics.find(",true_success,reward_false_positives,reward_false_negatives,method\n"),
            std::string::npos)
      << metrics.substr(0, 300);
  EXPECT_NE(train.output.find("reward classifier: "), std::string::npos) << train.output;

  // evaluation judges by the detector, and still scores the classifier
  const Result eval =
      ohprl("eval " + dir_ + "/run/checkpoint.safetensors --episodes 2 --out " + dir_ + "/eval");
  ASSERT_EQ(eval.code, 0) << eval.output;
  EXPECT_NE(read_file(dir_ + "/eval/pipeline.yaml").find("reward: ground_truth"),
            std::string::npos);
  EXPECT_NE(
      read_file(dir_ + "/eval/summary.json").find("\"reward_classifier\": {\"true_successes\""),
      std::string::npos);
}

TEST_F(Cli, TrainStoppedBySigtermResumesWithEverythingItCheckpointed) {
  const std::string out = dir_ + "/stopped";
  // one update per step from the first one, so the resumed run's count is exact; pipeline.yaml
  // is written once the demonstrations are recorded, before the first step
  ASSERT_EQ(stopped_by_sigterm(
                {"train", pipeline("press_bell.yaml"), "--ticks", "100000000", "--demos", "2",
                 "--set", "run.updates_per_step=1", "--set", "systems.sample.params.start_after=1",
                 "--set", "systems.learner_log.params.every=5", "--out", out},
                out, std::chrono::milliseconds(3000)),
            130);
  const std::string metrics = read_file(out + "/metrics.csv");
  const std::string learner = read_file(out + "/learner.csv");
  fs::copy_file(out + "/checkpoint.safetensors", dir_ + "/stopped.safetensors");
  const ohprl::nn::SafetensorsFile stopped(dir_ + "/stopped.safetensors");
  const std::int64_t tick = stopped.i64("world.tick", 1)[0];
  ASSERT_GT(tick, 0);

  const Result resumed = ohprl("train --resume " + out + " --ticks " + std::to_string(tick + 40));
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const ohprl::nn::SafetensorsFile after(out + "/checkpoint.safetensors");
  EXPECT_EQ(after.i64("world.tick", 1)[0], tick + 40);
  EXPECT_EQ(after.i64("learner.counters", 3)[0], stopped.i64("learner.counters", 3)[0] + 40);
  // every transition, episode and published version the stopped run kept is still there
  for (const char* name : {"online/obs", "online/action", "online/reward", "preference/obs",
                           "preference/action", "preference/weak_action", "episodes/fields"}) {
    const std::vector<unsigned char>& before = stopped.record(name).bytes;
    const std::vector<unsigned char>& now = after.record(name).bytes;
    ASSERT_GE(now.size(), before.size()) << name;
    EXPECT_TRUE(std::equal(before.begin(), before.end(), now.begin())) << name;
  }
  EXPECT_GT(
      after.record("online/obs").bytes.size() + after.record("preference/obs").bytes.size(),
      stopped.record("online/obs").bytes.size() + stopped.record("preference/obs").bytes.size());
  EXPECT_GE(after.i64("snapshot.version", 1)[0], stopped.i64("snapshot.version", 1)[0]);
  // the resumed run's metrics begin with the stopped run's episodes, and its own episodes
  // continue their numbering (column 3: episode)
  const std::string all = read_file(out + "/metrics.csv");
  EXPECT_EQ(all.rfind(metrics, 0), 0u) << metrics;
  std::vector<std::string> numbers;
  std::istringstream rows(all);
  std::string row;
  std::getline(rows, row);  // header
  while (std::getline(rows, row)) {
    std::istringstream cells(row);
    std::string cell;
    for (int column = 0; column < 3; ++column) std::getline(cells, cell, ',');
    numbers.push_back(cell);
  }
  std::vector<std::string> unique = numbers;
  std::sort(unique.begin(), unique.end());
  EXPECT_EQ(std::unique(unique.begin(), unique.end()), unique.end()) << all;
  // and its learner.csv with the stopped run's rows; resumed once more, with the first resume's
  // (which has rows whatever the machine's speed: a row every 5 of its 40 learner iterations)
  const std::string learner_mid = read_file(out + "/learner.csv");
  EXPECT_EQ(learner_mid.rfind(learner, 0), 0u) << learner << "\n---\n" << learner_mid;
  EXPECT_GE(std::count(learner_mid.begin(), learner_mid.end(), '\n'), 1 + 8) << learner_mid;
  const Result again = ohprl("train --resume " + out + " --ticks " + std::to_string(tick + 60));
  ASSERT_EQ(again.code, 0) << again.output;
  const std::string learner_after = read_file(out + "/learner.csv");
  EXPECT_EQ(learner_after.rfind(learner_mid, 0), 0u) << learner_mid << "\n---\n" << learner_after;
  EXPECT_GT(learner_after.size(), learner_mid.size());
}

TEST_F(Cli, SystemsListsTypesAndShowsParameters) {
  const Result list = ohprl("systems");
  EXPECT_EQ(list.code, 0);
  EXPECT_NE(list.output.find("pd_policy"), std::string::npos);
  const Result one = ohprl("systems pd_policy");
  EXPECT_EQ(one.code, 0);
  EXPECT_NE(one.output.find("kp (number) = 6.0"), std::string::npos) << one.output;
  EXPECT_NE(one.output.find("reads:   ReachObservation"), std::string::npos) << one.output;
  EXPECT_NE(one.output.find("writes:  PointMassCommand"), std::string::npos) << one.output;
  EXPECT_EQ(ohprl("systems pd_polcy").code, 2);
}

// docs/systems.md is the registry's own account of every type; it must match the program
TEST_F(Cli, TheSystemsReferenceInDocsIsGeneratedFromTheRegistry) {
  const std::string fresh = dir_ + "/systems.md";
  ASSERT_EQ(ohprl("systems --markdown " + fresh).code, 0);
  const std::string generated = read_file(fresh);
  EXPECT_NE(generated.find("### `base_rl_update`"), std::string::npos);
  EXPECT_NE(generated.find("- writes: CriticNetworks, Temperature, ActorGradient"),
            std::string::npos)
      << generated.substr(0, 2000);
  EXPECT_TRUE(generated == read_file(std::string(OHPRL_SOURCE_DIR) + "/docs/systems.md"))
      << "docs/systems.md is stale: run ohprl systems --markdown docs/systems.md";
}

}  // namespace
