#include "sessions/evaluation_session.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "components/episode.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/core/run_control.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "sessions/live_view.h"
#include "sessions/run_outputs.h"
#include "sessions/video_recorder.h"
#include "systems/learn/checkpoint.h"

namespace ohprl::sessions {

Evaluation load_evaluation(const std::string& checkpoint, const std::string& pipeline_file,
                           const std::vector<ConfigOverride>& overrides) {
  namespace fs = std::filesystem;
  Evaluation out;
  out.checkpoint = checkpoint;
  if (fs::is_directory(checkpoint)) {  // a training run's directory: its checkpoint
    out.checkpoint = (fs::path(checkpoint) / "checkpoint.safetensors").string();
    if (!fs::exists(out.checkpoint)) {
      throw UsageError(checkpoint +
                       " is a directory without checkpoint.safetensors: name a run "
                       "directory that `ohprl train` wrote, or a checkpoint file");
    }
  }
  if (!fs::exists(out.checkpoint)) throw UsageError("no checkpoint at '" + checkpoint + "'");
  out.run_directory = fs::path(out.checkpoint).parent_path().string();
  if (out.run_directory.empty()) out.run_directory = ".";
  out.file = pipeline_file.empty() ? out.run_directory + "/pipeline.yaml" : pipeline_file;
  if (pipeline_file.empty() && !fs::exists(out.file)) {
    throw UsageError(out.checkpoint + ": no pipeline.yaml beside it (" + out.file +
                     "): evaluation runs in the pipeline its training wrote; name one with "
                     "--pipeline FILE");
  }
  out.pipeline = load({out.file, "evaluate", overrides});
  return out;
}

// The learned policy's acting mode in training (the pipeline without its evaluate mode), as
// sampled evaluation acts: its own (a sample, SiLRI's fixed sigma), or a sample where training
// acts with the mean (HG-DAgger's novice, which HIL-SERL's HG-DAgger samples in evaluation).
std::string training_acting_mode(const std::string& file,
                                 const std::vector<ConfigOverride>& overrides) {
  const Pipeline training = load({file, "", overrides});
  for (const Pipeline::PolicyChoice& p : training.policies) {
    if (p.name != "learned") continue;
    YAML::Emitter out;
    out << YAML::BeginMap;
    p.params->write(out);
    out << YAML::EndMap;
    const YAML::Node params = YAML::Load(out.c_str());
    const std::string mode = params["mode"] ? params["mode"].as<std::string>() : "sample";
    return mode == "mean" ? "sample" : mode;
  }
  throw UsageError(file + ": --sample evaluates the `learned` policy, and the pipeline has none");
}

int evaluate(const EvalRequest& request) {
  install_stop_handlers();
  check_view_request(request.view, request.screenshot);
  namespace fs = std::filesystem;
  std::vector<ConfigOverride> overrides = {{"run.episodes", std::to_string(request.episodes),
                                            "--episodes " + std::to_string(request.episodes)}};
  if (request.seed) {
    overrides.push_back(
        {"run.seed", std::to_string(*request.seed), "--seed " + std::to_string(*request.seed)});
  }
  overrides.insert(overrides.end(), request.overrides.begin(), request.overrides.end());
  if (request.sample) {
    const Evaluation plain = load_evaluation(request.checkpoint, request.pipeline, overrides);
    const std::string mode = training_acting_mode(plain.file, request.overrides);
    overrides.push_back({"policies.learned.params.mode", mode, "--sample (" + mode + ")"});
  }
  const Evaluation loaded = load_evaluation(request.checkpoint, request.pipeline, overrides);
  const Pipeline& pipeline = loaded.pipeline;
  // <run>/eval-<time>: beside what it evaluates
  const std::string out =
      !request.out.empty()
          ? request.out
          : (fs::path(loaded.run_directory) / fs::path(default_run_directory("eval")).filename())
                .string();
  prepare_run_directory(out);
  write_file_atomically(out + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));

  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  if (!world.has<EpisodeLog>()) {
    throw UsageError(loaded.file + ": an evaluation counts episodes, and the pipeline logs none");
  }
  learn::load_checkpoint(loaded.checkpoint, world);
  world.resource<EpisodeLog>().records.clear();  // the training's episodes are not the evaluation's
  RunInfo info;
  info.pipeline = loaded.file;
  describe_method(pipeline, info);
  info.episode_limit = static_cast<std::size_t>(pipeline.run.episodes);
  if (world.has<MujocoScene>()) info.control_dt = world.resource<MujocoScene>().control_dt;
  std::unique_ptr<VideoRecorder> video;
  if (!request.video.empty()) video = std::make_unique<VideoRecorder>(request.video, world);
  std::unique_ptr<LiveView> view =
      open_live_view(request.view, world, "ohprl eval " + loaded.checkpoint, request.screenshot);
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t first = world.tick();
  if (video) video->add_frame();
  if (view) view->add_frame();
  run.run(~std::uint64_t{0}, [&](std::uint64_t) {  // until run.episodes have finished
    if (video) video->add_frame();
    if (view) view->add_frame();
    return true;
  });
  run.finish();
  if (video) video->finish();
  if (view) view->finish();
  info.ticks = world.tick() - first;
  info.interrupted = counted_episodes(world, info.episode_limit) < info.episode_limit;
  info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const EpisodeSummary summary = write_episode_outputs(out, world, info);
  if (!request.json.empty()) {
    write_file_atomically(request.json, episode_summary_json(summary) + "\n");
  }
  std::cout << format_summary(summary, info) << "outputs in " << out << "/\n";
  return info.interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace ohprl::sessions
