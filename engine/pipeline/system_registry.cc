#include "engine/pipeline/system_registry.h"

#include <stdexcept>

namespace ohprl {

void SystemRegistry::add(SystemTypeInfo info) {
  const std::string type = info.type;
  if (!types_.emplace(type, std::move(info)).second) {
    throw std::logic_error("system type '" + type + "' is registered twice");
  }
}

const SystemTypeInfo* SystemRegistry::find(std::string_view type) const {
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> SystemRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [type, info] : types_) out.push_back(type);
  return out;
}

}  // namespace ohprl
