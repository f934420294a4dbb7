// ohprl systems: the registered system types and their parameters.
#include <iostream>

#include "apps/ohprl/commands.h"
#include "systems/register_builtin.h"

namespace ohprl::cli {
namespace {

std::string names(const std::vector<DataId>& ids) {
  std::string out;
  for (DataId id : ids) out += (out.empty() ? "" : ", ") + DataRegistry::instance().info(id).name;
  return out.empty() ? "-" : out;
}

int systems(const Args& args) {
  const SystemRegistry& registry = builtin_registry();
  if (args.positional_count() == 0) {
    for (const std::string& type : registry.types()) {
      const SystemTypeInfo& info = *registry.find(type);
      std::string left = "  " + type;
      left.resize(24, ' ');
      std::cout << left << to_string(info.declaration.phase) << "  " << info.doc << "\n";
    }
    std::cout << "\nohprl systems TYPE shows a type's data and parameters.\n";
    return kExitOk;
  }
  const SystemTypeInfo* info = registry.find(args.positional(0));
  if (info == nullptr) {
    throw UsageError(unknown_name_message("system type", args.positional(0), registry.types()));
  }
  std::cout << info->type << ": " << info->doc
            << "\n  phase:  " << to_string(info->declaration.phase)
            << "\n  reads:  " << names(info->declaration.reads)
            << "\n  writes: " << names(info->declaration.writes) << "\n\nparams:\n";
  if (info->params.empty()) std::cout << "  (none)\n";
  for (const ParamInfo& p : info->params) {
    std::cout << "  " << p.name << " (" << p.type << (p.required ? ", required" : "")
              << ") = " << (p.default_value.empty() ? "-" : p.default_value) << "\n      " << p.doc
              << (p.constraints.empty() ? "" : "; " + p.constraints) << "\n";
  }
  return kExitOk;
}

}  // namespace

Command systems_command() {
  CommandSpec spec;
  spec.name = "systems";
  spec.summary = "list the system types a pipeline can use, or one type's parameters";
  spec.optional_positionals = {"TYPE"};
  return {spec, systems};
}

}  // namespace ohprl::cli
