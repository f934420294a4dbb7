// ohprl eval: a trained policy's mean action, nobody taking over, over N episodes: the success
// rate and the mean execution time (the two numbers of the paper's Table I).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/run_outputs.h"
#include "apps/ohprl/training.h"
#include "apps/ohprl/video_recorder.h"
#include "components/episode.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "systems/learn/checkpoint.h"

namespace ohprl::cli {
namespace {

int eval(const Args& args) {
  install_stop_handlers();
  namespace fs = std::filesystem;
  const std::string episodes = args.value("episodes").value_or("50");
  std::vector<ConfigOverride> extra = {{"run.episodes", episodes, "--episodes " + episodes}};
  if (auto seed = args.value("seed")) extra.push_back({"run.seed", *seed, "--seed " + *seed});
  const CheckpointPipeline loaded = load_evaluation(args, extra);
  const std::string& checkpoint = loaded.checkpoint;
  const std::string& run_dir = loaded.run_directory;
  const std::string& file = loaded.file;
  const Pipeline& pipeline = loaded.pipeline;
  // <run>/eval-<time>: beside what it evaluates
  const std::string out = args.value("out").value_or(
      (fs::path(run_dir) / fs::path(default_run_directory("eval")).filename()).string());
  prepare_run_directory(out);
  write_file_atomically(out + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));

  PipelineRun run(pipeline, nullptr);
  World& world = run.world();
  learn::load_checkpoint(checkpoint, world);
  world.resource<EpisodeLog>().records.clear();  // the training's episodes are not the evaluation's
  const auto wanted = static_cast<std::size_t>(pipeline.run.episodes);
  RunInfo info;
  info.pipeline = file;
  info.episode_limit = wanted;
  if (world.has<MujocoScene>()) info.control_dt = world.resource<MujocoScene>().control_dt;
  std::unique_ptr<VideoRecorder> video;
  if (auto path = args.value("video")) video = std::make_unique<VideoRecorder>(*path, world);
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t first = world.tick();
  if (video) video->add_frame();
  run.run(~std::uint64_t{0}, [&](std::uint64_t) {
    if (video) video->add_frame();
    return world.resource<EpisodeLog>().records.size() < wanted;
  });
  if (video) video->finish();
  info.ticks = world.tick() - first;
  info.interrupted = world.resource<EpisodeLog>().records.size() < wanted;
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const EpisodeSummary summary = write_episode_outputs(out, world, info);
  if (auto json = args.value("json")) write_file_atomically(*json, episode_summary_json(summary) + "\n");
  std::cout << format_summary(summary, info) << "outputs in " << out << "/\n";
  return info.interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace

Command eval_command() {
  CommandSpec spec;
  spec.name = "eval";
  spec.summary = "evaluate a training checkpoint: mean action, no intervention";
  spec.positionals = {"CHECKPOINT"};
  spec.flags = {{"episodes", "N", "episodes to run (default 50)"},
                {"seed", "S", "the evaluation's seed (default the run's)"},
                {"pipeline", "FILE", "pipeline to evaluate in (default the run's pipeline.yaml)"},
                {"out", "DIR", "output directory (default <run>/eval-<time>)"},
                {"json", "FILE", "also write {episodes, success_rate, mean_time_s} here"},
                {"video", "FILE.mp4", "record entity 0 from the front camera"},
                {"set", "KEY=VALUE", "override a pipeline key", true}};
  spec.details =
      "Runs the checkpoint's policy (tanh of its mean) with the operator, the recorder and the\n"
      "learner switched off, and prints the success rate and the mean execution time of the\n"
      "successful episodes in simulated seconds.\n"
      "Example: ohprl eval runs/press_bell-20261213-101500/checkpoint.safetensors --episodes 50";
  return {spec, eval};
}

}  // namespace ohprl::cli
