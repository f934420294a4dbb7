#include "sessions/inspection.h"

#include <algorithm>
#include <iostream>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/schedule/world_setup.h"
#include "systems/register_builtin.h"

namespace ohprl::sessions {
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

std::string names(const std::vector<DataId>& ids, const Declaration& d, bool created) {
  std::string out;
  for (DataId id : ids) {
    // a created datum is also a read; list it once, as created
    const bool is_created = d.prepare_access(id) == Access::write && d.access(id) == Access::read;
    if (is_created != created) continue;
    out += (out.empty() ? "" : ", ") + DataRegistry::instance().info(id).name;
  }
  return out.empty() ? "-" : out;
}

// one type's reference: its line, phase, data and parameters (Markdown when `markdown`)
std::string describe(const SystemTypeInfo& info, bool markdown) {
  std::ostringstream out;
  const Declaration& d = info.declaration;
  const bool known = !d.reads.empty() || !d.writes.empty();
  const std::string more = info.declaration_complete ? "" : " (and what its parameters add)";
  if (markdown)
    out << "### `" << info.type << "`\n\n" << info.doc << ".\n\n";
  else
    out << info.type << ": " << info.doc << "\n";
  // "- phase: x" in Markdown, "  phase:   x" aligned on a terminal
  const auto line = [&](const std::string& key, const std::string& value) {
    if (markdown) {
      out << "- " << key << ": " << value << "\n";
    } else {
      std::string label = "  " + key + ":";
      label.resize(11, ' ');
      out << label << value << "\n";
    }
  };
  line("phase", std::string(to_string(d.phase)) +
                    (d.period != 1 ? ", every " + std::to_string(d.period) : ""));
  if (known) {
    line("reads", names(d.reads, d, false) + more);
    line("writes", names(d.writes, d, false) + more);
    const std::string creates = names(d.reads, d, true);
    if (creates != "-") line("creates", creates);
  } else {
    line("data", "depends on its parameters (see the pipeline's `ohprl validate`)");
  }
  out << (markdown ? "\n| parameter | type | default | meaning |\n|---|---|---|---|\n"
                   : "\nparams:\n");
  if (info.params.empty()) out << (markdown ? "| (none) | | | |\n" : "  (none)\n");
  for (const ParamInfo& p : info.params) {
    const std::string meaning = p.doc + (p.constraints.empty() ? "" : "; " + p.constraints);
    const std::string value = p.default_value.empty() ? "-" : p.default_value;
    if (markdown) {
      out << "| `" << p.name << "` | " << p.type << (p.required ? ", required" : "") << " | `"
          << value << "` | " << meaning << " |\n";
    } else {
      out << "  " << p.name << " (" << p.type << (p.required ? ", required" : "") << ") = " << value
          << "\n      " << meaning << "\n";
    }
  }
  return out.str();
}

}  // namespace

int validate(const ValidateRequest& request) {
  const PipelineChoice& choice = request.pipeline;
  const Pipeline pipeline = load(choice);
  build_world(pipeline);
  const Schedule& schedule = *pipeline.schedule;
  std::cout << pipeline.source << (pipeline.mode.empty() ? "" : " (mode " + pipeline.mode + ")")
            << ": ok, " << schedule.size() << " systems, " << schedule.edges().size()
            << " dependency edges\n";
  if (choice.mode.empty()) {
    for (const std::string& mode : pipeline.mode_names) {  // each mode is a pipeline too
      const Pipeline moded = load({choice.file, mode, choice.overrides});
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
  if (!request.dot.empty()) {
    write_file_atomically(request.dot, schedule.to_dot());
    std::cout << "\nwrote the dependency graph to " << request.dot << " (Graphviz)\n";
  }
  if (request.resolved) std::cout << "\n" << resolved_pipeline_yaml(pipeline);
  return kExitOk;
}

std::string systems_reference() {
  const SystemRegistry& registry = builtin_registry();
  std::ostringstream out;
  out << "# System types\n\n"
      << "Generated by `ohprl systems --markdown docs/systems.md` from the registry: each type's\n"
      << "phase and data come from its declaration (with default parameters), its parameters from\n"
      << "its `Params`. Do not edit by hand; a test checks that this file matches the program.\n\n";
  out << "| type | phase | what it does |\n|---|---|---|\n";
  for (const std::string& type : registry.types()) {
    const SystemTypeInfo& info = *registry.find(type);
    out << "| [`" << type << "`](#" << type << ") | " << to_string(info.declaration.phase) << " | "
        << info.doc << " |\n";
  }
  out << "\nTasks (`task:` in a pipeline):\n\n";
  for (const auto& [name, doc] : registry.tasks()) out << "- `" << name << "`: " << doc << "\n";
  out << "\n## Each type\n\n";
  for (const std::string& type : registry.types()) {
    out << describe(*registry.find(type), true) << "\n";
  }
  return out.str();
}

std::string describe_system_type(const std::string& type, bool markdown) {
  const SystemRegistry& registry = builtin_registry();
  const SystemTypeInfo* info = registry.find(type);
  if (info == nullptr) {
    throw UsageError(unknown_name_message("system type", type, registry.types()));
  }
  return describe(*info, markdown);
}

std::string methods_listing() {
  const SystemRegistry& registry = builtin_registry();
  std::string out;
  for (const auto& [name, description] : registry.methods()) {
    std::string left = "  " + name;
    left.resize(22, ' ');
    out += left + description + "\n";
  }
  if (out.empty()) return "no methods in " + registry.methods_directory() + "\n";
  return out +
         "\nohprl train PIPELINE --method NAME trains with one (pipelines/methods/NAME.yaml; " +
         "docs/methods.md).\n";
}

std::string operators_listing() {
  const SystemRegistry& registry = builtin_registry();
  std::string out;
  for (const auto& [name, description] : registry.operators()) {
    std::string left = "  " + name;
    left.resize(22, ' ');
    out += left + description + "\n";
  }
  if (out.empty()) return "no operator profiles in " + registry.operators_directory() + "\n";
  return out +
         "\nohprl train PIPELINE --operator NAME trains with one (pipelines/operators/NAME.yaml; " +
         "docs/operators.md).\n";
}

std::string systems_listing() {
  const SystemRegistry& registry = builtin_registry();
  std::size_t width = 0;  // the longest name, so that every phase column starts after it
  for (const std::string& type : registry.types()) width = std::max(width, type.size());
  std::string out;
  for (const std::string& type : registry.types()) {
    const SystemTypeInfo& info = *registry.find(type);
    std::string left = "  " + type;
    left.resize(width + 4, ' ');
    out += left + to_string(info.declaration.phase) + "  " + info.doc + "\n";
  }
  return out + "\nohprl systems TYPE shows a type's data and parameters.\n";
}

}  // namespace ohprl::sessions
