#include "sessions/pipeline_session.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

#include "components/episode.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "engine/schedule/profile_report.h"
#include "sessions/live_view.h"
#include "sessions/run_outputs.h"
#include "sessions/video_recorder.h"

namespace ohprl::sessions {
namespace {

// 32 bytes each: 4M events is 128 MB; a longer profile keeps its first 4M runs and says so
constexpr std::size_t kMaxTraceEvents = 4'000'000;

}  // namespace

int run_pipeline(const RunRequest& request) {
  install_stop_handlers();
  check_view_request(request.view, request.screenshot);
  const Pipeline pipeline = load(request.pipeline);
  check_keyboard_has_window(pipeline, request.view);
  const std::string directory =
      request.out.empty() ? default_run_directory(pipeline.source) : request.out;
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
  std::unique_ptr<VideoRecorder> video;
  if (!request.video.empty()) video = std::make_unique<VideoRecorder>(request.video, world);
  std::unique_ptr<LiveView> view =
      open_live_view(request.view, world, "ohprl run " + pipeline.source, request.screenshot);

  RunInfo info;
  info.pipeline = pipeline.source;
  describe_method(pipeline, info);
  info.episode_limit = episodes;
  if (world.has<MujocoScene>()) info.control_dt = world.resource<MujocoScene>().control_dt;

  const bool progress = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  const std::uint64_t total = episodes > 0 ? std::numeric_limits<std::uint64_t>::max()
                                           : static_cast<std::uint64_t>(pipeline.run.ticks);
  try {
    if (video) video->add_frame();
    if (view) view->add_frame();
    info.ticks = run.run(total, [&](std::uint64_t done) {
      if (video) video->add_frame();
      if (view) view->add_frame();
      const auto now = std::chrono::steady_clock::now();
      if (progress && now - last_print > std::chrono::milliseconds(200)) {
        last_print = now;
        if (episodes > 0) {
          std::fprintf(stderr, "\r  episode %zu / %zu, tick %llu",
                       counted_episodes(world, episodes), episodes,
                       static_cast<unsigned long long>(done));
        } else {
          std::fprintf(stderr, "\r  tick %llu / %llu (%.0f%%)",
                       static_cast<unsigned long long>(done),
                       static_cast<unsigned long long>(total), 100.0 * done / total);
        }
      }
      return true;
    });
    run.finish();
    if (view) view->finish();
  } catch (const std::exception& e) {
    info.failure = e.what();
    info.ticks = world.tick();
  }
  if (progress) std::fprintf(stderr, "\n");
  info.interrupted = info.failure.empty() && run.stop_reason() == "stop signal";
  info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const EpisodeSummary summary = write_episode_outputs(directory, world, info);
  write_profile_outputs(directory, run.schedule(), profiler);
  if (!request.json.empty()) {
    write_file_atomically(request.json, episode_summary_json(summary) + "\n");
  }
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

int profile_pipeline(const ProfileRequest& request) {
  install_stop_handlers();
  const Pipeline pipeline = load(request.pipeline);
  const Schedule& schedule = *pipeline.schedule;
  const auto workers = static_cast<int>(pipeline.run.workers);
  Profiler profiler(schedule.size(), workers);
  std::unique_ptr<TraceRecorder> trace;
  if (!request.trace.empty()) {
    const auto capacity = static_cast<std::size_t>(pipeline.run.ticks) * schedule.size();
    trace = std::make_unique<TraceRecorder>(std::min(capacity, kMaxTraceEvents));
    profiler.attach_trace(trace.get());
  }
  if (!request.out.empty()) {
    prepare_run_directory(request.out);
    write_file_atomically(request.out + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));
  }
  PipelineRun run(pipeline, &profiler);
  const std::uint64_t ticks = run.run(static_cast<std::uint64_t>(pipeline.run.ticks));
  run.finish();
  std::cout << pipeline.source << ": " << ticks << " ticks, " << schedule.size()
            << " systems, executor " << pipeline.run.executor << " with " << workers
            << " worker(s), " << pipeline.run.entities << " entities\n\n"
            << format_profile_table(schedule, profiler);
  if (!request.out.empty()) {
    write_profile_outputs(request.out, schedule, profiler);
    std::cout << "\nwrote " << request.out << "/profile.txt, profile.csv and pipeline.yaml\n";
  }
  if (trace) {
    write_file_atomically(request.trace,
                          chrome_trace_json(schedule, *trace, workers, "ohprl " + pipeline.source));
    if (request.out.empty()) {
      // the resolved pipeline goes next to the trace: the trace can be reproduced from it
      write_file_atomically(request.trace + ".pipeline.yaml", resolved_pipeline_yaml(pipeline));
    }
    std::cout << "wrote " << request.trace
              << " (open in https://ui.perfetto.dev or chrome://tracing)";
    if (trace->dropped() > 0) std::cout << "; " << trace->dropped() << " events did not fit";
    std::cout << "\n";
  }
  return run.stop_reason() == "stop signal" ? kExitInterrupted : kExitOk;
}

}  // namespace ohprl::sessions
