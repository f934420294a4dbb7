// ohprl profile: run a pipeline and print where the time goes, per system
// (sessions/pipeline_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/pipeline_session.h"

namespace ohprl::cli {
namespace {

int profile(const Args& args) {
  sessions::ProfileRequest request;
  request.pipeline = pipeline_choice(args);
  request.out = args.value("out").value_or("");
  request.trace = args.value("trace").value_or("");
  return sessions::profile_pipeline(request);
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
      "Systems are sorted by total time; 'share' is each system's part of all system time. The\n"
      "pairs of systems that ran side by side on different workers are listed below the table.\n"
      "Example: ohprl profile pipelines/demo/reach.yaml --ticks 2000 --workers 2 --trace t.json";
  return {spec, profile};
}

}  // namespace ohprl::cli
