#include "engine/pipeline/system_registry.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "engine/pipeline/config_node.h"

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

namespace {

// the overlays NAME.yaml in `directory`, by name, each with its file's description
std::vector<std::pair<std::string, std::string>> overlays_in(const std::string& directory) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code error;
  if (directory.empty() || !fs::is_directory(directory, error)) return out;
  for (const auto& file : fs::directory_iterator(directory)) {
    if (file.path().extension() != ".yaml") continue;
    std::string description;
    try {
      const ConfigNode doc = ConfigNode::parse_file(file.path().string());
      if (const ConfigNode* d = doc.find("description"); d != nullptr && d->is_scalar()) {
        description = d->scalar();
      }
    } catch (const std::exception& e) {
      description = std::string("(unreadable: ") + e.what() + ")";
    }
    out.emplace_back(file.path().stem().string(), description);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> SystemRegistry::methods() const {
  return overlays_in(methods_directory_);
}

std::vector<std::pair<std::string, std::string>> SystemRegistry::operators() const {
  return overlays_in(operators_directory_);
}

}  // namespace ohprl
