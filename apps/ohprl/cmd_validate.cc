// ohprl validate: load a pipeline strictly (and each of its modes), show its schedule, without
// running it (sessions/inspection.h).
#include "apps/ohprl/commands.h"
#include "sessions/inspection.h"

namespace ohprl::cli {
namespace {

int validate(const Args& args) {
  sessions::ValidateRequest request;
  request.pipeline = pipeline_choice(args);
  request.dot = args.value("dot").value_or("");
  request.resolved = args.has("resolved");
  return sessions::validate(request);
}

}  // namespace

Command validate_command() {
  CommandSpec spec;
  spec.name = "validate";
  spec.summary = "check a pipeline file (and each of its modes) and print its schedule";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"dot", "FILE", "write the dependency graph as Graphviz DOT"});
  spec.flags.push_back({"resolved", "", "print the fully-resolved pipeline"});
  spec.details =
      "Loads the file strictly and builds its world (every system's prepare() runs), without\n"
      "running a tick; then each of the file's modes the same way. Lists the learner systems\n"
      "the schedule lets run side by side. Exits 0 when the file is valid, 2 with\n"
      "file:line:column: error: key: message when not.";
  return {spec, validate};
}

}  // namespace ohprl::cli
