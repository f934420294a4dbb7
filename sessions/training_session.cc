#include "sessions/training_session.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "components/learner.h"
#include "components/replay.h"
#include "components/sim.h"
#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/run/stop_signal.h"
#include "engine/run/training_run.h"
#include "engine/schedule/profiler.h"
#include "sessions/learner_outputs.h"
#include "sessions/live_view.h"
#include "sessions/metrics_file.h"
#include "sessions/progress.h"
#include "sessions/recording.h"
#include "sessions/run_checkpoints.h"
#include "sessions/run_outputs.h"

namespace ohprl::sessions {
namespace {

// the training pipeline, its D_p prefilled from `demos` (the replay buffers found by type)
Pipeline training_pipeline(const PipelineChoice& choice, const std::string& demos) {
  const std::string buffers =
      the_system_of_type(load(choice), "replay_buffers", "prefilling D_p with demonstrations");
  return load(choice,
              {set_string("systems." + buffers + ".params.demonstrations", demos, "ohprl train")});
}

void record_for_training(const PipelineChoice& choice, std::int64_t wanted,
                         const std::string& path) {
  DemonstrationRequest request;
  request.pipeline = {choice.file, "demonstrate", choice.overrides};
  request.path = path;
  request.episodes = wanted;
  const DemonstrationResult r = record_demonstrations(request);
  if (r.interrupted) throw RuntimeError("stopped while recording demonstrations");
  if (!r.complete) {
    throw RuntimeError("the expert succeeded in only " + std::to_string(r.kept) + " of " +
                       std::to_string(r.kept + r.dropped) + " episodes: not enough demonstrations");
  }
  std::cerr << "demonstrations: " << r.kept << " successful episodes (" << r.transitions
            << " transitions) in " << path << "\n";
}

}  // namespace

int train(const TrainRequest& request) {
  install_stop_handlers();
  check_view_request(request.view, request.screenshot);
  std::string directory;
  PipelineChoice choice = request.pipeline;
  if (!request.resume.empty()) {
    directory = request.resume;
    choice.file = directory + "/pipeline.yaml";
    if (!has_run_checkpoint(directory)) {
      throw UsageError("--resume: no checkpoint.safetensors in '" + directory + "'");
    }
  } else {
    if (choice.file.empty()) throw UsageError("name a training pipeline, or --resume DIR");
    check_keyboard_has_window(load(choice), request.view);  // before demonstrations take minutes
    directory = request.out.empty() ? default_run_directory(choice.file) : request.out;
    prepare_run_directory(directory);
  }
  const std::string demos = directory + "/demos.safetensors";
  if (request.resume.empty()) record_for_training(choice, request.demonstrations, demos);
  const Pipeline pipeline =
      request.resume.empty() ? training_pipeline(choice, demos) : load(choice);
  if (request.resume.empty()) {
    write_file_atomically(directory + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));
  }

  const auto [acting_size, learner_size] = TrainingRun::split_sizes(*pipeline.schedule);
  const int workers = static_cast<int>(pipeline.run.workers);
  Profiler acting_profiler(acting_size, workers), learner_profiler(learner_size, workers);
  TrainingRun run(pipeline, &acting_profiler, &learner_profiler);
  World& world = run.world();
  std::unique_ptr<LiveView> view =
      open_live_view(request.view, world, "ohprl train " + choice.file, request.screenshot);
  RunInfo info;
  info.pipeline = choice.file;
  describe_method(pipeline, info);
  // metrics.csv grows as episodes end; a resume starts it again from the checkpoint's episodes
  const bool logs = world.has<EpisodeLog>();
  std::optional<MetricsAppender> metrics;
  if (logs) metrics.emplace(directory + "/metrics.csv", info.method, info.operator_profile);
  if (!request.resume.empty()) {
    load_run_checkpoint(directory, world);
    if (logs) metrics->rewrite(world.resource<EpisodeLog>().records);
  }
  const auto total = static_cast<std::uint64_t>(pipeline.run.ticks);
  const auto every = static_cast<std::uint64_t>(pipeline.run.checkpoint_every);
  const std::uint64_t first = world.tick();
  if (world.has<MujocoScene>()) info.control_dt = world.resource<MujocoScene>().control_dt;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  const bool learns = world.has<ActorNetwork>();
  const std::int64_t first_update = learns ? world.resource<ActorNetwork>().iterations : 0;
  std::atomic<std::int64_t> learner_updates{0};  // since the start of this process
  const auto after_step = [&] {
    if (view) view->add_frame();
    if (logs) metrics->append_new(world.resource<EpisodeLog>().records);
    const auto now = std::chrono::steady_clock::now();
    if (now - last > std::chrono::seconds(terminal ? 1 : 30)) {
      last = now;
      const double seconds = std::chrono::duration<double>(now - start).count();
      std::fprintf(stderr, terminal ? "\r%s" : "%s\n",
                   progress_line(world, total, seconds, first, learner_updates.load()).c_str());
    }
    return true;
  };
  const auto after_update = [&] {
    if (learns) learner_updates = world.resource<ActorNetwork>().iterations - first_update;
  };
  const auto learner_idle = [](const World& w) {  // the sampler skipped: buffers still filling
    if (!w.has<LearnerBatch>()) return false;
    const LearnerBatch& b = w.resource<LearnerBatch>();
    return b.online + b.preference == 0;
  };
  try {
    // in stretches of checkpoint_every steps, each ended by a checkpoint (both sides at rest)
    for (;;) {
      const std::uint64_t until =
          every == 0 ? total : std::min(total, (world.tick() / every + 1) * every);
      run.run(until, after_step, after_update, learner_idle);
      const bool stretch_done =
          world.tick() >= until && run.stop_reason().empty() && !stop_requested();
      if (!stretch_done || world.tick() >= total) break;
      save_run_checkpoint(directory, world);
      if (logs) metrics->sync();
      if (world.has<LearnerLog>()) {
        write_learner_outputs(directory, world.resource<LearnerLog>().rows);
      }
    }
    run.finish();
    if (view) view->finish();
  } catch (const std::exception& e) {
    info.failure = e.what();
  }
  if (terminal) std::fprintf(stderr, "\n");
  info.ticks = world.tick();
  info.interrupted = info.failure.empty() && world.tick() < total && run.stop_reason().empty();
  info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // what was learned is kept whatever stopped the run
  if (info.failure.empty()) save_run_checkpoint(directory, world);
  metrics.reset();  // written whole below
  const EpisodeSummary summary = write_episode_outputs(directory, world, info);
  write_profile_outputs(directory, run.acting_schedule(), acting_profiler);
  write_profile_outputs(directory, run.learner_schedule(), learner_profiler, "learner_profile");
  if (world.has<LearnerLog>()) write_learner_outputs(directory, world.resource<LearnerLog>().rows);
  std::cout << format_summary(summary, info) << "checkpoint and outputs in " << directory << "/\n";
  if (!info.failure.empty()) {
    std::cerr << "ohprl train: error: " << info.failure << "\n";
    return kExitFailure;
  }
  if (info.interrupted) {
    std::cerr << "ohprl train: stopped at step " << world.tick() << "; --resume " << directory
              << " continues\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace ohprl::sessions
