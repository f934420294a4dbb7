// ohprl validate: load a pipeline strictly (and each of its modes), show its schedule, without
// running it.
#include <iostream>

#include "apps/ohprl/commands.h"
#include "engine/core/atomic_file.h"
#include "engine/schedule/world_setup.h"

namespace ohprl::cli {
namespace {

// builds the world too: prepare() and resource creation can only fail here
void build_world(const Pipeline& pipeline) {
  World world(static_cast<std::size_t>(pipeline.run.entities), pipeline.run.seed);
  populate_world(*pipeline.schedule, world);
}

void print_schedule(const Schedule& schedule) {
  const DataRegistry& data = DataRegistry::instance();
  std::cout << "order  system (type, phase, period)  <- runs after\n";
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const SystemEntry& e = schedule.entry(i);
    std::cout << "  " << i << ". " << e.name << " (" << e.type << ", "
              << to_string(e.declaration.phase) << ", every " << e.declaration.period
              << (e.declaration.exclusive ? ", exclusive" : "") << ")";
    std::string after;
    for (std::size_t p : schedule.predecessors(i)) {
      after += (after.empty() ? "" : ", ") + schedule.entry(p).name;
    }
    std::cout << (after.empty() ? "" : "  <- " + after) << "\n";
    std::string reads, writes, creates;
    for (DataId id : e.declaration.creates) {
      creates += (creates.empty() ? "" : ", ") + data.info(id).name;
    }
    for (DataId id : e.declaration.reads) {
      if (e.declaration.prepare_access(id) == Access::write) continue;  // listed as created
      reads += (reads.empty() ? "" : ", ") + data.info(id).name;
    }
    for (DataId id : e.declaration.writes) {
      writes += (writes.empty() ? "" : ", ") + data.info(id).name;
    }
    std::cout << "       reads: " << (reads.empty() ? "-" : reads)
              << "; writes: " << (writes.empty() ? "-" : writes)
              << (creates.empty() ? "" : "; creates: " + creates) << "\n";
  }
}

int validate(const Args& args) {
  const runs::PipelineChoice choice = pipeline_choice(args);
  const Pipeline pipeline = runs::load(choice);
  build_world(pipeline);
  const Schedule& schedule = *pipeline.schedule;
  std::cout << pipeline.source << (pipeline.mode.empty() ? "" : " (mode " + pipeline.mode + ")")
            << ": ok, " << schedule.size() << " systems, " << schedule.edges().size()
            << " dependency edges\n";
  if (choice.mode.empty()) {
    for (const std::string& mode : pipeline.mode_names) {  // each mode is a pipeline too
      const Pipeline moded = runs::load({choice.file, mode, choice.overrides});
      build_world(moded);
      std::cout << "mode " << mode << ": ok, " << moded.schedule->size() << " systems\n";
    }
  }
  std::cout << "\n";
  print_schedule(schedule);
  std::string overlap;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    for (std::size_t j = i + 1; j < schedule.size(); ++j) {
      const Phase pi = schedule.entry(i).declaration.phase;
      if (pi < Phase::sample || schedule.entry(j).declaration.phase < Phase::sample) continue;
      if (!schedule.may_overlap(i, j)) continue;
      overlap += "  " + schedule.entry(i).name + " | " + schedule.entry(j).name + "\n";
    }
  }
  if (!overlap.empty()) std::cout << "\nlearner systems that may run side by side:\n" << overlap;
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
  spec.summary = "check a pipeline file (and each of its modes) and print its schedule";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"dot", "FILE", "write the dependency graph as Graphviz DOT"});
  spec.flags.push_back({"resolved", "", "print the fully-resolved pipeline"});
  spec.details =
      "Loads the file strictly and builds its world (every system's prepare() runs), without\n"
      "running a tick; then each of the file's modes the same way. Exits 0 when the file is\n"
      "valid, 2 with file:line:column: error: key: message when not.";
  return {spec, validate};
}

}  // namespace ohprl::cli
