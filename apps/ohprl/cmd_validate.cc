// ohprl validate: load a pipeline strictly and show its schedule, without running it.
#include <iostream>

#include "apps/ohprl/commands.h"
#include "engine/core/atomic_file.h"
#include "engine/schedule/world_setup.h"

namespace ohprl::cli {
namespace {

int validate(const Args& args) {
  const Pipeline pipeline = load_from_args(args);
  const Schedule& schedule = *pipeline.schedule;
  {
    // build the world too: prepare() and resource creation can only fail here
    World world(static_cast<std::size_t>(pipeline.run.entities), pipeline.run.seed);
    populate_world(schedule, world);
  }
  const DataRegistry& data = DataRegistry::instance();
  std::cout << pipeline.source << ": ok, " << schedule.size() << " systems, "
            << schedule.edges().size() << " dependency edges\n\n";
  std::cout << "order  system (type, phase, period)  <- runs after\n";
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const SystemEntry& e = schedule.entry(i);
    std::cout << "  " << i << ". " << e.name << " (" << e.type << ", "
              << to_string(e.declaration.phase) << ", every " << e.declaration.period
              << (e.declaration.exclusive ? ", exclusive" : "") << ")";
    std::string after;
    for (std::size_t p : schedule.predecessors(i))
      after += (after.empty() ? "" : ", ") + schedule.entry(p).name;
    std::cout << (after.empty() ? "" : "  <- " + after) << "\n";
    std::string reads, writes, creates;
    for (DataId id : e.declaration.creates) {
      creates += (creates.empty() ? "" : ", ") + data.info(id).name;
    }
    for (DataId id : e.declaration.reads) {
      if (e.declaration.prepare_access(id) == Access::write) continue;  // listed as created
      reads += (reads.empty() ? "" : ", ") + data.info(id).name;
    }
    for (DataId id : e.declaration.writes)
      writes += (writes.empty() ? "" : ", ") + data.info(id).name;
    std::cout << "       reads: " << (reads.empty() ? "-" : reads)
              << "; writes: " << (writes.empty() ? "-" : writes)
              << (creates.empty() ? "" : "; creates: " + creates) << "\n";
  }
  if (auto dot = args.value("dot")) {
    write_file_atomically(*dot, schedule.to_dot());
    std::cout << "\nwrote the dependency graph to " << *dot << " (Graphviz)\n";
  }
  if (args.has("resolved")) std::cout << "\n" << resolved_pipeline_yaml(pipeline);
  return kExitOk;
}

}  // namespace

Command validate_command() {
  CommandSpec spec;
  spec.name = "validate";
  spec.summary = "check a pipeline file and print its schedule";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"dot", "FILE", "write the dependency graph as Graphviz DOT"});
  spec.flags.push_back({"resolved", "", "print the fully-resolved pipeline"});
  spec.details =
      "Loads the file strictly and builds its world (every system's prepare() runs), without\n"
      "running a tick. Exits 0 when the file is valid, 2 with\n"
      "file:line:column: error: key: message when not.";
  return {spec, validate};
}

}  // namespace ohprl::cli
