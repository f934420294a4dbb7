// ohprl systems: the registered system types, each one's data and parameters, generated from the
// registry; --markdown writes the reference docs/systems.md (sessions/inspection.h).
#include <iostream>

#include "apps/ohprl/commands.h"
#include "engine/core/atomic_file.h"
#include "sessions/inspection.h"

namespace ohprl::cli {
namespace {

int systems(const Args& args) {
  if (auto path = args.value("markdown")) {
    write_file_atomically(*path, sessions::systems_reference());
    std::cout << "wrote the reference of every system type to " << *path << "\n";
  } else if (args.positional_count() == 0) {
    std::cout << sessions::systems_listing();
  } else {
    std::cout << sessions::describe_system_type(args.positional(0), false);
  }
  return kExitOk;
}

}  // namespace

Command systems_command() {
  CommandSpec spec;
  spec.name = "systems";
  spec.summary = "list the system types a pipeline can use, or one type's data and parameters";
  spec.optional_positionals = {"TYPE"};
  spec.flags = {{"markdown", "FILE", "write the reference of every type (docs/systems.md)"}};
  return {spec, systems};
}

}  // namespace ohprl::cli
