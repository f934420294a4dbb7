// ohprl run: run a pipeline and leave its resolved file, metrics, plots and profile in a directory.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/run_outputs.h"
#include "engine/core/atomic_file.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"

namespace ohprl::cli {
namespace {

int run(const Args& args) {
  install_stop_handlers();
  const Pipeline pipeline = load_from_args(args);
  const std::string directory = args.value("out").value_or(default_run_directory(pipeline.source));
  prepare_run_directory(directory);
  // first, so the run can be repeated even if it dies
  write_file_atomically(directory + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));

  Profiler profiler(pipeline.schedule->size(), static_cast<int>(pipeline.run.workers));
  PipelineRun run(pipeline, &profiler);
  const bool progress = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  const auto total = static_cast<std::uint64_t>(pipeline.run.ticks);

  RunInfo info;
  info.pipeline = pipeline.source;
  try {
    info.ticks = run.run(total, [&](std::uint64_t done) {
      if (!progress) return;
      const auto now = std::chrono::steady_clock::now();
      if (now - last_print < std::chrono::milliseconds(200) && done != total) return;
      last_print = now;
      std::fprintf(stderr, "\r  tick %llu / %llu (%.0f%%)", static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(total), 100.0 * done / total);
    });
  } catch (const std::exception& e) {
    info.failure = e.what();
    info.ticks = run.world().tick();
  }
  if (progress) std::fprintf(stderr, "\n");
  info.interrupted = info.failure.empty() && info.ticks < total;
  info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string summary = write_episode_outputs(directory, run.world(), info);
  write_profile_outputs(directory, run.schedule(), profiler);
  std::cout << summary << "outputs in " << directory << "/\n";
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
  spec.details =
      "DIR receives pipeline.yaml (the fully-resolved pipeline: `ohprl run DIR/pipeline.yaml`\n"
      "repeats the run), metrics.csv, summary.json, plots/*.png, profile.txt and profile.csv.\n"
      "Ctrl-C or SIGTERM stops at the next tick and still writes every output.";
  return {spec, run};
}

}  // namespace ohprl::cli
