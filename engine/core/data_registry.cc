#include "engine/core/data_registry.h"

#include <algorithm>
#include <stdexcept>

namespace ohprl {

const char* to_string(DataKind kind) {
  return kind == DataKind::component ? "component" : "resource";
}

DataRegistry& DataRegistry::instance() {
  static DataRegistry registry;
  return registry;
}

DataId DataRegistry::add(DataInfo info) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = by_name_.find(info.name); it != by_name_.end()) {
    const DataInfo& existing = infos_[it->second];
    if (existing.type != info.type) {
      throw std::logic_error("two types share the data name '" + info.name +
                             "'; component and resource names must be unique");
    }
    return existing.id;
  }
  info.id = static_cast<DataId>(infos_.size());
  by_name_.emplace(info.name, info.id);
  infos_.push_back(std::move(info));
  return infos_.back().id;
}

const DataInfo& DataRegistry::info(DataId id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (id >= infos_.size()) throw std::out_of_range("unknown data id " + std::to_string(id));
  return infos_[id];
}

std::optional<DataId> DataRegistry::find(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

std::size_t DataRegistry::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return infos_.size();
}

std::vector<std::string> DataRegistry::names(DataKind kind) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const DataInfo& info : infos_) {
    if (info.kind == kind) out.push_back(info.name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ohprl
