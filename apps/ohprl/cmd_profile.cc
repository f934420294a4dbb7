// ohprl profile: run a pipeline and print where the time goes, per system.
#include <algorithm>
#include <iostream>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/run_outputs.h"
#include "engine/core/atomic_file.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "engine/schedule/profile_report.h"

namespace ohprl::cli {
namespace {

// 32 bytes each: 4M events is 128 MB; a longer profile keeps its first 4M runs and says so
constexpr std::size_t kMaxTraceEvents = 4'000'000;

int profile(const Args& args) {
  install_stop_handlers();
  const Pipeline pipeline = load_from_args(args);
  const Schedule& schedule = *pipeline.schedule;
  const auto workers = static_cast<int>(pipeline.run.workers);

  Profiler profiler(schedule.size(), workers);
  std::unique_ptr<TraceRecorder> trace;
  const auto trace_path = args.value("trace");
  if (trace_path) {
    const auto capacity = static_cast<std::size_t>(pipeline.run.ticks) * schedule.size();
    trace = std::make_unique<TraceRecorder>(std::min(capacity, kMaxTraceEvents));
    profiler.attach_trace(trace.get());
  }
  const auto out = args.value("out");
  if (out) {
    prepare_run_directory(*out);
    write_file_atomically(*out + "/pipeline.yaml", resolved_pipeline_yaml(pipeline));
  }

  PipelineRun run(pipeline, &profiler);
  const std::uint64_t ticks = run.run(static_cast<std::uint64_t>(pipeline.run.ticks));

  std::cout << pipeline.source << ": " << ticks << " ticks, " << schedule.size()
            << " systems, executor " << pipeline.run.executor << " with " << workers
            << " worker(s), " << pipeline.run.entities << " entities\n\n"
            << format_profile_table(schedule, profiler);
  if (out) {
    write_profile_outputs(*out, schedule, profiler);
    std::cout << "\nwrote " << *out << "/profile.txt, profile.csv and pipeline.yaml\n";
  }
  if (trace_path) {
    write_file_atomically(*trace_path,
                          chrome_trace_json(schedule, *trace, workers, "ohprl " + pipeline.source));
    if (!out) {
      // the resolved pipeline goes next to the trace: the trace can be reproduced from it
      write_file_atomically(*trace_path + ".pipeline.yaml", resolved_pipeline_yaml(pipeline));
    }
    std::cout << "wrote " << *trace_path
              << " (open in https://ui.perfetto.dev or chrome://tracing)";
    if (trace->dropped() > 0) std::cout << "; " << trace->dropped() << " events did not fit";
    std::cout << "\n";
  }
  return ticks < static_cast<std::uint64_t>(pipeline.run.ticks) ? kExitInterrupted : kExitOk;
}

}  // namespace

Command profile_command() {
  CommandSpec spec;
  spec.name = "profile";
  spec.summary = "run a pipeline and print per-system timing (count, mean, p50, p99, max)";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"trace", "FILE", "write Chrome trace-event JSON (Perfetto)"});
  spec.flags.push_back({"out", "DIR", "also write profile.txt, profile.csv, pipeline.yaml"});
  spec.details =
      "Systems are sorted by total time; 'share' is each system's part of all system time.\n"
      "Example: ohprl profile pipelines/demo/reach.yaml --ticks 2000 --workers 2 --trace t.json";
  return {spec, profile};
}

}  // namespace ohprl::cli
