// Looking at pipelines and system types without running them: ohprl validate (a file and each
// of its modes, its schedule, the learner systems that may run side by side) and ohprl systems
// (each type's reference, generated from the registry; docs/systems.md).
#pragma once

#include <string>

#include "sessions/session.h"

namespace ohprl::sessions {

struct ValidateRequest {
  PipelineChoice pipeline;
  std::string dot;        // also write the dependency graph here (Graphviz)
  bool resolved = false;  // also print the fully-resolved pipeline
};

/// Loads the file strictly and builds its world, then each mode's; prints the schedule.
int validate(const ValidateRequest& request);

/// One type's reference (phase, data, parameters), for a terminal or as Markdown.
[[nodiscard]] std::string describe_system_type(const std::string& type, bool markdown);
/// Every type and task: the text of docs/systems.md.
[[nodiscard]] std::string systems_reference();
/// The list of types, a line each.
[[nodiscard]] std::string systems_listing();
/// The learning rules `method:` can name (pipelines/methods), a line each.
[[nodiscard]] std::string methods_listing();
/// The simulated operator's profiles `operator:` can name (pipelines/operators), a line each.
[[nodiscard]] std::string operators_listing();

}  // namespace ohprl::sessions
