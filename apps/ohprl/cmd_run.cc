// ohprl run: run a pipeline and leave its resolved file, metrics, plots and profile in a directory.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/run_outputs.h"
#include "apps/ohprl/video_recorder.h"
#include "components/episode.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"

namespace ohprl::cli {
namespace {

int run(const Args& args) {
  install_stop_handlers();
  const Pipeline pipeline = load_from_args(args);
  const std::string directory = args.value("out").value_or(default_run_directory(pipeline.source));
  const auto episodes = static_cast<std::size_t>(pipeline.run.episodes);
  prepare_run_directory(directory);
  // first, so the run can be repeated even if it dies
  write_file_atomically(directory + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));

  Profiler profiler(pipeline.schedule->size(), static_cast<int>(pipeline.run.workers));
  PipelineRun run(pipeline, &profiler);
  World& world = run.world();
  if (episodes > 0 && !world.has<EpisodeLog>()) {
    throw UsageError("--episodes (run.episodes) needs a pipeline that logs episodes (episode_log)");
  }
  if (episodes > 0 && world.entities() == 0) {
    throw UsageError("--episodes (run.episodes) needs at least one entity");
  }
  const std::vector<std::size_t> quotas = episode_quotas(episodes, world.entities());
  std::unique_ptr<VideoRecorder> video;
  if (auto path = args.value("video")) video = std::make_unique<VideoRecorder>(*path, world);

  RunInfo info;
  info.pipeline = pipeline.source;
  info.episode_limit = episodes;
  if (world.has<MujocoScene>()) info.control_dt = world.resource<MujocoScene>().control_dt;

  const bool progress = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  const std::uint64_t total = episodes > 0 ? std::numeric_limits<std::uint64_t>::max()
                                           : static_cast<std::uint64_t>(pipeline.run.ticks);
  // episodes that count so far: each entity's first quota[e] (see episode_quotas), tallied as
  // the log grows
  std::vector<std::size_t> taken(quotas.size(), 0);
  std::size_t seen = 0, counted = 0;
  const auto finished = [&]() -> std::size_t {
    if (!world.has<EpisodeLog>()) return 0;
    const auto& records = world.resource<EpisodeLog>().records;
    for (; seen < records.size(); ++seen) {
      const std::size_t e = records[seen].entity;
      if (e < taken.size() && taken[e] < quotas[e]) {
        ++taken[e];
        ++counted;
      }
    }
    return counted;
  };
  try {
    if (video) video->add_frame();
    info.ticks = run.run(total, [&](std::uint64_t done) {
      if (video) video->add_frame();
      const auto now = std::chrono::steady_clock::now();
      if (progress && now - last_print > std::chrono::milliseconds(200)) {
        last_print = now;
        if (episodes > 0) {
          std::fprintf(stderr, "\r  episode %zu / %zu, tick %llu", finished(), episodes,
                       static_cast<unsigned long long>(done));
        } else {
          std::fprintf(stderr, "\r  tick %llu / %llu (%.0f%%)",
                       static_cast<unsigned long long>(done),
                       static_cast<unsigned long long>(total), 100.0 * done / total);
        }
      }
      return episodes == 0 || finished() < episodes;
    });
  } catch (const std::exception& e) {
    info.failure = e.what();
    info.ticks = world.tick();
  }
  if (progress) std::fprintf(stderr, "\n");
  info.interrupted = info.failure.empty() &&
                     (episodes > 0 ? finished() < episodes : info.ticks < total);
  info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const EpisodeSummary summary = write_episode_outputs(directory, world, info);
  write_profile_outputs(directory, run.schedule(), profiler);
  if (auto json = args.value("json")) write_file_atomically(*json, episode_summary_json(summary) + "\n");
  if (video && info.failure.empty()) video->finish();
  std::cout << format_summary(summary, info) << "outputs in " << directory << "/\n";
  if (!info.failure.empty()) {
    std::cerr << "ohprl run: error: " << info.failure << "\n";
    return kExitFailure;
  }
  if (info.interrupted) {
    std::cerr << "ohprl run: stopped after " << info.ticks << " ticks; outputs written\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

Command run_command() {
  CommandSpec spec;
  spec.name = "run";
  spec.summary = "run a pipeline; write resolved pipeline, metrics, plots and profile";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"out", "DIR", "output directory (default runs/<name>-<time>)"});
  spec.flags.push_back({"json", "FILE", "also write {episodes, success_rate, mean_time_s} here"});
  spec.flags.push_back({"video", "FILE.mp4", "record entity 0 from the front camera"});
  spec.details =
      "DIR receives pipeline.yaml (the fully-resolved pipeline: `ohprl run DIR/pipeline.yaml`\n"
      "repeats the run), metrics.csv, summary.json, plots/*.png, profile.txt and profile.csv.\n"
      "mean_time_s is the mean execution time of the successful episodes, in simulated seconds.\n"
      "Ctrl-C or SIGTERM stops at the next tick and still writes every output.\n"
      "Example: ohprl run pipelines/tasks/press_bell.yaml --policy expert --episodes 100";
  return {spec, run};
}

}  // namespace ohprl::cli
